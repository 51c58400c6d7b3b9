// RouteMotionValidator without a collision test: a user's own StateValidityChecker decides, sampled
// along the steered route at the validity resolution. Planned paths that PathGeometric::check()
// accepts are checked again, independently and densely, against the obstacle.
#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "flexroute/statespace/RouteMotionValidator.h"
#include "flexroute/statespace/RouteStateSpace.h"

#include "StatespaceTestSupport.h"

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    using flexroute::ManufacturingRules;
    using flexroute::Route;
    using flexroute::RouteMotionValidator;
    using flexroute::RouteStateSpace;

    /** A 200 mm box with a sphere of radius 45 mm in the middle; the tube has radius 5 mm, so a
        user's checker keeps the centre-line 50 mm from the sphere's centre. */
    struct SphereInABox
    {
        const Eigen::Vector3d centre{100, 95, 90};
        const double clearRadius{45.0 + 5.0};

        bool isOutside(const ob::State *state) const
        {
            return (flexroute::test::positionOf(state) - centre).norm() >= clearRadius;
        }

        /** The smallest distance from the sphere's centre of the centre-line of \e path, sampled every
            0.05 mm along the concatenated steered routes. */
        double closestApproach(const og::PathGeometric &path, const RouteStateSpace &space) const
        {
            double closest = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            {
                const Route route = space.steeredRoute(path.getState(i), path.getState(i + 1));
                if (route.empty())
                    continue;
                for (const flexroute::CurveSample &sample : route.sample(0.05))
                    closest = std::min(closest, (sample.position - centre).norm());
            }
            return closest;
        }
    };

    /** A SimpleSetup on the route space with the sphere as the user's own validity checker; the
        motion validator is \e validator applied to the space information (nothing: OMPL's default). */
    og::SimpleSetupPtr sphereSetup(const SphereInABox &scene, bool planWithRrt,
                                   const std::function<void(const ob::SpaceInformationPtr &)> &validator)
    {
        auto space = std::make_shared<RouteStateSpace>(ManufacturingRules(20.0, 10.0));
        space->setBounds(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(200.0));
        auto ss = std::make_shared<og::SimpleSetup>(space);
        const ob::SpaceInformationPtr &si = ss->getSpaceInformation();
        ss->setStateValidityChecker([&scene](const ob::State *s) { return scene.isOutside(s); });
        validator(si);
        ob::ScopedState<RouteStateSpace> start(space), goal(space);
        RouteStateSpace::setPose(start.get(), {20, 20, 20}, {1, 0, 0});
        RouteStateSpace::setPose(goal.get(), {180, 170, 160}, {0, 0, 1});
        ss->setStartAndGoalStates(start, goal, 1e-6);
        if (planWithRrt)
            ss->setPlanner(std::make_shared<og::RRT>(si));
        else
            ss->setPlanner(std::make_shared<og::RRTConnect>(si));
        ss->setup();
        return ss;
    }

    TEST(DefaultRouteMotionValidator, NoPathThatCheckAcceptsCollides)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const SphereInABox scene;
        int accepted = 0;
        int attempts = 0;
        for (; accepted < 30 && attempts < 60; ++attempts)
        {
            const og::SimpleSetupPtr ss = sphereSetup(scene, attempts % 3 == 2, [](const ob::SpaceInformationPtr &si) {
                si->setMotionValidator(std::make_shared<RouteMotionValidator>(si));
            });
            if (ss->solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION || !ss->getSolutionPath().check())
                continue;
            ++accepted;
            const auto &space = *ss->getStateSpace()->as<RouteStateSpace>();
            // The validator checks states at most one sample spacing apart along each route, so no
            // centre-line point is further than half of it (in arc length) from a checked state.
            const double spacing = space.getLongestValidSegmentLength() / space.getValidSegmentCountFactor();
            const double closest = scene.closestApproach(ss->getSolutionPath(), space);
            EXPECT_GE(closest, scene.clearRadius - 0.5 * spacing) << "attempt " << attempts;
        }
        EXPECT_GE(accepted, 30) << "of " << attempts << " attempts";
    }

    TEST(DefaultRouteMotionValidator, TheDenseCheckSeesPathsOfAValidatorThatAssumesFree)
    {
        // The reference check of the test above is not blind: a validator that takes every route for
        // free (the behaviour of issue 17) gives paths through the sphere that check() accepts.
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const SphereInABox scene;
        int colliding = 0;
        for (int attempt = 0; attempt < 10 && colliding == 0; ++attempt)
        {
            const og::SimpleSetupPtr ss = sphereSetup(scene, false, [](const ob::SpaceInformationPtr &si) {
                si->setMotionValidator(
                    std::make_shared<RouteMotionValidator>(si, [](const Route &) { return true; }));
            });
            if (ss->solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION || !ss->getSolutionPath().check())
                continue;
            const auto &space = *ss->getStateSpace()->as<RouteStateSpace>();
            colliding += scene.closestApproach(ss->getSolutionPath(), space) < scene.clearRadius - 5.0 ? 1 : 0;
        }
        EXPECT_GT(colliding, 0);
    }

    TEST(DefaultRouteMotionValidator, SamplesAtTheValidityResolutionWithTheChecker)
    {
        // Straight motions along x; obstacles are slabs that only the user's checker knows.
        auto space = std::make_shared<RouteStateSpace>(ManufacturingRules(10.0, 20.0));
        space->setBounds(Eigen::Vector3d::Constant(-200.0), Eigen::Vector3d::Constant(200.0));
        auto si = std::make_shared<ob::SpaceInformation>(space);
        std::size_t calls = 0;
        si->setStateValidityChecker([&calls](const ob::State *s) {
            ++calls;
            const double x = flexroute::test::positionOf(s).x();
            return !(x > 49.0 && x < 51.0);
        });
        auto validator = std::make_shared<RouteMotionValidator>(si);
        si->setMotionValidator(validator);
        EXPECT_FALSE(validator->hasCollisionTest());
        si->setStateValidityCheckingResolution(0.001);  // spacing 0.001 × extent (693 mm + π), about 0.7 mm
        si->setup();
        ob::ScopedState<RouteStateSpace> a(space), b(space), c(space);
        RouteStateSpace::setPose(a.get(), {0, 0, 0}, {1, 0, 0});
        RouteStateSpace::setPose(b.get(), {100, 0, 0}, {1, 0, 0});
        RouteStateSpace::setPose(c.get(), {45, 0, 0}, {1, 0, 0});
        const unsigned int n = space->validSegmentCount(a.get(), b.get());
        ASSERT_GT(n, 100u);  // a sample every < 1 mm
        calls = 0;
        EXPECT_TRUE(si->checkMotion(a.get(), c.get()));  // stops before the slab
        EXPECT_GE(calls, space->validSegmentCount(a.get(), c.get()) + 1);  // both ends and every interior sample

        EXPECT_FALSE(si->checkMotion(a.get(), b.get()));  // crosses the 2 mm slab, wider than the spacing
        std::pair<ob::State *, double> lastValid{c.get(), -1.0};
        EXPECT_FALSE(si->checkMotion(a.get(), b.get(), lastValid));
        EXPECT_LE(flexroute::test::positionOf(c.get()).x(), 49.0);
        EXPECT_GT(flexroute::test::positionOf(c.get()).x(), 49.0 - 100.0 / n - 1e-9);
        EXPECT_NEAR(lastValid.second * 100.0, flexroute::test::positionOf(c.get()).x(), 1e-9);
    }
}  // namespace
