#include <gtest/gtest.h>

#include <cmath>

#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/scenarios/World.h"

using namespace flexroute;

namespace
{
    ObstacleSpec box(const Eigen::Vector3d &center, const Eigen::Vector3d &size)
    {
        BoxSpec b;
        b.center = center;
        b.size = size;
        return {b, "box"};
    }

    /** A bulkhead at x (4 thick) spanning y -100..200, z -100..100 with a 40 x 40 opening at (cy, 0). */
    void addBulkhead(Scenario &s, double x, double cy)
    {
        s.obstacles.push_back(box({x, 50, -60}, {4, 300, 80}));
        s.obstacles.push_back(box({x, 50, 60}, {4, 300, 80}));
        const double lowTop = cy - 20, highBottom = cy + 20;
        s.obstacles.push_back(box({x, (-100 + lowTop) / 2, 0}, {4, lowTop + 100, 40}));
        s.obstacles.push_back(box({x, (highBottom + 200) / 2, 0}, {4, 200 - highBottom, 40}));
        TorusSpec t;
        t.center = Eigen::Vector3d(x, cy, 0);
        t.axis = Eigen::Vector3d::UnitX();
        t.majorRadius = 20;
        t.minorRadius = 10;
        s.obstacles.push_back({t, "torus"});
    }

    /** The paper's academic example as issue 3 describes it, built in code. */
    Scenario threeTori()
    {
        Scenario s;
        s.name = "three-tori";
        Bounds b;
        b.min = Eigen::Vector3d(-20, -100, -100);
        b.max = Eigen::Vector3d(420, 200, 100);
        s.bounds = b;
        addBulkhead(s, 100, 0);
        addBulkhead(s, 200, 73.5);
        addBulkhead(s, 300, 0);
        s.component.radius = 5;
        s.component.minBendRadius = 40;
        s.component.bendRadii = {40};
        s.component.minStraightLength = 10;
        s.start = Pose::make({0, 0, 0}, {1, 0, 0});
        s.goal = Pose::make({400, 0, 0}, {1, 0, 0});
        return s;
    }

    const std::shared_ptr<const World> &toriWorld()
    {
        static const std::shared_ptr<const World> world = World::build(threeTori());
        return world;
    }

    RouterResult routeTori(SearchStrategy strategy, bool sweep, bool polish = false, double spacing = 10.0)
    {
        const Scenario scenario = threeTori();
        RoutingSettings settings = scenario.routing;
        settings.strategy = strategy;
        settings.sweep = sweep;
        settings.polish = polish;  // off: the strategies' grid routes, as Table 1 compares them
        settings.gridSpacing = spacing;
        NominalRouter router(makeWorldEnvironment(toriWorld(), scenario.component), RouteRequest::fromScenario(scenario),
                             settings);
        return router.solve();
    }

    void expectFeasible(const RouterResult &result, const Scenario &scenario)
    {
        ASSERT_TRUE(result.solved()) << result.message;
        EXPECT_TRUE(toriWorld()->isRouteFree(result.route, 5.0, 5.0, 5.0));
        EXPECT_TRUE(result.route.checkManufacturing(scenario.component.rules()).empty());
        EXPECT_LT((result.route.startPose().position - scenario.start.position).norm(), 1e-9);
        EXPECT_LT((result.route.endPose().position - scenario.goal.position).norm(), 1e-9);
        EXPECT_LT((result.route.endPose().direction - scenario.goal.direction).norm(), 1e-9);
        EXPECT_LT(result.route.maxJointError().first, 1e-9);
        EXPECT_NEAR(result.cost, result.route.length(), 1e-9 * result.cost);  // w_L = 1 only
    }
}  // namespace

TEST(ThreeTori, AStarWithSweepThreadsAllThreeTori)
{
    const Scenario scenario = threeTori();
    const RouterResult result = routeTori(SearchStrategy::AStarSweep, true);
    expectFeasible(result, scenario);
    // Straight distance 400; the paper reports 465.94–466.43 on its reconstruction and resolution.
    EXPECT_GT(result.route.length(), 430.0);
    EXPECT_LT(result.route.length(), 470.0);
    // Through the middle torus: the route reaches y > 50 near x = 200.
    bool nearMiddle = false;
    for (const CurveSample &s : result.route.sample(1.0))
        if (std::abs(s.position.x() - 200.0) < 1.0)
            nearMiddle = std::abs(s.position.y() - 73.5) < 10.0 && std::abs(s.position.z()) < 10.0;
    EXPECT_TRUE(nearMiddle);
    EXPECT_LT(result.stats.heapExtractions, 10u * result.stats.routeNodes);
}

TEST(ThreeTori, SweepHeuristicStaysWithinHalfAPercentOfTheAdmissibleSearch)
{
    const Scenario scenario = threeTori();
    const RouterResult exact = routeTori(SearchStrategy::AStarEuclid, true);
    const RouterResult fast = routeTori(SearchStrategy::AStarSweep, true);
    const RouterResult bidirectional = routeTori(SearchStrategy::BiAStar, true);
    expectFeasible(exact, scenario);
    expectFeasible(fast, scenario);
    expectFeasible(bidirectional, scenario);
    ASSERT_EQ(exact.stats.exclusionFactor, fast.stats.exclusionFactor);
    EXPECT_GE(fast.cost, exact.cost - 1e-9 * exact.cost);
    EXPECT_LE(fast.cost, 1.005 * exact.cost);
    EXPECT_LE(bidirectional.cost, 1.005 * exact.cost);
    EXPECT_LT(fast.stats.heapExtractions, exact.stats.heapExtractions);
}

TEST(ThreeTori, PolishedTenMillimetreRouteBeatsTheFiveMillimetreGrid)
{
    // Fig. 6(b): the 5 mm grid finds a shorter route than the 10 mm grid; polishing the 10 mm route
    // (the default) must do at least as well as the finer grid search, an independent reference.
    const Scenario scenario = threeTori();
    const RouterResult coarse = routeTori(SearchStrategy::AStarSweep, true);
    const RouterResult fine = routeTori(SearchStrategy::AStarSweep, true, false, 5.0);
    const RouterResult polished = routeTori(SearchStrategy::AStarSweep, true, true);
    expectFeasible(coarse, scenario);
    expectFeasible(fine, scenario);
    expectFeasible(polished, scenario);
    EXPECT_LT(fine.cost, coarse.cost);
    EXPECT_LT(polished.cost, fine.cost);
    EXPECT_EQ(polished.stats.polish.gridCost, coarse.cost);
    EXPECT_LE(polished.route.bendCount(), coarse.route.bendCount());
    ::testing::Test::RecordProperty("grid_10mm", std::to_string(coarse.cost));
    ::testing::Test::RecordProperty("grid_5mm", std::to_string(fine.cost));
    ::testing::Test::RecordProperty("polished_10mm", std::to_string(polished.cost));
}

TEST(ThreeTori, LibrarySealedBoxHasNoRoute)
{
    const Scenario scenario = readScenario(std::string(FLEXROUTE_SOURCE_DIR) + "/scenarios/sealed-box.yaml");
    const std::shared_ptr<const World> world = World::build(scenario);
    NominalRouter router(makeWorldEnvironment(world, scenario.component), RouteRequest::fromScenario(scenario),
                         scenario.routing);
    const RouterResult result = router.solve();
    EXPECT_EQ(result.status, RouterStatus::NoRoute) << result.message;
    EXPECT_EQ(result.stats.proof, NoRouteProof::NoFreeTube);  // the free-tube flood, before any sweep
    // Without the proof: the sweep finds p_G unreachable and the completeness pass decides.
    RoutingSettings settings = scenario.routing;
    settings.freeTubeProof = false;
    NominalRouter searching(makeWorldEnvironment(world, scenario.component), RouteRequest::fromScenario(scenario),
                            settings);
    const RouterResult searched = searching.solve();
    EXPECT_EQ(searched.status, RouterStatus::NoRoute) << searched.message;
    EXPECT_EQ(searched.stats.proof, NoRouteProof::RoadmapExhausted);
    EXPECT_FALSE(std::isfinite(searched.stats.sweepOptimum));
}
