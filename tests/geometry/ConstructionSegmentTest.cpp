#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "flexroute/common/Constants.h"
#include "flexroute/geometry/ConstructionSegment.h"
#include "flexroute/common/Errors.h"
#include "flexroute/geometry/ManufacturingRules.h"
#include "flexroute/geometry/Pose.h"

#include "GeometryTestSupport.h"

using flexroute::ConstructionSegment;
using flexroute::CurvePiece;
using flexroute::InvalidArgument;
using flexroute::kPi;
using flexroute::ManufacturingRules;
using flexroute::Pose;
using flexroute::test::X;
using flexroute::test::Y;
using flexroute::test::Z;

namespace
{
    /** Runs \e f, expects InvalidArgument whose message contains \e needle. */
    template <typename F>
    void expectInvalid(F f, const std::string &needle)
    {
        try
        {
            f();
            ADD_FAILURE() << "no exception, expected one naming '" << needle << "'";
        }
        catch (const InvalidArgument &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    }

    // The reference bend of these tests: corner (100, 0, 0), +x then +y, r = 20, 50 before and 30 after
    // the corner. Tangent length r·tan(45°) = 20, so legs 30 and 10, arc centre (80, 20, 0).
    ConstructionSegment rightAngle()
    {
        return ConstructionSegment::bendAtCorner({100, 0, 0}, X, Y, 20.0, 50.0, 30.0);
    }
}  // namespace

TEST(ConstructionSegment, RightAngleBendLengthAndTangentLength)
{
    const ConstructionSegment b = rightAngle();
    EXPECT_TRUE(b.isBend());
    EXPECT_NEAR(b.turningAngle(), kPi / 2, 1e-15);
    EXPECT_NEAR(b.tangentLength(), 20.0, 1e-12);  // = r for 90°
    EXPECT_NEAR(b.legIn(), 30.0, 1e-12);
    EXPECT_NEAR(b.legOut(), 10.0, 1e-12);
    EXPECT_NEAR(b.length(), 30.0 + 10.0 + 20.0 * kPi / 2, 1e-12);
    EXPECT_NEAR((b.start() - Eigen::Vector3d(50, 0, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((b.end() - Eigen::Vector3d(100, 30, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((b.corner() - Eigen::Vector3d(100, 0, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(b.cornerDistanceIn(), 50.0, 1e-12);
    EXPECT_NEAR(b.cornerDistanceOut(), 30.0, 1e-12);
    EXPECT_DOUBLE_EQ(b.radius(), 20.0);
}

TEST(ConstructionSegment, ArcFormEqualsCornerForm)
{
    const ConstructionSegment corner = rightAngle();
    const ConstructionSegment arc = ConstructionSegment::bend({50, 0, 0}, X, Y, 20.0, 30.0, 10.0);
    EXPECT_NEAR((arc.end() - corner.end()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((arc.corner() - corner.corner()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(arc.length(), corner.length(), 1e-12);
    for (double s = 0.0; s <= arc.length(); s += 0.37)
        EXPECT_NEAR((arc.evaluate(s).position - corner.evaluate(s).position).norm(), 0.0, 1e-12);
}

TEST(ConstructionSegment, TangentLengthIsRTanHalfTheta)
{
    for (double thetaDeg : {1.0, 30.0, 60.0, 120.0, 170.0})
    {
        const double theta = thetaDeg * kPi / 180.0;
        const Eigen::Vector3d out(std::cos(theta), std::sin(theta), 0.0);
        const double t = 15.0 * std::tan(theta / 2);
        const ConstructionSegment b = ConstructionSegment::bendAtCorner({0, 0, 0}, X, out, 15.0, t + 2.0, t + 3.0);
        EXPECT_NEAR(b.turningAngle(), theta, 1e-12);
        EXPECT_NEAR(b.tangentLength(), t, 1e-9 * (1 + t));
        EXPECT_NEAR(b.legIn(), 2.0, 1e-9);
        EXPECT_NEAR(b.legOut(), 3.0, 1e-9);
        // The arc ends where the out-leg line starts: tangent length from the corner along `out`.
        std::array<CurvePiece, 3> pieces;
        ASSERT_EQ(b.pieces(pieces), 3);
        EXPECT_NEAR((pieces[1].end - t * out).norm(), 0.0, 1e-9);
        // The trigonometric arc end of CurvePiece agrees with the corner-based one.
        EXPECT_NEAR((pieces[1].evaluate(pieces[1].length).position - t * out).norm(), 0.0, 1e-9);
    }
}

TEST(ConstructionSegment, PointsCurvatureAndTangentsOfTheBend)
{
    const ConstructionSegment b = rightAngle();
    const double arcStart = 30.0, arcLength = 20.0 * kPi / 2;
    // Legs: curvature 0, tangent along the leg.
    auto p = b.evaluate(10.0);
    EXPECT_NEAR((p.position - Eigen::Vector3d(60, 0, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((p.tangent - X).norm(), 0.0, 1e-15);
    EXPECT_EQ(p.curvature, 0.0);
    p = b.evaluate(arcStart + arcLength + 5.0);
    EXPECT_NEAR((p.position - Eigen::Vector3d(100, 25, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((p.tangent - Y).norm(), 0.0, 1e-15);
    EXPECT_EQ(p.curvature, 0.0);
    // Arc middle: centre (80, 20, 0), 45° round.
    p = b.evaluate(arcStart + arcLength / 2);
    const double c = std::sqrt(0.5);
    EXPECT_NEAR((p.position - Eigen::Vector3d(80 + 20 * c, 20 - 20 * c, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((p.tangent - Eigen::Vector3d(c, c, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(p.curvature, 1.0 / 20.0, 1e-15);
    // Every arc point is r from the centre.
    for (double s = arcStart + 0.01; s < arcStart + arcLength; s += 0.5)
        EXPECT_NEAR((b.evaluate(s).position - Eigen::Vector3d(80, 20, 0)).norm(), 20.0, 1e-12);
    // Clamping beyond the ends.
    EXPECT_NEAR((b.evaluate(-5.0).position - b.start()).norm(), 0.0, 1e-15);
    EXPECT_NEAR((b.evaluate(1e9).position - b.end()).norm(), 0.0, 1e-15);
}

TEST(ConstructionSegment, C1AtTheArcJoints)
{
    const Eigen::Vector3d out = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    const ConstructionSegment b = ConstructionSegment::bend({1, 2, 3}, X, out, 25.0, 12.0, 7.0);
    std::array<CurvePiece, 3> pieces;
    ASSERT_EQ(b.pieces(pieces), 3);
    for (int i = 0; i < 2; ++i)
    {
        const auto endPrev = pieces[i].evaluate(pieces[i].length);
        const auto startNext = pieces[i + 1].evaluate(0.0);
        EXPECT_NEAR((endPrev.position - startNext.position).norm(), 0.0, 1e-9);
        EXPECT_NEAR((endPrev.tangent - startNext.tangent).norm(), 0.0, 1e-9);
    }
    for (double joint : {b.legIn(), b.legIn() + 25.0 * b.turningAngle()})
    {
        const auto before = b.evaluate(joint - 1e-10), after = b.evaluate(joint + 1e-10);
        EXPECT_NEAR((before.position - after.position).norm(), 0.0, 1e-9);
        EXPECT_NEAR((before.tangent - after.tangent).norm(), 0.0, 1e-9);
    }
    EXPECT_NEAR((b.evaluate(b.length()).tangent - out).norm(), 0.0, 1e-15);
    // The arc piece turns right-handedly about its normal.
    EXPECT_NEAR((pieces[1].normal - X.cross(out).normalized()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(pieces[1].angle, std::acos(out.x()), 1e-12);
}

TEST(ConstructionSegment, ZeroLegBendHasOnlyTheArc)
{
    const ConstructionSegment b = ConstructionSegment::bendAtCorner({0, 0, 0}, X, Y, 10.0, 10.0, 10.0);
    std::array<CurvePiece, 3> pieces;
    ASSERT_EQ(b.pieces(pieces), 1);
    EXPECT_TRUE(pieces[0].isArc());
    EXPECT_NEAR(pieces[0].length, 10.0 * kPi / 2, 1e-12);
    EXPECT_NEAR((pieces[0].center - Eigen::Vector3d(-10, 10, 0)).norm(), 0.0, 1e-12);
}

TEST(ConstructionSegment, LineAndTranslation)
{
    const ConstructionSegment l = ConstructionSegment::line({1, 1, 1}, {0, 0, 2}, 5.0);
    EXPECT_TRUE(l.isLine());
    EXPECT_TRUE(std::isinf(l.radius()));
    EXPECT_EQ(l.turningAngle(), 0.0);
    EXPECT_NEAR((l.end() - Eigen::Vector3d(1, 1, 6)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((l.corner() - l.end()).norm(), 0.0, 1e-15);
    EXPECT_EQ(l.evaluate(2.0).curvature, 0.0);
    const ConstructionSegment moved = rightAngle().translated({1, 2, 3});
    EXPECT_NEAR((moved.corner() - Eigen::Vector3d(101, 2, 3)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((moved.evaluate(40.0).position - rightAngle().evaluate(40.0).position - Eigen::Vector3d(1, 2, 3)).norm(),
                0.0, 1e-12);
    const ConstructionSegment d;
    EXPECT_EQ(d.length(), 0.0);
    EXPECT_NEAR((d.startDirection() - X).norm(), 0.0, 0.0);
}

TEST(ConstructionSegment, BadInputThrowsNamingTheValue)
{
    expectInvalid([] { ConstructionSegment::line({0, 0, 0}, {0, 0, 0}, 1.0); }, "direction");
    expectInvalid([] { ConstructionSegment::line({NAN, 0, 0}, X, 1.0); }, "nan");
    expectInvalid([] { ConstructionSegment::line({0, 0, 0}, X, -2.5); }, "-2.5");
    expectInvalid([] { ConstructionSegment::bend({0, 0, 0}, X, Y, -3.0, 1, 1); }, "-3");
    expectInvalid([] { ConstructionSegment::bend({0, 0, 0}, X, Y, 0.0, 1, 1); }, "radius 0");
    expectInvalid([] { ConstructionSegment::bend({0, 0, 0}, X, Y, NAN, 1, 1); }, "nan");
    expectInvalid([] { ConstructionSegment::bend({0, 0, 0}, X, {INFINITY, 0, 0}, 5.0, 1, 1); }, "inf");
    expectInvalid([] { ConstructionSegment::bend({0, 0, 0}, X, Y, 5.0, -1.5, 1); }, "-1.5");
    expectInvalid([] { ConstructionSegment::bend({0, 0, 0}, X, X, 5.0, 1, 1); }, "turning angle 0");
    expectInvalid([] { ConstructionSegment::bend({0, 0, 0}, X, -X, 5.0, 1, 1); }, "turning angle 3.14159");
    expectInvalid([] { ConstructionSegment::bendAtCorner({0, 0, 0}, X, Y, 20.0, 19.0, 30.0); }, "19");
    expectInvalid([] { rightAngle().withEnds({50, 1, 0}, {100, 30, 0}); }, "moves it by 1");
}

TEST(ManufacturingRules, ValidatesSortsAndMatchesRadii)
{
    const ManufacturingRules rules(10.0, 4.0, {30.0, 10.0, 20.0, 20.0});
    ASSERT_EQ(rules.bendRadii().size(), 3u);
    EXPECT_EQ(rules.bendRadii()[0], 10.0);
    EXPECT_EQ(rules.bendRadii()[2], 30.0);
    EXPECT_TRUE(rules.isAllowedRadius(20.0 * (1 + 1e-12)));
    EXPECT_FALSE(rules.isAllowedRadius(20.001));
    EXPECT_EQ(ManufacturingRules(7.0, 0.0).bendRadii(), std::vector<double>{7.0});
    expectInvalid([] { ManufacturingRules(0.0, 1.0); }, "r_min = 0");
    expectInvalid([] { ManufacturingRules(-4.0, 1.0); }, "-4");
    expectInvalid([] { ManufacturingRules(NAN, 1.0); }, "nan");
    expectInvalid([] { ManufacturingRules(5.0, -1.25); }, "-1.25");
    expectInvalid([] { ManufacturingRules(5.0, 1.0, {8.0, 4.5}); }, "4.5");
    expectInvalid([] { ManufacturingRules(5.0, 1.0, {INFINITY}); }, "inf");
}

TEST(Pose, MakeNormalisesAndRejectsBadDirections)
{
    const Pose p = Pose::make({1, 2, 3}, {0, 3, 4});
    EXPECT_NEAR((p.direction - Eigen::Vector3d(0, 0.6, 0.8)).norm(), 0.0, 1e-15);
    expectInvalid([] { Pose::make({0, 0, 0}, {0, 0, 0}); }, "direction");
    expectInvalid([] { Pose::make({0, 0, 0}, {NAN, 1, 0}); }, "nan");
    expectInvalid([] { Pose::make({INFINITY, 0, 0}, X); }, "position");
}
