#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>
#include <queue>
#include <string>

#include "SyntheticScenes.h"
#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/Roadmap.h"
#include "flexroute/statespace/Errors.h"

using namespace flexroute;
using flexroute::test::Scene;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();

    struct Ports
    {
        Pose start;
        Pose goal;
    };

    Ports onGridPorts() { return {Pose::make({10, 40, 40}, {1, 0, 0}), Pose::make({150, 40, 40}, {1, 0, 0})}; }

    Ports offGridPorts()
    {
        return {Pose::make({11.3, 42.7, 38.1}, {1, 0.1, -0.05}), Pose::make({148.2, 37.9, 41.4}, {1, -0.08, 0.1})};
    }

    RouterSettings smallSettings(SearchStrategy strategy, bool sweep)
    {
        RouterSettings s;
        s.gridSpacing = 10.0;
        s.directionResolution = 1;
        s.strategy = strategy;
        s.sweep = sweep;
        s.weights = RoutingWeights{1.0, 0.0, 0.5};
        s.timeLimit = 60.0;
        s.tubeRadius = 3.0;
        s.rules = ManufacturingRules(20.0, 4.0);
        return s;
    }

    /** Exhaustive Dijkstra over every node of V_p × V_D (dense arrays, std::priority_queue with lazy
        deletion), edges computed directly from the stencil and the scene; only the port connections
        are taken from a Roadmap built with the same settings. */
    double bruteForceCost(const Scene &scene, const Ports &ports, const RouterSettings &settings)
    {
        Roadmap roadmap(scene.environment(), ports.start, ports.goal, settings);
        roadmap.connectPorts();
        const SpatialGrid &grid = roadmap.grid();
        const Stencil &stencil = roadmap.stencil();
        const int nd = roadmap.directions().size();
        const std::size_t real = static_cast<std::size_t>(grid.pointCount()) * nd;
        const std::size_t startNode = real, goalNode = real + 1;
        std::vector<double> dist(real + 2, kInf);
        std::vector<char> done(real + 2, 0);
        using Item = std::pair<double, std::size_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        dist[startNode] = 0.0;
        queue.push({0.0, startNode});
        const auto relax = [&](std::size_t u, std::size_t v, double c) {
            if (dist[u] + c < dist[v])
            {
                dist[v] = dist[u] + c;
                queue.push({dist[v], v});
            }
        };
        while (!queue.empty())
        {
            const auto [d, u] = queue.top();
            queue.pop();
            if (done[u])
                continue;
            done[u] = 1;
            if (u == goalNode)
                return d;
            if (u == startNode)
            {
                for (std::size_t i = 0; i < roadmap.startConnections().size(); ++i)
                    if (roadmap.startConnectionFree(static_cast<int>(i)))
                        relax(u, static_cast<std::size_t>(roadmap.startConnections()[i].node),
                              roadmap.startConnections()[i].cost);
                if (roadmap.directConnection())
                    relax(u, goalNode, roadmap.directConnection()->cost);
                continue;
            }
            const std::int64_t point = static_cast<std::int64_t>(u) / nd;
            const int dir = static_cast<int>(u % nd);
            const Eigen::Vector3i p = grid.coordinates(point);
            const auto &edges = stencil.edges(dir);
            for (std::size_t k = 0; k < edges.size(); ++k)
            {
                const Eigen::Vector3i q = p + edges[k].offset;
                if (!grid.contains(q))
                    continue;
                const ConstructionSegment segment = edges[k].segment.translated(grid.position(p));
                if (!grid.inBounds(segment.corner()) || !scene.segmentFree(segment))
                    continue;
                const double cost = settings.weights.clearance > 0.0
                                        ? roadmap.segmentCost(segment)
                                        : settings.weights.length * segment.length() + settings.weights.segments;
                relax(u, static_cast<std::size_t>(grid.index(q)) * nd + edges[k].dirOut, cost);
            }
            const int j = roadmap.goalConnectionIndex(static_cast<std::uint64_t>(u));
            if (j >= 0 && roadmap.goalConnectionFree(j))
                relax(u, goalNode, roadmap.goalConnections()[static_cast<std::size_t>(j)].cost);
        }
        return kInf;
    }

    /** Checks a solved route against the ports, the rules, the scene and its reported cost. */
    void expectValidRoute(const RouterResult &result, const Scene &scene, const Ports &ports,
                          const RouterSettings &settings)
    {
        ASSERT_EQ(result.status, RouterStatus::Solved) << result.message;
        const Route &route = result.route;
        ASSERT_FALSE(route.empty());
        EXPECT_LT((route.startPose().position - ports.start.position).norm(), 1e-9);
        EXPECT_LT((route.startPose().direction - ports.start.direction).norm(), 1e-9);
        EXPECT_LT((route.endPose().position - ports.goal.position).norm(), 1e-9);
        EXPECT_LT((route.endPose().direction - ports.goal.direction).norm(), 1e-9);
        const auto joint = route.maxJointError();
        EXPECT_LT(joint.first, 1e-9);
        EXPECT_LT(joint.second, 1e-9);
        for (const RuleViolation &v : route.checkManufacturing(settings.rules))
            ADD_FAILURE() << v.message();
        double cost = 0.0;
        for (const ConstructionSegment &segment : route.segments())
        {
            EXPECT_TRUE(scene.segmentFree(segment));
            for (const Eigen::Vector3d &p : {segment.start(), segment.corner(), segment.end()})
                EXPECT_TRUE(scene.bounds.contains(p.cwiseMax(scene.bounds.min).cwiseMin(scene.bounds.max)) &&
                            (p - p.cwiseMax(scene.bounds.min).cwiseMin(scene.bounds.max)).norm() < 1e-9);
            cost += settings.weights.length * segment.length() + settings.weights.segments;
        }
        if (settings.weights.clearance == 0.0)
        {
            EXPECT_NEAR(result.cost, cost, 1e-9 * cost);
        }
    }

    struct Case
    {
        const char *scene;
        SearchStrategy strategy;
        bool sweep;
        bool offGrid;
    };

    Scene sceneNamed(const std::string &name)
    {
        return name == "free" ? test::freeScene() : test::wallScene();
    }

    bool admissible(SearchStrategy s)
    {
        return s == SearchStrategy::Dijkstra || s == SearchStrategy::BiDijkstra || s == SearchStrategy::AStarEuclid;
    }

    class StrategyVsBruteForce : public ::testing::TestWithParam<Case>
    {
    };
}  // namespace

TEST_P(StrategyVsBruteForce, CostMatchesExhaustiveDijkstra)
{
    const Case c = GetParam();
    const Scene scene = sceneNamed(c.scene);
    const Ports ports = c.offGrid ? offGridPorts() : onGridPorts();
    const RouterSettings settings = smallSettings(c.strategy, c.sweep);
    static std::map<std::string, double> optimumCache;
    const std::string key = std::string(c.scene) + (c.offGrid ? "-off" : "-on");
    if (!optimumCache.count(key))
        optimumCache[key] = bruteForceCost(scene, ports, settings);
    const double optimum = optimumCache[key];
    ASSERT_TRUE(std::isfinite(optimum));

    NominalRouter router(scene.environment(), ports.start, ports.goal, settings);
    const RouterResult result = router.solve();
    expectValidRoute(result, scene, ports, settings);
    EXPECT_GE(result.cost, optimum - 1e-9 * optimum);
    if (admissible(c.strategy))
    {
        EXPECT_NEAR(result.cost, optimum, 1e-9 * optimum) << "route " << result.route.length();
    }
    else
    {
        EXPECT_LE(result.cost, 1.1 * optimum);
    }
    EXPECT_GT(result.stats.heapExtractions, 0u);
    EXPECT_GT(result.stats.edgesChecked, 0u);
}

namespace
{
    std::vector<Case> allCases()
    {
        std::vector<Case> cases;
        for (const char *scene : {"free", "wall"})
            for (SearchStrategy s : {SearchStrategy::Dijkstra, SearchStrategy::BiDijkstra, SearchStrategy::AStarEuclid,
                                     SearchStrategy::AStarSweep, SearchStrategy::BiAStar})
                for (bool sweep : {false, true})
                    cases.push_back({scene, s, sweep, false});
        for (SearchStrategy s : {SearchStrategy::Dijkstra, SearchStrategy::BiDijkstra, SearchStrategy::AStarEuclid,
                                 SearchStrategy::AStarSweep, SearchStrategy::BiAStar})
            cases.push_back({"wall", s, true, true});
        return cases;
    }

    std::string caseName(const ::testing::TestParamInfo<Case> &info)
    {
        std::string name = std::string(info.param.scene) + "_" + toString(info.param.strategy) +
                           (info.param.sweep ? "_sweep" : "_nosweep") + (info.param.offGrid ? "_offgrid" : "");
        for (char &ch : name)
            if (ch == '-')
                ch = '_';
        return name;
    }
}  // namespace

INSTANTIATE_TEST_SUITE_P(Scenes, StrategyVsBruteForce, ::testing::ValuesIn(allCases()), caseName);

TEST(NominalRouter, WallForcesTheRouteThroughTheHole)
{
    const Scene scene = test::wallScene();
    const Ports ports = onGridPorts();
    const RouterSettings settings = smallSettings(SearchStrategy::AStarSweep, true);
    NominalRouter router(scene.environment(), ports.start, ports.goal, settings);
    const RouterResult result = router.solve();
    expectValidRoute(result, scene, ports, settings);
    // Where the route crosses x = 60 it is inside the hole (y in [48, 72], z in [18, 42]) by the tube radius.
    bool crossed = false;
    for (const CurveSample &s : result.route.sample(0.5))
        if (std::abs(s.position.x() - 60.0) < 0.3)
        {
            crossed = true;
            EXPECT_GE(s.position.y(), 48.0 + 3.0 - 1e-9);
            EXPECT_LE(s.position.y(), 72.0 - 3.0 + 1e-9);
            EXPECT_GE(s.position.z(), 18.0 + 3.0 - 1e-9);
            EXPECT_LE(s.position.z(), 42.0 - 3.0 + 1e-9);
        }
    EXPECT_TRUE(crossed);
    EXPECT_GE(result.route.bendCount(), 2);
}

TEST(NominalRouter, FreeSpaceStraightRouteIsTheSegment)
{
    const Scene scene = test::freeScene();
    const Ports ports = onGridPorts();
    const RouterSettings settings = smallSettings(SearchStrategy::AStarEuclid, false);
    NominalRouter router(scene.environment(), ports.start, ports.goal, settings);
    const RouterResult result = router.solve();
    expectValidRoute(result, scene, ports, settings);
    EXPECT_NEAR(result.route.length(), 140.0, 1e-9);
    EXPECT_EQ(result.route.bendCount(), 0);
}

TEST(NominalRouter, SealedGoalGivesNoRouteAfterFewExpansions)
{
    const Scene scene = test::sealedScene();
    const Ports ports{Pose::make({10, 40, 40}, {1, 0, 0}), Pose::make({95, 40, 40}, {1, 0, 0})};
    for (SearchStrategy s : {SearchStrategy::Dijkstra, SearchStrategy::AStarSweep, SearchStrategy::BiAStar})
    {
        NominalRouter router(scene.environment(), ports.start, ports.goal, smallSettings(s, true));
        const RouterResult result = router.solve();
        EXPECT_EQ(result.status, RouterStatus::NoRoute) << toString(s);
        EXPECT_NE(result.message.find("no route at this resolution"), std::string::npos) << result.message;
        EXPECT_FALSE(std::isfinite(result.stats.sweepOptimum));
        // The roadmap has 17·9·9·26 = 35,802 nodes; the goal side runs dry inside the box long before.
        EXPECT_LT(result.stats.heapExtractions, 2000u) << toString(s);
    }
}

TEST(NominalRouter, SealedGoalWithoutSweepIsStillDefinite)
{
    const Scene scene = test::sealedScene();
    const Ports ports{Pose::make({10, 40, 40}, {1, 0, 0}), Pose::make({95, 40, 40}, {1, 0, 0})};
    NominalRouter router(scene.environment(), ports.start, ports.goal,
                         smallSettings(SearchStrategy::BiDijkstra, false));
    const RouterResult result = router.solve();
    EXPECT_EQ(result.status, RouterStatus::NoRoute);
    EXPECT_LT(result.stats.heapExtractions, 2000u);
}

TEST(NominalRouter, ClearanceWeightedCostMatchesExhaustiveDijkstra)
{
    const Scene scene = test::wallScene();
    const Ports ports = onGridPorts();
    for (SearchStrategy s : {SearchStrategy::Dijkstra, SearchStrategy::AStarEuclid})
    {
        RouterSettings settings = smallSettings(s, false);
        settings.weights = RoutingWeights{1.0, 0.02, 0.0};
        const double optimum = bruteForceCost(scene, ports, settings);
        NominalRouter router(scene.environment(), ports.start, ports.goal, settings);
        const RouterResult result = router.solve();
        expectValidRoute(result, scene, ports, settings);
        EXPECT_NEAR(result.cost, optimum, 1e-9 * optimum);
        EXPECT_GT(result.cost, result.route.length());  // the clearance term is there
    }
}

TEST(Roadmap, ClearanceIntegralIsExactForQuadraticFields)
{
    const Scene scene = test::freeScene();
    RoutingEnvironment env = scene.environment();
    env.clearanceCost = [](const Eigen::Vector3d &p) { return 0.25 + 0.01 * p.x() + 1e-4 * p.x() * p.x(); };
    RouterSettings settings = smallSettings(SearchStrategy::Dijkstra, false);
    settings.weights = RoutingWeights{2.0, 3.0, 5.0};
    const Roadmap roadmap(env, onGridPorts().start, onGridPorts().goal, settings);
    const ConstructionSegment line = ConstructionSegment::line({10, 5, 5}, {1, 0, 0}, 50.0);
    // ∫_10^60 (0.25 + 0.01x + 1e-4 x²) dx
    const auto antiderivative = [](double x) { return 0.25 * x + 0.005 * x * x + 1e-4 * x * x * x / 3.0; };
    const double expected = antiderivative(60.0) - antiderivative(10.0);
    EXPECT_NEAR(roadmap.clearanceIntegral(line), expected, 1e-9);
    const double area = 3.14159265358979323846 * 9.0;
    EXPECT_NEAR(roadmap.segmentCost(line), 2.0 * 50.0 + 3.0 * area * expected + 5.0, 1e-9);
}

TEST(NominalRouter, LimitsAndCancellation)
{
    const Scene scene = test::wallScene();
    const Ports ports = onGridPorts();
    {
        RouterSettings settings = smallSettings(SearchStrategy::Dijkstra, false);
        settings.timeLimit = 1e-7;
        NominalRouter router(scene.environment(), ports.start, ports.goal, settings);
        const RouterResult result = router.solve();
        EXPECT_EQ(result.status, RouterStatus::TimeLimit);
        EXPECT_NE(result.message.find("time limit"), std::string::npos);
    }
    {
        std::atomic<bool> cancel{true};
        NominalRouter router(scene.environment(), ports.start, ports.goal,
                             smallSettings(SearchStrategy::AStarSweep, true));
        EXPECT_EQ(router.solve(&cancel).status, RouterStatus::Cancelled);
    }
    {
        RouterSettings settings = smallSettings(SearchStrategy::Dijkstra, false);
        settings.memoryLimit = 20000;
        NominalRouter router(scene.environment(), ports.start, ports.goal, settings);
        const RouterResult result = router.solve();
        EXPECT_EQ(result.status, RouterStatus::MemoryLimit);
        EXPECT_NE(result.message.find("memory cap"), std::string::npos) << result.message;
    }
}

TEST(NominalRouter, ProgressIsReportedAndResultsAreDeterministic)
{
    const Scene scene = test::wallScene();
    const Ports ports = offGridPorts();
    std::vector<std::string> phases;
    const RouterSettings settings = smallSettings(SearchStrategy::BiAStar, true);
    NominalRouter first(scene.environment(), ports.start, ports.goal, settings);
    const RouterResult a = first.solve(nullptr, [&phases](const RouterProgress &p) { phases.push_back(p.phase); });
    NominalRouter second(scene.environment(), ports.start, ports.goal, settings);
    const RouterResult b = second.solve();
    ASSERT_TRUE(a.solved());
    ASSERT_TRUE(b.solved());
    EXPECT_EQ(a.cost, b.cost);
    EXPECT_EQ(a.stats.heapExtractions, b.stats.heapExtractions);
    ASSERT_EQ(a.route.segmentCount(), b.route.segmentCount());
    for (std::size_t i = 0; i < a.route.segmentCount(); ++i)
        EXPECT_EQ(a.route.segments()[i].end(), b.route.segments()[i].end());
    ASSERT_GE(phases.size(), 3u);
    EXPECT_EQ(phases.front(), "prepare");
    EXPECT_EQ(phases.back(), "done");
}

TEST(NominalRouter, BadInputThrows)
{
    const Scene scene = test::freeScene();
    RouterSettings settings = smallSettings(SearchStrategy::Dijkstra, false);
    EXPECT_THROW(NominalRouter(scene.environment(), Pose::make({500, 0, 0}, {1, 0, 0}), onGridPorts().goal, settings)
                     .solve(),
                 InvalidArgument);
    settings.gridSpacing = -1.0;
    EXPECT_THROW(NominalRouter(scene.environment(), onGridPorts().start, onGridPorts().goal, settings), InvalidArgument);
    settings = smallSettings(SearchStrategy::Dijkstra, false);
    RoutingEnvironment env = scene.environment();
    env.isSegmentFree = nullptr;
    EXPECT_THROW(NominalRouter(env, onGridPorts().start, onGridPorts().goal, settings), InvalidArgument);
    env = scene.environment();
    env.clearanceCost = nullptr;
    settings.weights.clearance = 1.0;
    EXPECT_THROW(NominalRouter(env, onGridPorts().start, onGridPorts().goal, settings).solve(), InvalidArgument);
}
