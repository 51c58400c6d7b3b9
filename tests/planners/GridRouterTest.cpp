#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>

#include "SyntheticScenes.h"
#include "flexroute/planners/GridRouter.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/planners/WorldValidityChecker.h"
#include "flexroute/scenarios/RouteCollisionTest.h"
#include "flexroute/statespace/RouteMotionValidator.h"
#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/planners/RoutingEnvironment.h"
#include "flexroute/statespace/RouteMotionValidator.h"
#include "flexroute/statespace/RouteStateSpace.h"

using namespace flexroute;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    RoutingSettings wallSettings()
    {
        RoutingSettings s;
        s.gridSpacing = 10.0;
        s.directionResolution = 1;
        return s;
    }


    std::shared_ptr<RouteStateSpace> spaceFor(const Bounds &bounds, const ManufacturingRules &rules)
    {
        auto space = std::make_shared<RouteStateSpace>(rules);
        space->setBounds(bounds.min, bounds.max);
        return space;
    }

    void setPorts(og::SimpleSetup &ss, const Pose &start, const Pose &goal)
    {
        ob::ScopedState<> s(ss.getStateSpace());
        ob::ScopedState<> g(ss.getStateSpace());
        PoseStateSpace::setPose(s.get(), start);
        PoseStateSpace::setPose(g.get(), goal);
        ss.setStartAndGoalStates(s, g);
    }

    /** Steering between consecutive path states reproduces the router's route exactly. */
    void expectPathReproducesRoute(const og::PathGeometric &path, const RouteStateSpace &space, const Route &route)
    {
        ASSERT_GE(path.getStateCount(), 2u);
        Route rebuilt;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const SteeredPath steered = space.steer(path.getState(i), path.getState(i + 1));
            ASSERT_TRUE(steered.connected()) << "joint " << i;
            rebuilt.append(steered.toRoute());
        }
        EXPECT_NEAR(rebuilt.length(), route.length(), 1e-9 * route.length());
        EXPECT_EQ(rebuilt.bendCount(), route.bendCount());
        for (int k = 0; k <= 50; ++k)
        {
            const double s = route.length() * k / 50.0;
            EXPECT_LT((rebuilt.evaluate(s).position - route.evaluate(s).position).norm(), 1e-9) << "s = " << s;
        }
    }
}  // namespace

TEST(GridRouter, SolvesInSimpleSetupThroughRepeatedSolveAndClear)
{
    const test::Scene scene = test::wallScene();
    const RoutingSettings settings = wallSettings();
    auto space = spaceFor(scene.bounds, test::componentRules());
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State *) { return true; });
    setPorts(ss, Pose::make({10, 40, 40}, {1, 0, 0}), Pose::make({150, 40, 40}, {1, 0, 0}));
    auto planner = std::make_shared<GridRouter>(ss.getSpaceInformation(), scene.environment(), settings, test::kTubeRadius);
    ss.setPlanner(planner);
    double firstLength = 0.0;
    for (int cycle = 0; cycle < 3; ++cycle)
    {
        ASSERT_EQ(ss.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << "cycle " << cycle;
        const og::PathGeometric &path = ss.getSolutionPath();
        const Route &route = planner->lastResult().route;
        expectPathReproducesRoute(path, *space, route);
        EXPECT_LT((PoseStateSpace::getPose(path.getState(0)).position - Eigen::Vector3d(10, 40, 40)).norm(), 1e-9);
        EXPECT_LT((PoseStateSpace::getPose(path.getState(path.getStateCount() - 1)).position -
                   Eigen::Vector3d(150, 40, 40))
                      .norm(),
                  1e-9);
        for (const ConstructionSegment &segment : route.segments())
            EXPECT_TRUE(scene.segmentFree(segment));
        if (cycle == 0)
            firstLength = route.length();
        EXPECT_EQ(route.length(), firstLength);

        ob::PlannerData data(ss.getSpaceInformation());
        planner->getPlannerData(data);
        EXPECT_GT(data.numVertices(), path.getStateCount());
        EXPECT_EQ(data.numStartVertices(), 1u);
        EXPECT_EQ(data.numGoalVertices(), 1u);
        EXPECT_EQ(data.properties.count("expansions INTEGER"), 1u);
        EXPECT_NEAR(std::stod(planner->getPlannerProgressProperties().at("best cost REAL")()), planner->lastResult().cost,
                    1e-5);  // std::to_string keeps six decimals
        ss.clear();
        EXPECT_EQ(planner->lastResult().route.segmentCount(), 0u);
    }
}

TEST(GridRouter, ParametersAreDeclared)
{
    const test::Scene scene = test::freeScene();
    const RoutingSettings settings = wallSettings();
    auto space = spaceFor(scene.bounds, test::componentRules());
    auto si = std::make_shared<ob::SpaceInformation>(space);
    GridRouter planner(si, scene.environment(), settings, test::kTubeRadius);
    for (const char *name : {"grid_spacing", "direction_resolution", "strategy", "sweep", "weight_length",
                             "weight_clearance", "weight_segments", "exclusion_start", "exclusion_step",
                             "lazy_edge_tests"})
        EXPECT_TRUE(planner.params().hasParam(name)) << name;
    EXPECT_TRUE(planner.params().setParam("grid_spacing", "20"));
    EXPECT_EQ(planner.getGridSpacing(), 20.0);
    EXPECT_TRUE(planner.params().setParam("strategy", "bidijkstra"));
    EXPECT_EQ(planner.settings().strategy, SearchStrategy::BiDijkstra);
    EXPECT_EQ(planner.params().getParams().at("strategy")->getValue(), "bidijkstra");
    EXPECT_EQ(planner.params().getParams().at("strategy")->getRangeSuggestion(),
              "dijkstra,bidijkstra,astar-euclid,astar-sweep,bi-astar,astar-pose");
    EXPECT_TRUE(planner.params().setParam("lazy_edge_tests", "0"));
    EXPECT_FALSE(planner.settings().lazyEdgeTests);
    EXPECT_THROW(planner.setStrategyName("warp"), InvalidArgument);
    EXPECT_FALSE(planner.params().setParam("strategy", "1"));  // names, not numbers
    EXPECT_EQ(planner.settings().strategy, SearchStrategy::BiDijkstra);

    auto plain = std::make_shared<ob::SpaceInformation>(std::make_shared<PoseStateSpace>());
    EXPECT_THROW(GridRouter(plain, scene.environment(), settings, test::kTubeRadius), InvalidArgument);
}

TEST(GridRouter, FallsBackOnTheStateValidityChecker)
{
    const test::Scene scene = test::wallScene();
    const RoutingSettings settings = wallSettings();
    auto space = spaceFor(scene.bounds, test::componentRules());
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker(
        [&scene](const ob::State *s) { return scene.distance(PoseStateSpace::getPose(s).position) >= 3.0; });
    setPorts(ss, Pose::make({10, 40, 40}, {1, 0, 0}), Pose::make({150, 40, 40}, {1, 0, 0}));
    auto planner = std::make_shared<GridRouter>(ss.getSpaceInformation(), settings, test::kTubeRadius);
    ss.setPlanner(planner);
    ASSERT_EQ(ss.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    const Route &route = planner->lastResult().route;
    for (const CurveSample &sample : route.sample(1.0))
        EXPECT_GE(scene.distance(sample.position), 3.0 - 0.1);
    EXPECT_GE(route.bendCount(), 2);  // through the off-centre hole
}

TEST(GridRouter, SealedGoalIsReportedUnsolved)
{
    const test::Scene scene = test::sealedScene();
    const RoutingSettings settings = wallSettings();
    auto space = spaceFor(scene.bounds, test::componentRules());
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State *) { return true; });
    setPorts(ss, Pose::make({10, 40, 40}, {1, 0, 0}), Pose::make({95, 40, 40}, {1, 0, 0}));
    ss.setPlanner(std::make_shared<GridRouter>(ss.getSpaceInformation(), scene.environment(), settings, test::kTubeRadius));
    const ob::PlannerStatus status = ss.solve(10.0);
    EXPECT_FALSE(ss.haveExactSolutionPath());
    EXPECT_EQ(status, ob::PlannerStatus::ABORT);
}

TEST(GridRouter, ThreeToriInSimpleSetup)
{
    const Scenario scenario = readScenario(std::string(FLEXROUTE_SOURCE_DIR) + "/scenarios/three-tori.yaml");
    const std::shared_ptr<const World> world = World::build(scenario);
    auto space = spaceFor(world->bounds(), scenario.component.rules());
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker(
        std::make_shared<WorldValidityChecker>(ss.getSpaceInformation(), world, scenario.component.radius));
    const Component &component = scenario.component;
    ss.getSpaceInformation()->setMotionValidator(std::make_shared<RouteMotionValidator>(
        ss.getSpaceInformation(),
        makeRouteCollisionTest(world, component.radius, component.clearance, component.minStraightLength)));
    setPorts(ss, scenario.start, scenario.goal);
    auto planner = std::make_shared<GridRouter>(ss.getSpaceInformation(),
                                                makeWorldEnvironment(world, scenario.component),
                                                scenario.routing, scenario.component.radius);
    ss.setPlanner(planner);
    for (int cycle = 0; cycle < 2; ++cycle)
    {
        ASSERT_EQ(ss.solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
        const RouterResult &result = planner->lastResult();
        const Route &route = result.route;
        // The polished route (routing.polish is on by default), as the path OMPL checks.
        ASSERT_TRUE(result.stats.polish.improved);
        EXPECT_LT(route.length(), result.stats.polish.gridLength);
        expectPathReproducesRoute(ss.getSolutionPath(), *space, route);
        EXPECT_TRUE(ss.getSolutionPath().check());
        EXPECT_TRUE(world->isRouteFree(route, 5.0, 5.0, 5.0));
        EXPECT_GT(route.length(), 430.0);
        EXPECT_LT(route.length(), 470.0);
        ss.clear();
    }
}

namespace
{
    /** A user's own problem, no World: a 240 mm box, a sphere of radius 40 in the middle, a tube of
        radius 5 (the checker keeps the centre-line 45 mm from the centre), ports on opposite sides
        so that the straight line runs through the sphere. */
    struct UserSphereProblem
    {
        const Eigen::Vector3d centre{120, 120, 120};
        const double clearRadius{45.0};
        std::shared_ptr<RouteStateSpace> space;
        std::shared_ptr<og::SimpleSetup> ss;

        explicit UserSphereProblem(const ManufacturingRules &rules)
          : space(std::make_shared<RouteStateSpace>(rules))
        {
            space->setBounds(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(240.0));
            ss = std::make_shared<og::SimpleSetup>(space);
            const Eigen::Vector3d c = centre;
            const double clear = clearRadius;
            ss->setStateValidityChecker(
                [c, clear](const ob::State *s) { return (PoseStateSpace::getPose(s).position - c).norm() >= clear; });
            ss->getSpaceInformation()->setMotionValidator(
                std::make_shared<RouteMotionValidator>(ss->getSpaceInformation()));
            setPorts(*ss, Pose::make({20, 120, 120}, {1, 0, 0}), Pose::make({220, 120, 120}, {1, 0, 0}));
        }

        /** The closest approach of the path's steered routes to the centre, sampled every 0.05 mm. */
        double closestApproach(const og::PathGeometric &path) const
        {
            double closest = kInfinity;
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
                for (const CurveSample &sample : space->steeredRoute(path.getState(i), path.getState(i + 1)).sample(0.05))
                    closest = std::min(closest, (sample.position - centre).norm());
            return closest;
        }
    };

    RoutingSettings coarseUserSettings()
    {
        RoutingSettings settings;  // the defaults but N_D = 1, for the test's time
        settings.directionResolution = 1;
        return settings;
    }
}  // namespace

TEST(GridRouter, TakesTheRulesFromItsSpace)
{
    // The case of issue 17: default settings on a space with r_min 40, l_min 10. The settings carry
    // no rules, so the route obeys the space's, and the path passes check() and a dense reference.
    UserSphereProblem problem(ManufacturingRules(40.0, 10.0));
    auto planner = std::make_shared<GridRouter>(problem.ss->getSpaceInformation(), coarseUserSettings());
    problem.ss->setPlanner(planner);
    ASSERT_EQ(problem.ss->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
    const Route &route = planner->lastResult().route;
    EXPECT_TRUE(route.checkManufacturing(problem.space->rules()).empty());
    for (const ConstructionSegment &segment : route.segments())
    {
        if (segment.isBend())
        {
            EXPECT_GE(segment.radius(), 40.0 - 1e-9);
        }
    }
    const og::PathGeometric &path = problem.ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    expectPathReproducesRoute(path, *problem.space, route);
    const double spacing = problem.space->getLongestValidSegmentLength() / problem.space->getValidSegmentCountFactor();
    EXPECT_GE(problem.closestApproach(path), problem.clearRadius - 0.5 * spacing);
    EXPECT_GT(route.length(), 200.0);  // around the sphere, not through it
}

TEST(GridRouter, NeverReportsAnExactSolutionThatCheckRejects)
{
    // An environment that disagrees with the SpaceInformation (it sees no sphere): the router's
    // straight route is refused by check(), so no exact solution is reported.
    UserSphereProblem problem(ManufacturingRules(40.0, 10.0));
    RoutingEnvironment blind;
    blind.bounds = Bounds{Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(240.0)};
    blind.isSegmentFree = [](const ConstructionSegment &) { return true; };
    auto planner = std::make_shared<GridRouter>(problem.ss->getSpaceInformation(), blind, coarseUserSettings(), 5.0);
    problem.ss->setPlanner(planner);
    EXPECT_EQ(problem.ss->solve(60.0), ob::PlannerStatus::ABORT);
    EXPECT_TRUE(planner->lastResult().solved());
    EXPECT_FALSE(problem.ss->haveExactSolutionPath());
}

TEST(GridRouter, CallsTheCheckerFromOneThreadUnlessToldThreadSafe)
{
    for (const bool threadSafe : {false, true})
    {
        UserSphereProblem problem(ManufacturingRules(40.0, 10.0));
        std::mutex mutex;
        std::set<std::thread::id> threads;
        const Eigen::Vector3d centre = problem.centre;
        problem.ss->setStateValidityChecker([&, centre](const ob::State *s) {
            {
                const std::lock_guard<std::mutex> lock(mutex);
                threads.insert(std::this_thread::get_id());
            }
            return (PoseStateSpace::getPose(s).position - centre).norm() >= 45.0;
        });
        RoutingSettings settings = coarseUserSettings();
        settings.threads = 2;
        auto planner = std::make_shared<GridRouter>(problem.ss->getSpaceInformation(), settings);
        EXPECT_FALSE(planner->getCheckerThreadSafe());
        EXPECT_TRUE(planner->params().setParam("checker_thread_safe", threadSafe ? "1" : "0"));
        problem.ss->setPlanner(planner);
        ASSERT_EQ(problem.ss->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
        if (threadSafe)
        {
            EXPECT_GE(threads.size(), 2u);  // the sweep's second field on its own thread
        }
        else
        {
            ASSERT_EQ(threads.size(), 1u);
            EXPECT_EQ(*threads.begin(), std::this_thread::get_id());
        }
    }
}

TEST(GridRouter, ReportsTheBestCostAsProgressOnceARouteExists)
{
    // The progress property is sampled from another thread while solve() runs; the validity checker
    // reads it during solve() (the final check of the path comes after the route is known).
    UserSphereProblem problem(ManufacturingRules(40.0, 10.0));
    std::shared_ptr<GridRouter> planner;
    std::vector<double> seen;
    const Eigen::Vector3d centre = problem.centre;
    problem.ss->setStateValidityChecker([&, centre](const ob::State *s) {
        seen.push_back(std::stod(planner->getPlannerProgressProperties().at("best cost REAL")()));
        return (PoseStateSpace::getPose(s).position - centre).norm() >= 45.0;
    });
    planner = std::make_shared<GridRouter>(problem.ss->getSpaceInformation(), coarseUserSettings());
    problem.ss->setPlanner(planner);
    ASSERT_EQ(problem.ss->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_FALSE(seen.empty());
    EXPECT_TRUE(std::isinf(seen.front()));  // no route at the first test
    const auto finite = std::find_if(seen.begin(), seen.end(), [](double c) { return std::isfinite(c); });
    ASSERT_NE(finite, seen.end());
    EXPECT_NEAR(*finite, planner->lastResult().cost, 1e-5);
    EXPECT_TRUE(std::all_of(finite, seen.end(), [&](double c) { return c == *finite; }));
}
