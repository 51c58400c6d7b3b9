#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flexroute/common/Constants.h"
#include "flexroute/geometry/Steering.h"
#include "flexroute/planners/PoseBound.h"

using namespace flexroute;

namespace
{
    Eigen::Vector3d unit(double x, double y, double z) { return Eigen::Vector3d(x, y, z).normalized(); }

    RoutingWeights lengthOnly() { return RoutingWeights{1.0, 0.0, 0.0}; }
}  // namespace

TEST(PoseBound, StraightAheadIsTheDistanceWithoutBends)
{
    const PoseBound bound(40.0, lengthOnly());
    const Eigen::Vector3d d = unit(1, 2, -1);
    EXPECT_NEAR(bound.length({1, 2, 3}, d, Eigen::Vector3d(1, 2, 3) + 250.0 * d, d), 250.0, 1e-9);
    EXPECT_EQ(PoseBound::bends({1, 2, 3}, d, Eigen::Vector3d(1, 2, 3) + 250.0 * d, d), 0);
}

TEST(PoseBound, UTurnOnTheTurningCircleIsTheSemicircle)
{
    // From (0,0,0) heading +x to (0, 2r, 0) heading -x: the shortest curve of curvature <= 1/r is the
    // semicircle, π·r; the bound's two ramps (θ0 = θ1 = π/2) meet exactly there.
    const double r = 40.0;
    const PoseBound bound(r, lengthOnly());
    EXPECT_NEAR(bound.length({0, 0, 0}, {1, 0, 0}, {0, 2 * r, 0}, {-1, 0, 0}), kPi * r, 1e-9);
    EXPECT_EQ(PoseBound::bends({0, 0, 0}, {1, 0, 0}, {0, 2 * r, 0}, {-1, 0, 0}), 1);
}

TEST(PoseBound, FarTargetsPayBothTurnsOnTopOfTheDistance)
{
    // D >> r: L >= D + r(θ0 − sin θ0) + r(θ1 − sin θ1), here θ0 = π (pointing away) and θ1 = π/2.
    const double r = 30.0;
    const PoseBound bound(r, lengthOnly());
    const double D = 1000.0;
    const double expected = D + r * kPi + r * (kPi / 2 - 1.0);
    EXPECT_NEAR(bound.length({0, 0, 0}, {-1, 0, 0}, {D, 0, 0}, {0, 0, 1}), expected, 1e-9);
    EXPECT_EQ(PoseBound::bends({0, 0, 0}, {-1, 0, 0}, {D, 0, 0}, {0, 0, 1}), 2);
}

TEST(PoseBound, BendsCountsThePlaneAndTheConeOfTheDirections)
{
    const Eigen::Vector3d x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    EXPECT_EQ(PoseBound::bends({0, 0, 0}, x, {100, 0, 0}, x), 0);
    EXPECT_EQ(PoseBound::bends({0, 0, 0}, x, {-100, 0, 0}, x), 2);   // behind: out and back
    EXPECT_EQ(PoseBound::bends({0, 0, 0}, x, {100, 30, 0}, x), 2);   // an S-bend
    EXPECT_EQ(PoseBound::bends({0, 0, 0}, x, {100, 30, 0}, y), 1);   // corner at (100, 0, 0)
    EXPECT_EQ(PoseBound::bends({0, 0, 0}, x, {-100, 30, 0}, y), 2);  // corner behind the start
    EXPECT_EQ(PoseBound::bends({0, 0, 0}, x, {100, 30, 5}, y), 2);   // off the plane of x and y
    EXPECT_EQ(PoseBound::bends({0, 0, 0}, x, {100, 0, 0}, z), 1);
    const RoutingWeights weights{2.0, 0.0, 100.0};
    const PoseBound bound(20.0, weights);
    EXPECT_NEAR(bound.cost({0, 0, 0}, x, {100, 30, 5}, y), 2.0 * bound.length({0, 0, 0}, x, {100, 30, 5}, y) + 200.0,
                1e-9);
}

TEST(PoseBound, NeverExceedsSteeredCurvesBetweenRandomPoses)
{
    // Steering joins two poses by lines and arcs of the allowed radii (>= r_min): feasible curves
    // whose length and bends bound the pose bound from above. Near, far, aligned and opposed poses.
    const ManufacturingRules rules(25.0, 6.0, {25.0, 40.0});
    const Steering steering(rules);
    const PoseBound bound(rules.minBendRadius(), lengthOnly());
    std::mt19937 random(20240614);
    std::uniform_real_distribution<double> coordinate(-150.0, 150.0), component(-1.0, 1.0);
    int connected = 0;
    double tightest = 0.0;
    for (int trial = 0; trial < 4000; ++trial)
    {
        const double scale = trial % 4 == 0 ? 0.2 : 1.0;
        const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
        const Eigen::Vector3d q = p + scale * Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random));
        Eigen::Vector3d d(component(random), component(random), component(random));
        Eigen::Vector3d e(component(random), component(random), component(random));
        if (trial % 5 == 1)
            e = d;  // aligned ports: S-bends
        if (trial % 5 == 2)
            e = -d;  // U-turns
        if (d.norm() < 1e-3 || e.norm() < 1e-3)
            continue;
        d.normalize();
        e.normalize();
        const SteeredPath path = steering.steer(Pose{p, d}, Pose{q, e});
        if (!path.connected())
            continue;
        ++connected;
        int bends = 0;
        for (int i = 0; i < path.count; ++i)
            bends += path.segments[i].isBend() ? 1 : 0;
        const double lower = bound.length(p, d, q, e);
        ASSERT_LE(lower, path.length * (1.0 + 1e-12) + 1e-9) << "trial " << trial;
        ASSERT_LE(PoseBound::bends(p, d, q, e), bends) << "trial " << trial;
        tightest = std::max(tightest, lower / path.length);
    }
    EXPECT_GT(connected, 3000);
    EXPECT_GT(tightest, 0.95);  // the bound is not trivially loose
}
