#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/geometry/Route.h"

#include "GeometryTestSupport.h"

using flexroute::ConstructionSegment;
using flexroute::InvalidArgument;
using flexroute::kPi;
using flexroute::ManufacturingRules;
using flexroute::Route;
using flexroute::RuleViolation;
using flexroute::test::X;
using flexroute::test::Y;

namespace
{
    /** A hand-built planar route:
        line 20 along x; bend at corner (100,0,0) x->y, r 20 (legs 60 and 30); line 40 along y;
        bend at corner (100,150,0) y->x, r 10 (legs 50 and 15). Runs: first 80, interior 120, last 15. */
    Route handRoute()
    {
        Route route;
        route.append(ConstructionSegment::line({0, 0, 0}, X, 20.0));
        route.append(ConstructionSegment::bendAtCorner({100, 0, 0}, X, Y, 20.0, 80.0, 50.0));
        route.append(ConstructionSegment::line({100, 50, 0}, Y, 40.0));
        route.append(ConstructionSegment::bendAtCorner({100, 150, 0}, Y, X, 10.0, 60.0, 25.0));
        return route;
    }

    const double kHandLength = 20 + 60 + 10 * kPi + 30 + 40 + 50 + 5 * kPi + 15;
}  // namespace

TEST(Route, LengthRadiusAndStraightRuns)
{
    const Route route = handRoute();
    EXPECT_EQ(route.segmentCount(), 4u);
    EXPECT_EQ(route.bendCount(), 2);
    EXPECT_NEAR(route.length(), kHandLength, 1e-12);
    EXPECT_DOUBLE_EQ(route.minBendRadius(), 10.0);
    const auto runs = route.straightRuns();
    EXPECT_EQ(runs.arcCount, 2);
    EXPECT_NEAR(runs.first, 80.0, 1e-12);
    EXPECT_NEAR(runs.shortestInterior, 120.0, 1e-12);
    EXPECT_NEAR(runs.last, 15.0, 1e-12);
    EXPECT_NEAR((route.endPose().position - Eigen::Vector3d(125, 150, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((route.endPose().direction - X).norm(), 0.0, 1e-15);
}

TEST(Route, EvaluateAtHandComputedPoints)
{
    const Route route = handRoute();
    const double c = std::sqrt(0.5);
    auto p = route.evaluate(50.0);
    EXPECT_NEAR((p.position - Eigen::Vector3d(50, 0, 0)).norm(), 0.0, 1e-12);
    EXPECT_EQ(p.curvature, 0.0);
    p = route.evaluate(80.0 + 5 * kPi);  // middle of the first arc, centre (80, 20, 0)
    EXPECT_NEAR((p.position - Eigen::Vector3d(80 + 20 * c, 20 - 20 * c, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(p.curvature, 1.0 / 20.0, 1e-15);
    p = route.evaluate(80.0 + 10 * kPi + 100.0);  // on the middle straight, 100 after the first arc
    EXPECT_NEAR((p.position - Eigen::Vector3d(100, 120, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((p.tangent - Y).norm(), 0.0, 1e-15);
    p = route.evaluate(80.0 + 10 * kPi + 120.0 + 2.5 * kPi);  // middle of the second arc, centre (110, 140, 0)
    EXPECT_NEAR((p.position - Eigen::Vector3d(110 - 10 * c, 140 + 10 * c, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(p.curvature, 0.1, 1e-15);
}

TEST(Route, C1AtEveryJoint)
{
    const Route route = handRoute();
    const auto error = route.maxJointError();
    EXPECT_LE(error.first, 1e-12);
    EXPECT_LE(error.second, 1e-12);
    double s = 0.0;
    for (const auto &segment : route.segments())
    {
        s += segment.length();
        const auto before = route.evaluate(s - 1e-10), after = route.evaluate(s + 1e-10);
        EXPECT_NEAR((before.position - after.position).norm(), 0.0, 1e-9);
        EXPECT_NEAR((before.tangent - after.tangent).norm(), 0.0, 1e-9);
    }
    // The arc view chains with shared ends and tangents, lines merged: 80 | arc | 120 | arc | 15.
    const auto pieces = route.pieces();
    ASSERT_EQ(pieces.size(), 5u);
    EXPECT_NEAR(pieces[0].length, 80.0, 1e-12);
    EXPECT_NEAR(pieces[2].length, 120.0, 1e-12);
    EXPECT_NEAR(pieces[4].length, 15.0, 1e-12);
    for (std::size_t i = 1; i < pieces.size(); ++i)
    {
        EXPECT_NEAR((pieces[i - 1].end - pieces[i].start).norm(), 0.0, 1e-9);
        EXPECT_NEAR((pieces[i - 1].endTangent - pieces[i].startTangent).norm(), 0.0, 1e-9);
    }
}

TEST(Route, SampleIncludesBothEndsAtUniformSpacing)
{
    const Route route = handRoute();
    const auto samples = route.sample(1.0);
    ASSERT_EQ(samples.size(), static_cast<std::size_t>(std::ceil(kHandLength)) + 1);
    EXPECT_EQ(samples.front().s, 0.0);
    EXPECT_EQ(samples.back().s, route.length());
    EXPECT_NEAR((samples.back().position - Eigen::Vector3d(125, 150, 0)).norm(), 0.0, 1e-12);
    for (std::size_t i = 1; i < samples.size(); ++i)
    {
        EXPECT_LE(samples[i].s - samples[i - 1].s, 1.0 + 1e-12);
        EXPECT_LE((samples[i].position - samples[i - 1].position).norm(), 1.0 + 1e-12);
        const double k = samples[i].curvature;
        EXPECT_TRUE(k == 0.0 || std::abs(k - 0.05) < 1e-15 || std::abs(k - 0.1) < 1e-15) << k;
        EXPECT_NEAR(samples[i].tangent.norm(), 1.0, 1e-12);
    }
    EXPECT_THROW(route.sample(0.0), InvalidArgument);
    EXPECT_THROW(route.sample(NAN), InvalidArgument);
}

TEST(Route, ManufacturingCheckReportsActualAndRequired)
{
    const Route route = handRoute();
    EXPECT_TRUE(route.checkManufacturing(ManufacturingRules(10.0, 30.0, {10.0, 20.0})).empty());

    auto v = route.checkManufacturing(ManufacturingRules(10.0, 40.0, {10.0, 20.0}));  // last 15 < 20
    ASSERT_EQ(v.size(), 1u);
    EXPECT_EQ(v[0].rule, RuleViolation::Rule::EndStraightTooShort);
    EXPECT_NEAR(v[0].actual, 15.0, 1e-12);
    EXPECT_NEAR(v[0].required, 20.0, 0.0);
    EXPECT_NEAR(v[0].arcLength, kHandLength - 15.0, 1e-9);
    EXPECT_NE(v[0].message().find("15"), std::string::npos) << v[0].message();
    EXPECT_NE(v[0].message().find("20"), std::string::npos) << v[0].message();

    v = route.checkManufacturing(ManufacturingRules(10.0, 130.0, {10.0, 20.0}));  // interior 120, first 80 >= 65
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[0].rule, RuleViolation::Rule::InteriorStraightTooShort);
    EXPECT_NEAR(v[0].actual, 120.0, 1e-12);
    EXPECT_NEAR(v[0].required, 130.0, 0.0);
    EXPECT_EQ(v[1].rule, RuleViolation::Rule::EndStraightTooShort);

    v = route.checkManufacturing(ManufacturingRules(10.0, 0.0, {10.0}));  // r = 20 is not a die
    ASSERT_EQ(v.size(), 1u);
    EXPECT_EQ(v[0].rule, RuleViolation::Rule::BendRadiusNotAllowed);
    EXPECT_NEAR(v[0].actual, 20.0, 0.0);

    v = route.checkManufacturing(ManufacturingRules(15.0, 0.0, {20.0}));  // r = 10 < r_min
    ASSERT_EQ(v.size(), 1u);
    EXPECT_EQ(v[0].rule, RuleViolation::Rule::BendRadiusBelowMinimum);
    EXPECT_NEAR(v[0].actual, 10.0, 0.0);
    EXPECT_NEAR(v[0].required, 15.0, 0.0);
    EXPECT_NEAR(v[0].arcLength, 80.0 + 10 * kPi + 120.0, 1e-9);
}

TEST(Route, LineOnlyRouteHasNoEndRule)
{
    Route route;
    route.append(ConstructionSegment::line({0, 0, 0}, X, 2.0));
    route.append(ConstructionSegment::line({2, 0, 0}, X, 3.0));
    EXPECT_TRUE(route.checkManufacturing(ManufacturingRules(10.0, 100.0)).empty());
    EXPECT_EQ(route.straightRuns().arcCount, 0);
    EXPECT_NEAR(route.straightRuns().first, 5.0, 1e-15);
    EXPECT_TRUE(std::isinf(route.straightRuns().shortestInterior));
    EXPECT_EQ(route.pieces().size(), 1u);
    EXPECT_TRUE(std::isinf(route.minBendRadius()));
}

TEST(Route, NonC1ChainThrowsNamingTheGap)
{
    Route route;
    route.append(ConstructionSegment::line({0, 0, 0}, X, 10.0));
    try
    {
        route.append(ConstructionSegment::line({10, 0.5, 0}, X, 10.0));
        FAIL() << "no throw";
    }
    catch (const InvalidArgument &e)
    {
        EXPECT_NE(std::string(e.what()).find("0.5"), std::string::npos) << e.what();
    }
    EXPECT_THROW(route.append(ConstructionSegment::line({10, 0, 0}, Y, 10.0)), InvalidArgument);
    EXPECT_THROW(Route().evaluate(0.0), InvalidArgument);
    EXPECT_THROW(Route().startPose(), InvalidArgument);
}
