// Exact signed distances, closest points and normals of the primitive obstacles at hand-computed
// points (inside, outside, on the surface).

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "flexroute/scenarios/BoxObstacle.h"
#include "flexroute/scenarios/CylinderObstacle.h"
#include "flexroute/scenarios/ScenarioError.h"
#include "flexroute/scenarios/SphereObstacle.h"
#include "flexroute/scenarios/TorusObstacle.h"

using namespace flexroute;
using Eigen::Vector3d;

namespace
{
    void expectNear(const Vector3d &a, const Vector3d &b, double tol = 1e-12)
    {
        EXPECT_LT((a - b).norm(), tol) << "got " << a.transpose() << ", expected " << b.transpose();
    }
}  // namespace

TEST(WorldPrimitives, SphereInsideOutsideSurface)
{
    const SphereObstacle sphere(SphereSpec{{1, 2, 3}, 2.0}, "obstacles[0].sphere");
    EXPECT_DOUBLE_EQ(sphere.signedDistance({1, 2, 3}), -2.0);
    EXPECT_DOUBLE_EQ(sphere.signedDistance({1, 2, 4}), -1.0);
    EXPECT_DOUBLE_EQ(sphere.signedDistance({1, 4, 3}), 0.0);
    const DistanceResult out = sphere.closest({4, 2, 3});
    EXPECT_DOUBLE_EQ(out.distance, 1.0);
    expectNear(out.point, {3, 2, 3});
    expectNear(out.normal, {1, 0, 0});
    const DistanceResult in = sphere.closest({1, 2, 2.5});
    EXPECT_DOUBLE_EQ(in.distance, -1.5);
    expectNear(in.point, {1, 2, 1});
    expectNear(in.normal, {0, 0, -1});
    // 3-4-5 offset: |(3,4,0)| = 5.
    EXPECT_DOUBLE_EQ(sphere.signedDistance({4, 6, 3}), 3.0);
}

TEST(WorldPrimitives, RotatedBox)
{
    BoxSpec spec;
    spec.center = {0, 0, 0};
    spec.size = {2, 4, 6};  // half extents (1, 2, 3) in box axes
    spec.rotation = Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix();  // box x -> world y
    const BoxObstacle box(spec, "obstacles[1].box");
    // World (0, 3, 0) is box-local (3, 0, 0): 2 beyond the local x face at 1.
    const DistanceResult face = box.closest({0, 3, 0});
    EXPECT_NEAR(face.distance, 2.0, 1e-12);
    expectNear(face.point, {0, 1, 0});
    expectNear(face.normal, {0, 1, 0});
    // World (3, 4, 5) is local (4, -3, 5); the corner region offset is (3, -1, 2): sqrt(14).
    EXPECT_NEAR(box.signedDistance({3, 4, 5}), std::sqrt(14.0), 1e-12);
    // World x is local -y with half extent 2: (2.5, 0, 0) is 0.5 outside.
    EXPECT_NEAR(box.signedDistance({2.5, 0, 0}), 0.5, 1e-12);
    // Inside: world (0.5, 0, 0) = local (0, -0.5, 0); gaps (1, 1.5, 3) -> -1 through the local x face.
    const DistanceResult in = box.closest({0.5, 0, 0});
    EXPECT_NEAR(in.distance, -1.0, 1e-12);
    expectNear(in.normal, {0, 1, 0});
    expectNear(in.point, {0.5, 1, 0});
    EXPECT_NEAR(box.signedDistance({0, 0, 0}), -1.0, 1e-12);
    EXPECT_NEAR(box.signedDistance({0, 0, 2.9}), -0.1, 1e-12);
    // On the surface.
    EXPECT_NEAR(box.signedDistance({0, 1, 0}), 0.0, 1e-12);
    EXPECT_NEAR(box.signedDistance({2, 0.3, -3}), 0.0, 1e-12);
    const Eigen::AlignedBox3d bb = box.boundingBox();
    expectNear(bb.min(), {-2, -1, -3});
    expectNear(bb.max(), {2, 1, 3});
}

TEST(WorldPrimitives, CappedCylinder)
{
    const CylinderObstacle cylinder(CylinderSpec{{0, 0, 0}, {0, 0, 2}, 1.0, 4.0}, "obstacles[2].cylinder");
    EXPECT_DOUBLE_EQ(cylinder.signedDistance({3, 0, 0}), 2.0);     // beside the mantle
    EXPECT_DOUBLE_EQ(cylinder.signedDistance({0, 0, 5}), 3.0);     // above the cap (half length 2)
    EXPECT_DOUBLE_EQ(cylinder.signedDistance({4, 0, 6}), 5.0);     // beyond the rim: (3, 4) -> 5
    EXPECT_DOUBLE_EQ(cylinder.signedDistance({0.5, 0, 0}), -0.5);  // nearer the mantle
    EXPECT_DOUBLE_EQ(cylinder.signedDistance({0, 0, 1.5}), -0.5);  // nearer the cap
    EXPECT_DOUBLE_EQ(cylinder.signedDistance({0, 0, 0}), -1.0);
    EXPECT_DOUBLE_EQ(cylinder.signedDistance({0, 1, 0}), 0.0);
    EXPECT_DOUBLE_EQ(cylinder.signedDistance({0.3, 0.2, -2}), 0.0);
    const DistanceResult rim = cylinder.closest({4, 0, 6});
    expectNear(rim.point, {1, 0, 2});
    expectNear(rim.normal, {0.6, 0, 0.8});
    const DistanceResult cap = cylinder.closest({0, 0.2, 1.5});
    expectNear(cap.point, {0, 0.2, 2});
    expectNear(cap.normal, {0, 0, 1});
    const DistanceResult mantle = cylinder.closest({0, -0.6, -0.5});
    EXPECT_NEAR(mantle.distance, -0.4, 1e-12);
    expectNear(mantle.normal, {0, -1, 0});
    // A tilted cylinder: axis (1, 1, 0) / sqrt 2; the point 3 along the perpendicular (1, -1, 0)/sqrt 2.
    const CylinderObstacle tilted(CylinderSpec{{1, 1, 1}, {1, 1, 0}, 1.0, 4.0}, "obstacles[3].cylinder");
    const Vector3d perpendicular = Vector3d(1, -1, 0).normalized();
    EXPECT_NEAR(tilted.signedDistance(Vector3d(1, 1, 1) + 3 * perpendicular), 2.0, 1e-12);
    EXPECT_NEAR(tilted.signedDistance(Vector3d(1, 1, 1) + 5 * Vector3d(1, 1, 0).normalized()), 3.0, 1e-12);
}

TEST(WorldPrimitives, SolidTorus)
{
    const TorusObstacle torus(TorusSpec{{0, 0, 0}, {0, 0, 1}, 3.0, 1.0}, "obstacles[4].torus");
    EXPECT_DOUBLE_EQ(torus.signedDistance({3, 0, 0}), -1.0);  // on the core circle
    EXPECT_DOUBLE_EQ(torus.signedDistance({0, 0, 0}), 2.0);   // centre of the hole
    EXPECT_DOUBLE_EQ(torus.signedDistance({5, 0, 0}), 1.0);
    EXPECT_DOUBLE_EQ(torus.signedDistance({0, 0, 4}), 4.0);   // on the axis: hypot(3, 4) - 1
    EXPECT_DOUBLE_EQ(torus.signedDistance({4, 0, 0}), 0.0);   // outer equator
    EXPECT_DOUBLE_EQ(torus.signedDistance({0, -2, 0}), 0.0);  // inner equator
    EXPECT_DOUBLE_EQ(torus.signedDistance({0, 3, 1}), 0.0);   // top
    EXPECT_NEAR(torus.signedDistance({0, 3.3, 0.4}), -0.5, 1e-12);  // (0.3, 0.4) from the core
    const DistanceResult top = torus.closest({0, 3, 2});
    EXPECT_DOUBLE_EQ(top.distance, 1.0);
    expectNear(top.point, {0, 3, 1});
    expectNear(top.normal, {0, 0, 1});
    const DistanceResult slanted = torus.closest({-6, 0, 4});  // (3, 4) from the core point (-3, 0, 0)
    EXPECT_NEAR(slanted.distance, 4.0, 1e-12);
    expectNear(slanted.point, {-3.6, 0, 0.8});
    expectNear(slanted.normal, {-0.6, 0, 0.8});
    // The three-tori grommet: axis x, R 20, r 10, centred at (100, 0, 0).
    const TorusObstacle grommet(TorusSpec{{100, 0, 0}, {1, 0, 0}, 20.0, 10.0}, "obstacles[0].torus");
    EXPECT_DOUBLE_EQ(grommet.signedDistance({100, 0, 0}), 10.0);   // the hole's centre
    EXPECT_DOUBLE_EQ(grommet.signedDistance({100, 0, 20}), -10.0);
    EXPECT_DOUBLE_EQ(grommet.signedDistance({106, 0, 12}), 0.0);   // (6, 8) from the core
    EXPECT_DOUBLE_EQ(grommet.signedDistance({40, 0, 0}), std::hypot(60.0, 20.0) - 10.0);
}

TEST(WorldPrimitives, BadSpecsNameTheKey)
{
    try
    {
        TorusObstacle(TorusSpec{{0, 0, 0}, {0, 0, 1}, 2.0, 2.0}, "obstacles[7].torus");
        FAIL() << "expected ScenarioError";
    }
    catch (const ScenarioError &e)
    {
        EXPECT_EQ(e.keyPath(), "obstacles[7].torus.minor_radius");
    }
    EXPECT_THROW(SphereObstacle(SphereSpec{{0, 0, 0}, -1.0}, "obstacles[0].sphere"), ScenarioError);
    EXPECT_THROW(CylinderObstacle(CylinderSpec{{0, 0, 0}, {0, 0, 0}, 1.0, 1.0}, "obstacles[0].cylinder"), ScenarioError);
    EXPECT_THROW(BoxObstacle(BoxSpec{{0, 0, 0}, {1, 0, 1}, Eigen::Matrix3d::Identity()}, "obstacles[0].box"), ScenarioError);
    EXPECT_THROW(SphereObstacle(SphereSpec{{NAN, 0, 0}, 1.0}, "obstacles[0].sphere"), ScenarioError);
}
