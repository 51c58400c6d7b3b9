#ifndef FLEXROUTE_BENCHMARK_ROUTINGPROBLEM_H
#define FLEXROUTE_BENCHMARK_ROUTINGPROBLEM_H

#include <memory>

#include <ompl/geometric/SimpleSetup.h>

#include "flexroute/planners/RoutingObjective.h"
#include "flexroute/scenarios/Scenario.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/statespace/RouteStateSpace.h"

namespace flexroute
{
    /** \brief A scenario set up for OMPL: the route space with the component's rules, bounded by the
        World, a WorldValidityChecker, a RouteMotionValidator with the world's route collision test,
        the router's Eq. 12 as the objective (the scenario's weights, the component's radius, the
        router's quadrature step), and the two ports as start and goal. */
    struct RoutingProblem
    {
        Scenario scenario;
        std::shared_ptr<const World> world;
        std::shared_ptr<RouteStateSpace> space;
        std::shared_ptr<RoutingObjective> objective;
        ompl::geometric::SimpleSetupPtr setup;
    };

    /** \brief Builds the RoutingProblem of \e scenario in \e world (built from the same scenario).
        The direction weight of the space is r_min [mm per radian]; the goal is the goal port as a
        GoalState with threshold 1e-6 mm. SimpleSetup::setup() is not called.
        \throws InvalidArgument if \e world is null or the rules are invalid. */
    RoutingProblem makeRoutingProblem(const Scenario &scenario, std::shared_ptr<const World> world);

    /** \brief Reads \e scenarioFile, builds its World and returns makeRoutingProblem of both.
        \throws ScenarioError as readScenario and World::build. */
    RoutingProblem loadRoutingProblem(const std::string &scenarioFile);
}  // namespace flexroute

#endif
