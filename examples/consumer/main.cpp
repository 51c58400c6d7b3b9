// Plans with plain OMPL on flexroute's RouteStateSpace, with the user's own StateValidityChecker and no
// scenario file: a hose of radius 5 mm from one side of a 240 mm box to the other around a sphere.
// Three planners: flexroute::GridRouter, OMPL's RRTConnect, and one allocated by flexroute's registry.
// usage: flexroute-consumer [SECONDS] [REGISTRY_PLANNER]; exits 0 when every planner returns an exact
// path that PathGeometric::check() accepts and that keeps clear of the sphere on a dense re-check.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <flexroute/benchmark/PlannerRegistry.h>
#include <flexroute/planners/GridRouter.h>
#include <flexroute/statespace/RouteMotionValidator.h>
#include <flexroute/statespace/RouteStateSpace.h>

namespace
{
    const Eigen::Vector3d kCentre(120, 120, 120);
    constexpr double kSphereRadius = 40.0;
    constexpr double kHoseRadius = 5.0;

    /** The user's checker: the hose's centre-line keeps sphere radius + hose radius from the centre. */
    class SphereChecker : public ompl::base::StateValidityChecker
    {
    public:
        using ompl::base::StateValidityChecker::StateValidityChecker;
        bool isValid(const ompl::base::State *state) const override
        {
            return (flexroute::PoseStateSpace::getPose(state).position - kCentre).norm() >= kSphereRadius + kHoseRadius;
        }
    };

    /** The closest approach of the path's routes to the sphere's centre, sampled every 0.05 mm. */
    double closestApproach(const ompl::geometric::PathGeometric &path, const flexroute::RouteStateSpace &space)
    {
        double closest = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            for (const flexroute::CurveSample &sample :
                 space.steeredRoute(path.getState(i), path.getState(i + 1)).sample(0.05))
                closest = std::min(closest, (sample.position - kCentre).norm());
        return closest;
    }

    bool plan(const std::string &label, ompl::geometric::SimpleSetup &setup, const ompl::base::PlannerPtr &planner,
              double seconds)
    {
        setup.clear();
        setup.setPlanner(planner);
        const ompl::base::PlannerStatus status = setup.solve(seconds);
        if (status != ompl::base::PlannerStatus::EXACT_SOLUTION || !setup.getSolutionPath().check())
        {
            std::cout << label << ": no route (" << status.asString() << ")\n";
            return false;
        }
        const auto &space = *setup.getStateSpace()->as<flexroute::RouteStateSpace>();
        const ompl::geometric::PathGeometric &path = setup.getSolutionPath();
        // The default motion validator checks states at most one sample spacing apart along each route.
        const double spacing = space.getLongestValidSegmentLength() / space.getValidSegmentCountFactor();
        const double closest = closestApproach(path, space);
        const bool clear = closest >= kSphereRadius + kHoseRadius - 0.5 * spacing;
        std::cout << label << ": " << path.getStateCount() << " states, length " << path.length()
                  << " mm, closest approach " << closest << " mm" << (clear ? "" : " - COLLIDES") << "\n";
        return clear;
    }
}  // namespace

int main(int argc, char **argv)
{
    const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
    const std::string registryPlanner = argc > 2 ? argv[2] : "RRT";
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);

    auto space = std::make_shared<flexroute::RouteStateSpace>(flexroute::ManufacturingRules(40.0, 10.0));
    space->setBounds(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(240.0));
    ompl::geometric::SimpleSetup setup(space);
    const ompl::base::SpaceInformationPtr &si = setup.getSpaceInformation();
    si->setStateValidityChecker(std::make_shared<SphereChecker>(si));
    // Without a collision test the validator samples each route with the checker above.
    si->setMotionValidator(std::make_shared<flexroute::RouteMotionValidator>(si));
    ompl::base::ScopedState<> start(space), goal(space);
    flexroute::PoseStateSpace::setPose(start.get(), {20, 120, 120}, {1, 0, 0});
    flexroute::PoseStateSpace::setPose(goal.get(), {220, 120, 120}, {1, 0, 0});
    setup.setStartAndGoalStates(start, goal, 1e-6);

    flexroute::RoutingSettings grid;  // the defaults, but N_D = 1 (26 directions) for a quick example
    grid.directionResolution = 1;
    bool ok = plan("flexroute::GridRouter", setup, std::make_shared<flexroute::GridRouter>(si, grid), seconds);
    ok = plan("RRTConnect", setup, std::make_shared<ompl::geometric::RRTConnect>(si), seconds) && ok;
    const flexroute::PlannerRegistry registry = flexroute::PlannerRegistry::withDefaults();
    ok = plan(registryPlanner + " (registry)", setup, registry.allocate(registryPlanner, si), seconds) && ok;
    return ok ? 0 : 1;
}
