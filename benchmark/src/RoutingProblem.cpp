#include "flexroute/benchmark/RoutingProblem.h"

#include <utility>

#include "flexroute/scenarios/RouteCollisionTest.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/planners/WorldValidityChecker.h"
#include "flexroute/common/Errors.h"
#include "flexroute/statespace/RouteMotionValidator.h"

namespace flexroute
{
    RoutingProblem makeRoutingProblem(const Scenario &scenario, std::shared_ptr<const World> world)
    {
        if (!world)
            throw InvalidArgument("makeRoutingProblem: the world is null");
        RoutingProblem problem;
        problem.scenario = scenario;
        problem.world = world;
        const Component &component = scenario.component;
        problem.space = std::make_shared<RouteStateSpace>(component.rules(), component.minBendRadius);
        problem.space->setBounds(world->bounds().min, world->bounds().max);

        problem.setup = std::make_shared<ompl::geometric::SimpleSetup>(problem.space);
        const ompl::base::SpaceInformationPtr &si = problem.setup->getSpaceInformation();
        si->setStateValidityChecker(std::make_shared<WorldValidityChecker>(si, world, component.radius));
        si->setMotionValidator(std::make_shared<RouteMotionValidator>(
            si, makeRouteCollisionTest(world, component.radius, component.clearance, component.minStraightLength)));

        // The router's Eq. 12: its weights, radius and quadrature step, so that a GridRouter path
        // costs what the router reports.
        problem.objective = std::make_shared<RoutingObjective>(
            si, RoutingCost(scenario.routing.weights, component.radius, scenario.routing.quadratureStep(),
                            [world](const Eigen::Vector3d &p) { return world->clearanceCost(p); }));
        problem.setup->setOptimizationObjective(problem.objective);

        ompl::base::ScopedState<> start(problem.space), goal(problem.space);
        PoseStateSpace::setPose(start.get(), scenario.start);
        PoseStateSpace::setPose(goal.get(), scenario.goal);
        problem.setup->setStartAndGoalStates(start, goal, 1e-6);
        return problem;
    }

    RoutingProblem loadRoutingProblem(const std::string &scenarioFile)
    {
        const Scenario scenario = readScenario(scenarioFile);
        return makeRoutingProblem(scenario, World::build(scenario));
    }
}  // namespace flexroute
