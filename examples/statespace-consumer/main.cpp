// RouteStateSpace with OMPL alone: the space's sanity checks, then RRTConnect around a sphere with the
// user's own validity checker and the default RouteMotionValidator. Exits 0 on an exact, checked path.
#include <iostream>
#include <memory>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <flexroute/statespace/RouteMotionValidator.h>
#include <flexroute/statespace/RouteStateSpace.h>

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto space = std::make_shared<flexroute::RouteStateSpace>(flexroute::ManufacturingRules(20.0, 10.0));
    space->setBounds(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(200.0));
    ompl::geometric::SimpleSetup setup(space);
    const Eigen::Vector3d centre(100, 100, 100);
    setup.setStateValidityChecker([centre](const ompl::base::State *state) {
        return (flexroute::PoseStateSpace::getPose(state).position - centre).norm() >= 50.0;
    });
    const ompl::base::SpaceInformationPtr &si = setup.getSpaceInformation();
    si->setMotionValidator(std::make_shared<flexroute::RouteMotionValidator>(si));
    ompl::base::ScopedState<> start(space), goal(space);
    flexroute::PoseStateSpace::setPose(start.get(), {20, 100, 100}, {1, 0, 0});
    flexroute::PoseStateSpace::setPose(goal.get(), {180, 100, 100}, {1, 0, 0});
    setup.setStartAndGoalStates(start, goal, 1e-6);
    setup.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(si));
    setup.setup();
    space->sanityChecks();  // throws on a failed check

    if (setup.solve(20.0) != ompl::base::PlannerStatus::EXACT_SOLUTION || !setup.getSolutionPath().check())
    {
        std::cout << "no route\n";
        return 1;
    }
    std::cout << "route: " << setup.getSolutionPath().getStateCount() << " states, length "
              << setup.getSolutionPath().length() << " mm\n";
    return 0;
}
