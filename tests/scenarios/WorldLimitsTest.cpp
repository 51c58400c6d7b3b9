// World preparation at the edges of what the scenario format allows: surfaces far beyond the grid,
// placed meshes beyond the 1e9 mm length limit, subnormal radii and grid spacings.

#include <cmath>
#include <atomic>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "flexroute/scenarios/DistanceField.h"
#include "flexroute/scenarios/MeshLoader.h"
#include "flexroute/scenarios/ScenarioError.h"
#include "flexroute/scenarios/TriangleBvh.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

#include "WorldTestGeometry.h"

#include "ScenarioTestFiles.h"

using namespace flexroute;
using Eigen::Vector3d;

namespace
{
    TriangleMesh oneTriangle(const Vector3d &a, const Vector3d &b, const Vector3d &c)
    {
        TriangleMesh mesh;
        mesh.vertices = {a, b, c};
        mesh.triangles = {{0, 1, 2}};
        return mesh;
    }

    Scenario portsOnTheXAxis()
    {
        Scenario s;
        s.name = "limits";
        s.sourceFile = "limits.yaml";
        s.component.radius = 2.0;
        s.component.minBendRadius = 10.0;
        s.routing.gridSpacing = 10.0;
        s.bounds = Bounds{{-50, -50, -50}, {250, 50, 50}};
        s.start = Pose{{0, 0, 0}, {1, 0, 0}};
        s.goal = Pose{{200, 0, 0}, {1, 0, 0}};
        return s;
    }

    WorldOptions smallField()
    {
        WorldOptions options;
        options.threads = 1;
        options.maxFieldNodes = 200'000;
        return options;
    }
}  // namespace

TEST(WorldLimits, SurfacesFarBeyondTheGridLeaveTheFieldAtItsCap)
{
    // Triangles 1e10 mm away on every side (their node ranges overflow int) and one crossing the
    // region, 1e10 mm wide, in the plane z = 20: the field there is |z - 20| within its bound.
    const Eigen::AlignedBox3d region(Vector3d(-50, -50, -50), Vector3d(50, 50, 50));
    std::vector<TriangleBvh> bvhs;
    for (double far : {1e10, -1e10, 1e30})
        for (int axis = 0; axis < 3; ++axis)
        {
            Vector3d a = Vector3d::Constant(-1e10), b = Vector3d::Constant(1e10), c(1e10, -1e10, 1e10);
            a[axis] = b[axis] = c[axis] = far;
            bvhs.emplace_back(oneTriangle(a, b, c));
        }
    bvhs.emplace_back(oneTriangle({-1e10, -1e10, 20}, {1e10, -1e10, 20}, {0, 1e10, 20}));
    std::vector<const TriangleBvh *> surfaces;
    for (const TriangleBvh &bvh : bvhs)
        surfaces.push_back(&bvh);
    const double cap = 30.0;
    const DistanceField field(region, 5.0, cap, {}, surfaces, 2);
    const auto &n = field.dimensions();
    int checked = 0;
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i)
            {
                const double exact = std::abs(field.nodePosition(i, j, k).z() - 20.0);
                ASSERT_LE(field.nodeValue(i, j, k), std::min(exact, cap) + field.errorBound()) << i << " " << j << " " << k;
                ASSERT_GE(field.nodeValue(i, j, k), std::min(exact, cap) - field.errorBound()) << i << " " << j << " " << k;
                ++checked;
            }
    EXPECT_GT(checked, 1000);
}

TEST(WorldLimits, PlacedMeshBeyondTheLengthLimitIsRefused)
{
    const std::string path = scenariotest::tempPath("limits", "unit.stl");
    worldtest::writeBinaryStl(path, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    MeshSpec spec;
    spec.file = path;
    EXPECT_NO_THROW(MeshLoader::load(spec, "obstacles[2].mesh"));
    spec.scale = 1e9;  // exactly at the limit
    EXPECT_NO_THROW(MeshLoader::load(spec, "obstacles[2].mesh"));
    for (double scale : {1.0000001e9, 1e10, 1e300})
    {
        spec.scale = scale;
        try
        {
            MeshLoader::load(spec, "obstacles[2].mesh");
            ADD_FAILURE() << "scale " << scale << " accepted";
        }
        catch (const ScenarioError &error)
        {
            EXPECT_EQ(error.keyPath(), "obstacles[2].mesh");
            EXPECT_NE(error.problem().find("every coordinate must be at most 1000000000 mm"), std::string::npos)
                << error.what();
        }
    }
    // The same limit holds for the file's own coordinates, and after a translation.
    const std::string far = scenariotest::tempPath("limits", "far.stl");
    worldtest::writeBinaryStl(far, {{1e10, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    spec.file = far;
    spec.scale = 1.0;
    EXPECT_THROW(MeshLoader::load(spec, "obstacles[2].mesh"), ScenarioError);
    spec.file = path;
    spec.translation = {1e9, 0, 0};
    EXPECT_THROW(MeshLoader::load(spec, "obstacles[2].mesh"), ScenarioError);
    std::remove(path.c_str());
    std::remove(far.c_str());
}

TEST(WorldLimits, SubnormalRadiusOrGridSpacingStillPrepareAWorld)
{
    // A subnormal cell times 1.25 rounds back to itself: the automatic field cell once grew forever.
    const double subnormal = std::numeric_limits<double>::denorm_min();
    for (int which = 0; which < 2; ++which)
    {
        Scenario s = portsOnTheXAxis();
        (which == 0 ? s.component.radius : s.routing.gridSpacing) = subnormal;
        s.obstacles.push_back({SphereSpec{{100, 20, 0}, 5.0}, "obstacles[0].sphere"});
        const auto world = World::build(s, smallField());
        const double h = world->fieldCellSize();
        const Eigen::Vector3d size = world->bounds().max - world->bounds().min;
        ASSERT_TRUE(std::isfinite(h) && h > 0.0);
        EXPECT_LE(size.prod() / (h * h * h), 200'000.0) << "the field keeps to its node cap";
        EXPECT_NEAR(world->distance({100, 0, 0}), 15.0, 1e-12);
    }
    // The port check still sees an obstacle on the port with a subnormal radius.
    Scenario s = portsOnTheXAxis();
    s.component.radius = subnormal;
    s.obstacles.push_back({SphereSpec{{0, 0, 0}, 1.0}, "obstacles[0].sphere"});
    try
    {
        World::build(s, smallField());
        ADD_FAILURE() << "a port inside a sphere was accepted";
    }
    catch (const ScenarioError &error)
    {
        EXPECT_EQ(error.keyPath(), "start.position");
    }
}

TEST(WorldLimits, TheTriangleLimitNamesTheFirstMeshPastItWhateverTheThreads)
{
    // Four meshes of 2, 2, 3 and 2 triangles under a limit of 6: the third passes it (2 + 2 + 3).
    Scenario s = portsOnTheXAxis();
    const int counts[] = {2, 2, 3, 2};
    for (int m = 0; m < 4; ++m)
    {
        std::vector<Vector3d> corners;
        for (int t = 0; t < counts[m]; ++t)
            for (const Vector3d &c : {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0)})
                corners.push_back(c + Vector3d(100 + 3 * t, 30, 10 * m));
        const std::string path = scenariotest::tempPath("limits", "m" + std::to_string(m) + ".stl");
        worldtest::writeBinaryStl(path, corners);
        MeshSpec mesh;
        mesh.file = path;
        s.obstacles.push_back({mesh, "obstacles[" + std::to_string(m) + "].mesh"});
    }
    for (int threads : {1, 2, 3, 4})
    {
        WorldOptions options = smallField();
        options.threads = threads;
        options.maxMeshTriangles = 6;
        try
        {
            World::build(s, options);
            ADD_FAILURE() << "9 triangles passed a limit of 6";
        }
        catch (const ScenarioError &error)
        {
            EXPECT_EQ(error.keyPath(), "obstacles[2].mesh.file") << threads << " threads";
            EXPECT_NE(std::string(error.what()).find("past 6 triangles, the limit of all meshes together"), std::string::npos);
        }
        options.maxMeshTriangles = 9;
        EXPECT_EQ(World::build(s, options)->triangleCount(), 9u);
    }
}

TEST(WorldLimits, ManySolidsAnswerExactlyAsBruteForce)
{
    // 3000 spheres and boxes (the solids' hierarchy) against a scan over closed forms.
    Scenario s = portsOnTheXAxis();
    s.bounds = Bounds{{-60, -60, -60}, {260, 60, 60}};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> x(-50, 250), yz(-50, 50), r(0.2, 3.0);
    std::vector<std::pair<Vector3d, double>> spheres;
    while (spheres.size() < 3000)
    {
        const Vector3d c(x(rng), yz(rng), yz(rng));
        const double radius = r(rng);
        if ((c - s.start.position).norm() < radius + 3 || (c - s.goal.position).norm() < radius + 3)
            continue;
        spheres.emplace_back(c, radius);
        s.obstacles.push_back({SphereSpec{c, radius}, "obstacles[" + std::to_string(spheres.size() - 1) + "].sphere"});
    }
    // Two identical spheres: ties go to the lower index, as the scan's did.
    s.obstacles.push_back({SphereSpec{spheres[7].first, spheres[7].second}, "obstacles[3000].sphere"});
    const auto world = World::build(s, smallField());
    for (int i = 0; i < 3000; ++i)
    {
        const Vector3d p(x(rng), yz(rng), yz(rng));
        double best = kInfinity;
        int nearest = -1;
        for (std::size_t k = 0; k < spheres.size(); ++k)
        {
            const double d = (p - spheres[k].first).norm() - spheres[k].second;
            if (d < best)
                best = d, nearest = static_cast<int>(k);
        }
        ASSERT_NEAR(world->distance(p), best, 1e-12) << p.transpose();
        const DistanceResult closest = world->closest(p);
        ASSERT_NEAR(closest.distance, best, 1e-12);
        ASSERT_EQ(closest.obstacle, nearest) << p.transpose();
    }
    const Vector3d onTwin = spheres[7].first + Vector3d(spheres[7].second + 0.5, 0, 0);
    EXPECT_EQ(world->closest(onTwin).obstacle, 7);
}

TEST(WorldLimits, BuildStopsWhenAsked)
{
    Scenario s = portsOnTheXAxis();
    s.obstacles.push_back({SphereSpec{{100, 20, 0}, 5.0}, "obstacles[0].sphere"});
    std::atomic<bool> cancel{true};
    EXPECT_THROW(World::build(s, smallField(), {}, StopToken(&cancel)), Cancelled);
    // Raised mid-way (at the distance field's progress report): the build stops there.
    cancel = false;
    std::vector<std::string> stages;
    EXPECT_THROW(World::build(s, smallField(),
                              [&](const std::string &stage, double) {
                                  stages.push_back(stage);
                                  if (stage == "distance field")
                                      cancel = true;
                              },
                              StopToken(&cancel)),
                 Cancelled);
    EXPECT_EQ(stages.back(), "distance field");
    cancel = false;
    EXPECT_NO_THROW(World::build(s, smallField(), {}, StopToken(&cancel)));
}
