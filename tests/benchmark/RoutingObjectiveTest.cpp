#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/RandomNumbers.h>

#include "flexroute/benchmark/PlannerRegistry.h"
#include "flexroute/planners/GridRouter.h"
#include "flexroute/planners/RoutingObjective.h"
#include "flexroute/benchmark/RoutingProblem.h"
#include "flexroute/common/Errors.h"

namespace
{
    using flexroute::ClearanceCost;
    using flexroute::RoutingCost;
    using flexroute::RoutingObjective;
    using flexroute::RoutingWeights;

    struct Fixture
    {
        std::shared_ptr<flexroute::RouteStateSpace> space;
        ompl::base::SpaceInformationPtr si;

        Fixture()
        {
            space = std::make_shared<flexroute::RouteStateSpace>(flexroute::ManufacturingRules(20.0, 10.0), 20.0);
            space->setBounds(Eigen::Vector3d(-200, -200, -200), Eigen::Vector3d(200, 200, 200));
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            si->setup();
        }

        ompl::base::ScopedState<> pose(const Eigen::Vector3d &p, const Eigen::Vector3d &d) const
        {
            ompl::base::ScopedState<> s(space);
            flexroute::PoseStateSpace::setPose(s.get(), p, d);
            return s;
        }
    };

    RoutingWeights weights(double length, double clearance, double segments)
    {
        RoutingWeights w;
        w.length = length;
        w.clearance = clearance;
        w.segments = segments;
        return w;
    }
}  // namespace

TEST(RoutingObjective, StraightMotionCostsItsLengthOnly)
{
    Fixture f;
    RoutingObjective objective(f.si, RoutingCost(weights(1.0, 0.0, 2.5), 1.0, 1.0, {}));
    const auto a = f.pose({0, 0, 0}, {1, 0, 0});
    const auto b = f.pose({100, 0, 0}, {1, 0, 0});
    // One straight construction segment of 100 mm: a straight run has no bend, so no w_N.
    EXPECT_NEAR(objective.motionCost(a.get(), b.get()).value(), 100.0, 1e-9);
    EXPECT_NEAR(objective.motionCostHeuristic(a.get(), b.get()).value(), 100.0, 1e-12);
    EXPECT_DOUBLE_EQ(objective.stateCost(a.get()).value(), 0.0);
    EXPECT_DOUBLE_EQ(objective.motionCost(a.get(), a.get()).value(), 0.0);
}

TEST(RoutingObjective, SegmentWeightIsChargedPerBend)
{
    Fixture f;
    const auto a = f.pose({0, 0, 0}, {1, 0, 0});
    // A quarter turn with its corner at (100, 0, 0): one bend of r = 20 (the only allowed radius), legs
    // 100 − 20 and 60 − 20, arc 20·π/2.
    const auto quarter = f.pose({100, 60, 0}, {0, 1, 0});
    RoutingObjective withLength(f.si, RoutingCost(weights(1.0, 0.0, 2.5), 1.0, 1.0, {}));
    EXPECT_NEAR(withLength.motionCost(a.get(), quarter.get()).value(), 80.0 + 40.0 + 10.0 * M_PI + 2.5, 1e-9);
    // With w_L = w_φ = 0 the cost is w_N times the bends alone: a parallel offset is the S-bend (bend,
    // line, bend: three construction segments, two bends).
    RoutingObjective bendsOnly(f.si, RoutingCost(weights(0.0, 0.0, 2.5), 1.0, 1.0, {}));
    EXPECT_NEAR(bendsOnly.motionCost(a.get(), quarter.get()).value(), 2.5, 1e-12);
    const auto offset = f.pose({150, 40, 0}, {1, 0, 0});
    ASSERT_EQ(f.space->steer(a.get(), offset.get()).count, 3);
    EXPECT_NEAR(bendsOnly.motionCost(a.get(), offset.get()).value(), 5.0, 1e-12);

    // A route of two collinear lines (50 + 30), a bend (no leg in, arc 20·π/2, leg out 10) and a line
    // of 40: length 130 + 10π, one bend.
    using flexroute::ConstructionSegment;
    const flexroute::Route route({ConstructionSegment::line({0, 0, 0}, {1, 0, 0}, 50.0),
                                  ConstructionSegment::line({50, 0, 0}, {1, 0, 0}, 30.0),
                                  ConstructionSegment::bend({80, 0, 0}, {1, 0, 0}, {0, 1, 0}, 20.0, 0.0, 10.0),
                                  ConstructionSegment::line({100, 30, 0}, {0, 1, 0}, 40.0)});
    EXPECT_NEAR(withLength.routeCost(route), 130.0 + 10.0 * M_PI + 2.5, 1e-9);
}

TEST(RoutingObjective, GridRouterPathCostsWhatTheRouterReports)
{
    // wall-hole with a large w_N: the OMPL cost of the GridRouter's path (the steered motions between
    // its corner poses) and routeCost of its route both equal the router's Eq. 12 cost.
    flexroute::RoutingProblem problem =
        flexroute::loadRoutingProblem(std::string(FLEXROUTE_SOURCE_DIR) + "/scenarios/wall-hole.yaml");
    problem.scenario.routing.weights = weights(1.0, 0.0, 100.0);
    problem = flexroute::makeRoutingProblem(problem.scenario, problem.world);
    const auto registry = flexroute::PlannerRegistry::withDefaults();
    const auto planner = registry.allocate("flexroute::GridRouter", problem);
    problem.setup->setPlanner(planner);
    ASSERT_EQ(problem.setup->solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    // The route again, steered between consecutive path states (the planner's path reproduces it).
    const ompl::geometric::PathGeometric &path = problem.setup->getSolutionPath();
    flexroute::Route route;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        route.append(problem.space->steer(path.getState(i), path.getState(i + 1)).toRoute());
    ASSERT_GE(route.bendCount(), 2);  // the hole is off the axis
    const double reported = std::stod(planner->getPlannerProgressProperties().at("best cost REAL")());
    const double tolerance = 1e-5 * reported;  // std::to_string keeps six decimals
    EXPECT_NEAR(reported, route.length() + 100.0 * route.bendCount(), tolerance);
    EXPECT_NEAR(problem.objective->routeCost(route), reported, tolerance);
    EXPECT_NEAR(path.cost(problem.objective).value(), reported, tolerance);
}

TEST(RoutingObjective, GridRouterPathCostsTheRoutersCostToRoundOff)
{
    // Eq. 12 is written once (RoutingCost): with the clearance term (φ of the World's distance
    // field) and the bend term on scenes with obstacles, the OMPL cost of the GridRouter's path —
    // its states are the joints of the route's construction segments, each motion steered and
    // costed by the objective — equals the router's cost to round-off, and so does routeCost.
    struct Case
    {
        const char *scenario;
        RoutingWeights weights;
    };
    const Case cases[] = {{"wall-hole", weights(1.0, 0.5, 0.0)},
                          {"wall-hole", weights(1.0, 0.0, 50.0)},
                          {"wall-hole", weights(0.2, 2.0, 20.0)},
                          {"three-tori", weights(1.0, 0.5, 20.0)}};
    const auto registry = flexroute::PlannerRegistry::withDefaults();
    for (const Case &c : cases)
    {
        const std::string label = std::string(c.scenario) + " w = {" + std::to_string(c.weights.length) + ", " +
                                  std::to_string(c.weights.clearance) + ", " + std::to_string(c.weights.segments) + "}";
        flexroute::RoutingProblem problem =
            flexroute::loadRoutingProblem(std::string(FLEXROUTE_SOURCE_DIR) + "/scenarios/" + c.scenario + ".yaml");
        problem.scenario.routing.weights = c.weights;
        problem = flexroute::makeRoutingProblem(problem.scenario, problem.world);
        const auto planner = registry.allocate("flexroute::GridRouter", problem);
        problem.setup->setPlanner(planner);
        ASSERT_EQ(problem.setup->solve(120.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << label;
        const auto *router = dynamic_cast<const flexroute::GridRouter *>(planner.get());
        ASSERT_NE(router, nullptr);
        const flexroute::Route &route = router->lastResult().route;
        const double cost = router->lastResult().cost;
        const ompl::geometric::PathGeometric &path = problem.setup->getSolutionPath();
        ASSERT_EQ(path.getStateCount(), route.segmentCount() + 1) << label;
        EXPECT_NEAR(path.cost(problem.objective).value(), cost, 1e-9 * cost) << label;
        EXPECT_NEAR(problem.objective->routeCost(route), cost, 1e-9 * cost) << label;
        // Both terms are really there: the cost exceeds w_L·L + w_N·bends by the clearance term.
        const double withoutClearance = c.weights.length * route.length() + c.weights.segments * route.bendCount();
        if (c.weights.clearance > 0.0)
        {
            EXPECT_GT(cost, withoutClearance * 1.01) << label;
        }
        else
        {
            EXPECT_NEAR(cost, withoutClearance, 1e-9 * cost) << label;
        }
        if (c.weights.segments > 0.0)
        {
            EXPECT_GE(route.bendCount(), 2) << label;
        }
    }
}

TEST(RoutingObjective, ClearanceTermIntegratesTheFieldTimesCrossSection)
{
    Fixture f;
    // φ linear in x: ∫_0^100 x/100 dx = 50 (Simpson's rule is exact for cubic integrands).
    RoutingObjective objective(
        f.si, RoutingCost(weights(0.0, 2.0, 0.0), 3.0, 7.0, [](const Eigen::Vector3d &p) { return p.x() / 100.0; }));
    const auto a = f.pose({0, 0, 0}, {1, 0, 0});
    const auto b = f.pose({100, 0, 0}, {1, 0, 0});
    EXPECT_NEAR(objective.motionCost(a.get(), b.get()).value(), 2.0 * M_PI * 9.0 * 50.0, 1e-9);
}

TEST(RoutingObjective, HeuristicIsAdmissibleOnRandomPairs)
{
    Fixture f;
    RoutingObjective objective(f.si, RoutingCost(weights(1.0, 0.0, 1.0), 1.0, 1.0, {}));
    ompl::RNG rng(7);
    int connected = 0;
    for (int i = 0; i < 200; ++i)
    {
        auto randomPose = [&]() {
            return f.pose({rng.uniformReal(-150, 150), rng.uniformReal(-150, 150), rng.uniformReal(-150, 150)},
                          {rng.gaussian01(), rng.gaussian01(), rng.gaussian01() + 1e-3});
        };
        const auto a = randomPose();
        const auto b = randomPose();
        const double cost = objective.motionCost(a.get(), b.get()).value();
        if (std::isfinite(cost))
            ++connected;
        // The route length alone is at least the chord; the segment term only adds.
        EXPECT_GE(cost, objective.motionCostHeuristic(a.get(), b.get()).value());
        EXPECT_GE(cost, f.space->distance(a.get(), b.get()));
    }
    EXPECT_GT(connected, 150);
}

TEST(RoutingObjective, InformedSamplerWorksWhereThePathLengthObjectiveThrows)
{
    Fixture f;
    auto pdef = std::make_shared<ompl::base::ProblemDefinition>(f.si);
    pdef->setStartAndGoalStates(f.pose({0, 0, 0}, {1, 0, 0}), f.pose({100, 0, 0}, {1, 0, 0}));
    auto ours = std::make_shared<RoutingObjective>(f.si, RoutingCost(weights(1.0, 0.0, 0.0), 1.0, 1.0, ClearanceCost{}));
    pdef->setOptimizationObjective(ours);
    // OMPL's default (PathLengthOptimizationObjective) has no informed sampler for this space.
    ompl::base::PathLengthOptimizationObjective pathLength(f.si);
    EXPECT_ANY_THROW(pathLength.allocInformedStateSampler(pdef, 100));
    const auto sampler = ours->allocInformedStateSampler(pdef, 100);
    ASSERT_TRUE(sampler);
    ompl::base::ScopedState<> s(f.space);
    ASSERT_TRUE(sampler->sampleUniform(s.get(), ompl::base::Cost(300.0)));
    EXPECT_TRUE(f.space->satisfiesBounds(s.get()));
    // Inside the informed set: start-to-sample plus sample-to-goal chord lengths <= the cost bound.
    const double chords = ours->motionCostHeuristic(pdef->getStartState(0), s.get()).value() +
                          ours->motionCostHeuristic(s.get(), pdef->getGoal()->as<ompl::base::GoalState>()->getState()).value();
    EXPECT_LE(chords, 300.0 + 1e-9);
}

TEST(RoutingObjective, RejectsBadArguments)
{
    Fixture f;
    EXPECT_THROW(RoutingObjective(f.si, RoutingCost(weights(-1.0, 0.0, 0.0), 1.0, 1.0, {})), flexroute::InvalidArgument);
    EXPECT_THROW(RoutingObjective(f.si, RoutingCost(weights(1.0, 1.0, 0.0), 1.0, 1.0, {})), flexroute::InvalidArgument);
    EXPECT_THROW(RoutingObjective(f.si, RoutingCost(weights(1.0, 0.0, 0.0), 0.0, 1.0, {})), flexroute::InvalidArgument);
    EXPECT_THROW(RoutingObjective(f.si, RoutingCost(weights(1.0, 0.0, 0.0), 1.0, std::nan(""), {})), flexroute::InvalidArgument);
}

TEST(PlannerRegistry, AllocatesByNameAndSetsParameters)
{
    const flexroute::RoutingProblem problem =
        flexroute::loadRoutingProblem(std::string(FLEXROUTE_SOURCE_DIR) + "/scenarios/open-box.yaml");
    const auto registry = flexroute::PlannerRegistry::withDefaults();
    for (const char *name : {"RRTConnect", "RRT", "RRTstar", "InformedRRTstar", "PRM", "PRMstar", "LazyPRMstar",
                             "BITstar", "KPIECE1", "flexroute::GridRouter"})
        EXPECT_TRUE(registry.contains(name)) << name;
    const auto rrt = registry.allocate("RRT[range=33.5, goal_bias=0.2]", problem);
    EXPECT_EQ(rrt->getName(), "RRT[range=33.5, goal_bias=0.2]");
    EXPECT_DOUBLE_EQ(std::stod(rrt->params().getParams().at("range")->getValue()), 33.5);
    EXPECT_DOUBLE_EQ(std::stod(rrt->params().getParams().at("goal_bias")->getValue()), 0.2);
    // open-box: bounds 340 x 90 x 90, diagonal 363.0, 0.2 of it = 72.6 < 4·r_min + 2·l_min = 4·40 + 2·10 = 180.
    EXPECT_DOUBLE_EQ(flexroute::PlannerRegistry::defaultRange(problem), 180.0);
    const auto connect = registry.allocate("RRTConnect", problem);
    EXPECT_DOUBLE_EQ(std::stod(connect->params().getParams().at("range")->getValue()), 180.0);
    const auto dijkstra = registry.allocate("flexroute::GridRouter[dijkstra]", problem);
    EXPECT_EQ(dijkstra->params().getParams().at("strategy")->getValue(), "dijkstra");
    EXPECT_THROW(registry.allocate("NoSuchPlanner", problem), flexroute::InvalidArgument);
    EXPECT_THROW(registry.allocate("RRT[no_such_param=1]", problem), flexroute::InvalidArgument);
    EXPECT_THROW(registry.allocate("RRT[range=1", problem), flexroute::InvalidArgument);
    EXPECT_THROW(registry.allocate("RRT[fast]", problem), flexroute::InvalidArgument);
    EXPECT_THROW(registry.allocate("flexroute::GridRouter[warp]", problem), flexroute::InvalidArgument);
}
