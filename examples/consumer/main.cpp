// Plans a scenario with plain OMPL (SimpleSetup + RRTConnect) on flexroute's RouteStateSpace.
// usage: flexroute-consumer SCENARIO.yaml [SECONDS]; exits 0 when an exact, valid route is found.
#include <cstdlib>
#include <iostream>
#include <memory>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <flexroute/scenarios/RouteCollisionTest.h>
#include <flexroute/scenarios/ScenarioReader.h>
#include <flexroute/scenarios/World.h>
#include <flexroute/planners/WorldValidityChecker.h>
#include <flexroute/statespace/RouteMotionValidator.h>
#include <flexroute/statespace/RouteStateSpace.h>

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::cerr << "usage: flexroute-consumer SCENARIO.yaml [SECONDS]\n";
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    const flexroute::Scenario scenario = flexroute::readScenario(argv[1]);
    const std::shared_ptr<const flexroute::World> world = flexroute::World::build(scenario);
    const flexroute::Component &component = scenario.component;

    auto space = std::make_shared<flexroute::RouteStateSpace>(component.rules(), component.minBendRadius);
    space->setBounds(world->bounds().min, world->bounds().max);
    ompl::geometric::SimpleSetup setup(space);
    const ompl::base::SpaceInformationPtr &si = setup.getSpaceInformation();
    si->setStateValidityChecker(std::make_shared<flexroute::WorldValidityChecker>(si, world, component.radius));
    si->setMotionValidator(std::make_shared<flexroute::RouteMotionValidator>(
        si, flexroute::makeRouteCollisionTest(world, component.radius, component.clearance,
                                              component.minStraightLength)));
    ompl::base::ScopedState<> start(space), goal(space);
    flexroute::PoseStateSpace::setPose(start.get(), scenario.start);
    flexroute::PoseStateSpace::setPose(goal.get(), scenario.goal);
    setup.setStartAndGoalStates(start, goal, 1e-6);
    setup.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(si));

    const double seconds = argc > 2 ? std::atof(argv[2]) : 10.0;
    if (setup.solve(seconds) != ompl::base::PlannerStatus::EXACT_SOLUTION || !setup.getSolutionPath().check())
    {
        std::cout << "no route\n";
        return 1;
    }
    std::cout << "route: " << setup.getSolutionPath().getStateCount() << " states, length "
              << setup.getSolutionPath().length() << " mm\n";
    return 0;
}
