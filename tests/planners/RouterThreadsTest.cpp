// The thread count changes how the world is prepared and how the R³ sweep runs (π_S and π_G on two
// threads, or one after the other), never the answer: the same route bit for bit and the same
// search statistics, on a world with a triangle mesh (whose hierarchy is built in parallel) and
// primitives.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/Sweep.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        /** Writes a closed torus (axis x, centre \e center) as an OBJ of \e around × \e tube quads,
            its vertices on the true surface; returns the file name. */
        std::string writeTorusObj(const std::string &name, const Eigen::Vector3d &center, double major, double minor,
                                  int around, int tube)
        {
            const std::string path = std::string(FLEXROUTE_BINARY_DIR) + "/" + name;
            std::ofstream out(path);
            for (int i = 0; i < around; ++i)
                for (int j = 0; j < tube; ++j)
                {
                    const double u = 2.0 * kPi * i / around, v = 2.0 * kPi * j / tube;
                    const double r = major + minor * std::cos(v);
                    out << "v " << center.x() + minor * std::sin(v) << ' ' << center.y() + r * std::cos(u) << ' '
                        << center.z() + r * std::sin(u) << '\n';
                }
            const auto index = [&](int i, int j) { return 1 + ((i + around) % around) * tube + (j + tube) % tube; };
            for (int i = 0; i < around; ++i)
                for (int j = 0; j < tube; ++j)
                {
                    out << "f " << index(i, j) << ' ' << index(i + 1, j) << ' ' << index(i + 1, j + 1) << '\n';
                    out << "f " << index(i, j) << ' ' << index(i + 1, j + 1) << ' ' << index(i, j + 1) << '\n';
                }
            return path;
        }

        /** The library's three-tori with its middle torus as a 6144-triangle mesh. */
        Scenario toriWithMesh()
        {
            Scenario scenario = readScenario(FLEXROUTE_SOURCE_DIR "/scenarios/three-tori.yaml");
            for (ObstacleSpec &obstacle : scenario.obstacles)
                if (const TorusSpec *torus = std::get_if<TorusSpec>(&obstacle.shape);
                    torus != nullptr && torus->center.y() > 50.0)
                {
                    MeshSpec mesh;
                    mesh.file = writeTorusObj("router-threads-torus.obj", torus->center, torus->majorRadius,
                                              torus->minorRadius, 96, 32);
                    mesh.fileAsWritten = mesh.file;
                    obstacle = ObstacleSpec{mesh, obstacle.keyPath};
                }
            return scenario;
        }

        RouterResult routeWith(const Scenario &scenario, int threads)
        {
            WorldOptions options;
            options.threads = threads;
            const std::shared_ptr<const World> world = World::build(scenario, options);
            EXPECT_GT(world->triangleCount(), 6000u);
            RoutingSettings settings = scenario.routing;
            settings.threads = threads;
            NominalRouter router(makeWorldEnvironment(world, scenario.component), RouteRequest::fromScenario(scenario),
                                 settings);
            return router.solve();
        }
    }  // namespace

    TEST(RouterThreads, OneAndTwoThreadsGiveTheSameRouteAndStatistics)
    {
        const Scenario scenario = toriWithMesh();
        const RouterResult one = routeWith(scenario, 1);
        const RouterResult two = routeWith(scenario, 2);
        ASSERT_TRUE(one.solved()) << one.message;
        ASSERT_TRUE(two.solved()) << two.message;

        // The route, bit for bit: every piece and a dense sampling of it.
        ASSERT_EQ(one.route.segmentCount(), two.route.segmentCount());
        EXPECT_EQ(one.route.length(), two.route.length());
        EXPECT_EQ(one.cost, two.cost);
        const auto a = one.route.sample(0.5), b = two.route.sample(0.5);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            EXPECT_EQ(a[i].position, b[i].position) << "sample " << i;
            EXPECT_EQ(a[i].tangent, b[i].tangent) << "sample " << i;
        }
        // It threads the meshed torus (centre (200, 73.5, 0), hole radius 10).
        bool throughMesh = false;
        for (const CurveSample &s : a)
            if (std::abs(s.position.x() - 200.0) < 0.5)
                throughMesh = std::hypot(s.position.y() - 73.5, s.position.z()) < 10.0;
        EXPECT_TRUE(throughMesh);

        // Statistics that describe the search, not its scheduling.
        EXPECT_EQ(one.stats.heapExtractions, two.stats.heapExtractions);
        EXPECT_EQ(one.stats.heapSize, two.stats.heapSize);
        EXPECT_EQ(one.stats.nodesTouched, two.stats.nodesTouched);
        EXPECT_EQ(one.stats.edgesChecked, two.stats.edgesChecked);
        EXPECT_EQ(one.stats.roadmapNodes, two.stats.roadmapNodes);
        EXPECT_EQ(one.stats.routeNodes, two.stats.routeNodes);
        EXPECT_EQ(one.stats.searches, two.stats.searches);
        EXPECT_EQ(one.stats.exclusionFactor, two.stats.exclusionFactor);
        EXPECT_EQ(one.stats.sweepOptimum, two.stats.sweepOptimum);
        // One thread tests each grid edge once (the cache is shared); two may both test an edge
        // before either has stored it, but never more than once each.
        EXPECT_GE(two.stats.sweepEdgesChecked, one.stats.sweepEdgesChecked);
        EXPECT_LE(two.stats.sweepEdgesChecked, 2 * one.stats.sweepEdgesChecked);
        std::printf("[router threads] sweep edges tested: %llu with 1 thread, %llu with 2\n",
                    static_cast<unsigned long long>(one.stats.sweepEdgesChecked),
                    static_cast<unsigned long long>(two.stats.sweepEdgesChecked));
    }

    TEST(RouterThreads, SweepFieldsAreIdenticalOnOneAndTwoThreads)
    {
        const Scenario scenario = readScenario(FLEXROUTE_SOURCE_DIR "/scenarios/three-tori.yaml");
        const std::shared_ptr<const World> world = World::build(scenario);
        const RoutingEnvironment environment = makeWorldEnvironment(world, scenario.component);
        const SpatialGrid grid(*scenario.bounds, 10.0);
        const auto run = [&](int threads) {
            // A fresh Sweep each time: its edge cache must not carry over.
            // With a clearance weight, so that the field costs use the world's clearance cost too.
            const Sweep sweep(grid, environment, RoutingCost(RoutingWeights{1.0, 0.5, 0.0}, 5.0, 2.5, environment.clearanceCost));
            return sweep.run(scenario.start.position, scenario.goal.position,
                             std::chrono::steady_clock::time_point::max(), nullptr, threads);
        };
        const SweepResult one = run(1), two = run(2);
        ASSERT_EQ(one.status, SweepResult::Status::Complete);
        ASSERT_EQ(two.status, SweepResult::Status::Complete);
        ASSERT_TRUE(std::isfinite(one.optimum));
        EXPECT_EQ(one.optimum, two.optimum);
        EXPECT_EQ(one.largestFinite, two.largestFinite);
        ASSERT_EQ(one.fromStart.size(), two.fromStart.size());
        std::size_t differing = 0;
        for (std::size_t i = 0; i < one.fromStart.size(); ++i)
            differing += (one.fromStart[i] != two.fromStart[i]) + (one.fromGoal[i] != two.fromGoal[i]);
        EXPECT_EQ(differing, 0u);
        // No path is shorter than the straight 400 mm between the ports.
        EXPECT_GT(one.optimum, 400.0);
    }

    TEST(RouterThreads, ZeroThreadsIsRejectedWithTheSettingsName)
    {
        RoutingSettings settings;
        settings.threads = 0;
        try
        {
            settings.validate();
            FAIL() << "threads = 0 accepted";
        }
        catch (const InvalidArgument &error)
        {
            EXPECT_NE(std::string(error.what()).find("threads = 0"), std::string::npos) << error.what();
        }
    }
}  // namespace flexroute
