// Tests of RouteMotionValidator and of planning with the route space through OMPL.
#include <atomic>
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/statespace/RouteMotionValidator.h"
#include "flexroute/statespace/RouteStateSpace.h"

#include "StatespaceTestSupport.h"

using flexroute::kPi;
using flexroute::test::positionOf;

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    using flexroute::ManufacturingRules;
    using flexroute::Route;
    using flexroute::RouteMotionValidator;
    using flexroute::RouteStateSpace;
    using RouteState = ob::ScopedState<RouteStateSpace>;

    /** A route space with bounds [lo, hi]³, r = 10, l_min = 20, and its space information. */
    struct Fixture
    {
        explicit Fixture(double lo = -200.0, double hi = 200.0)
          : space(std::make_shared<RouteStateSpace>(ManufacturingRules(10.0, 20.0)))
        {
            space->setBounds(Eigen::Vector3d::Constant(lo), Eigen::Vector3d::Constant(hi));
            si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker([](const ob::State *) { return true; });  // an empty world
        }

        void setup(RouteMotionValidator::CollisionTest test = {})
        {
            validator = std::make_shared<RouteMotionValidator>(si, std::move(test));
            si->setMotionValidator(validator);
            si->setup();
        }

        std::shared_ptr<RouteStateSpace> space;
        ob::SpaceInformationPtr si;
        std::shared_ptr<RouteMotionValidator> validator;
    };

    /** Free unless some point sampled every 0.25 mm has x > limit. */
    bool staysBelowX(const Route &route, double limit)
    {
        for (const flexroute::CurveSample &sample : route.sample(0.25))
            if (sample.position.x() > limit)
                return false;
        return true;
    }

    TEST(RouteMotionValidator, RejectsOtherStateSpacesByName)
    {
        auto se3 = std::make_shared<ob::SE3StateSpace>();
        se3->setName("MySE3");
        auto si = std::make_shared<ob::SpaceInformation>(se3);
        try
        {
            RouteMotionValidator validator(si);
            FAIL() << "accepted an SE3 space";
        }
        catch (const flexroute::InvalidArgument &e)
        {
            EXPECT_NE(std::string(e.what()).find("MySE3"), std::string::npos) << e.what();
        }
    }

    TEST(RouteMotionValidator, FreeMotionIsValidAndLastValidUntouched)
    {
        Fixture f;
        std::atomic<int> calls{0};
        f.setup([&](const Route &route) {
            ++calls;
            return staysBelowX(route, 1000.0);
        });
        RouteState a(f.space), b(f.space), last(f.space);
        RouteStateSpace::setPose(a.get(), {0, 0, 0}, {1, 0, 0});
        RouteStateSpace::setPose(b.get(), {50, 50, 0}, {0, 1, 0});
        EXPECT_TRUE(f.si->checkMotion(a.get(), b.get()));
        std::pair<ob::State *, double> lastValid{last.get(), 0.123};
        EXPECT_TRUE(f.si->checkMotion(a.get(), b.get(), lastValid));
        EXPECT_EQ(lastValid.second, 0.123);
        EXPECT_EQ(calls.load(), 2);
        EXPECT_EQ(f.validator->getValidMotionCount(), 2u);
        EXPECT_EQ(f.validator->getInvalidMotionCount(), 0u);
    }

    TEST(RouteMotionValidator, CollisionStopsStraightMotionAtTheObstacle)
    {
        Fixture f;
        f.setup([](const Route &route) { return staysBelowX(route, 50.0); });
        RouteState a(f.space), b(f.space), last(f.space);
        RouteStateSpace::setPose(a.get(), {0, 0, 0}, {1, 0, 0});
        RouteStateSpace::setPose(b.get(), {100, 0, 0}, {1, 0, 0});
        EXPECT_FALSE(f.si->checkMotion(a.get(), b.get()));
        std::pair<ob::State *, double> lastValid{last.get(), -1.0};
        EXPECT_FALSE(f.si->checkMotion(a.get(), b.get(), lastValid));
        // The obstacle starts at x = 50, half way: the last valid sample is the last grid point
        // t = j/n with 100·t <= 50.
        const unsigned int n = f.space->validSegmentCount(a.get(), b.get());
        const double expected = std::floor(0.5 * n) / n;
        EXPECT_DOUBLE_EQ(lastValid.second, expected);
        EXPECT_NEAR(positionOf(last.get()).x(), 100.0 * expected, 1e-9);
        EXPECT_LE(positionOf(last.get()).x(), 50.0);
        EXPECT_EQ(f.validator->getInvalidMotionCount(), 2u);
    }

    TEST(RouteMotionValidator, InvalidStateStopsBendMotionAtTheLastValidSample)
    {
        // The 90° bend (0,0,0,+x) -> (50,50,0,+y): line to x = 40, arc to (50, 10), line up to y = 50.
        // States with y > 25 are invalid: y = 25 is reached at arc length 40 + 5π + 15.
        Fixture f;
        f.si->setStateValidityChecker([](const ob::State *s) { return positionOf(s).y() <= 25.0; });
        f.setup();
        RouteState a(f.space), b(f.space), last(f.space);
        RouteStateSpace::setPose(a.get(), {0, 0, 0}, {1, 0, 0});
        RouteStateSpace::setPose(b.get(), {50, 50, 0}, {0, 1, 0});
        EXPECT_FALSE(f.si->checkMotion(a.get(), b.get()));
        std::pair<ob::State *, double> lastValid{last.get(), -1.0};
        EXPECT_FALSE(f.si->checkMotion(a.get(), b.get(), lastValid));
        const double length = 80.0 + 5.0 * kPi;
        const unsigned int n = f.space->validSegmentCount(a.get(), b.get());
        const double expected = std::floor(n * (55.0 + 5.0 * kPi) / length) / n;
        EXPECT_DOUBLE_EQ(lastValid.second, expected);
        EXPECT_NEAR(positionOf(last.get()).x(), 50.0, 1e-9);
        EXPECT_NEAR(positionOf(last.get()).y(), 10.0 + (expected * length - 40.0 - 5.0 * kPi), 1e-9);
        EXPECT_LE(positionOf(last.get()).y(), 25.0);
    }

    TEST(RouteMotionValidator, CollisionInsideTheArcFindsTheArcSample)
    {
        // Same bend; x > 45 collides. On the arc centred (40, 10) with r = 10 starting at (40, 0),
        // x = 40 + 10 sin φ reaches 45 at φ = π/6, arc length 40 + 10π/6.
        Fixture f;
        f.setup([](const Route &route) { return staysBelowX(route, 45.0); });
        RouteState a(f.space), b(f.space), last(f.space);
        RouteStateSpace::setPose(a.get(), {0, 0, 0}, {1, 0, 0});
        RouteStateSpace::setPose(b.get(), {50, 50, 0}, {0, 1, 0});
        std::pair<ob::State *, double> lastValid{last.get(), -1.0};
        EXPECT_FALSE(f.si->checkMotion(a.get(), b.get(), lastValid));
        const double length = 80.0 + 5.0 * kPi;
        const unsigned int n = f.space->validSegmentCount(a.get(), b.get());
        const double expected = std::floor(n * (40.0 + 10.0 * kPi / 6.0) / length) / n;
        // The last valid state is never past the collision, and planners that add it to their tree as
        // the motion a -> last (KPIECE) must get a valid motion: a mid-arc state is not reachable by a
        // steered route from a (it would need an l_min/2 leg), so the validator backs off to the
        // straight leg, where the steered motion is the straight prefix itself.
        EXPECT_LE(lastValid.second, expected + 1.0 / n + 1e-12);
        EXPECT_GT(lastValid.second, 0.0);
        EXPECT_LE(positionOf(last.get()).x(), 45.0 + 1e-9);
        EXPECT_TRUE(f.si->checkMotion(a.get(), last.get()));
    }

    TEST(RouteMotionValidator, UnconnectedPairIsInvalidAtTheStart)
    {
        Fixture f;
        f.setup();
        RouteState a(f.space), b(f.space), last(f.space);
        RouteStateSpace::setPose(a.get(), {0, 0, 0}, {1, 0, 0});
        RouteStateSpace::setPose(b.get(), {1, 0, 0}, {-1, 0, 0});
        EXPECT_FALSE(f.si->checkMotion(a.get(), b.get()));
        std::pair<ob::State *, double> lastValid{last.get(), -1.0};
        EXPECT_FALSE(f.si->checkMotion(a.get(), b.get(), lastValid));
        EXPECT_EQ(lastValid.second, 0.0);
        EXPECT_TRUE(f.space->equalStates(last.get(), a.get()));
    }

    TEST(RouteMotionValidator, PrefixIsExactOnLinesArcsAndLegs)
    {
        Fixture f;
        RouteState a(f.space), b(f.space);
        RouteStateSpace::setPose(a.get(), {0, 0, 0}, {1, 0, 0});
        RouteStateSpace::setPose(b.get(), {50, 50, 0}, {0, 1, 0});
        const Route route = f.space->steeredRoute(a.get(), b.get());
        for (double s : {5.0, 40.0, 40.0 + kPi, 40.0 + 5.0 * kPi - 1e-3, 60.0, route.length()})
        {
            const Route cut = RouteMotionValidator::prefix(route, s);
            EXPECT_NEAR(cut.length(), s, 1e-9);
            EXPECT_NEAR((cut.endPose().position - route.evaluate(s).position).norm(), 0.0, 1e-9) << s;
            EXPECT_NEAR((cut.endPose().direction - route.evaluate(s).tangent).norm(), 0.0, 1e-9) << s;
        }
        EXPECT_TRUE(RouteMotionValidator::prefix(route, 0.0).empty());
    }

    /** Start and goal for the planning tests: opposite corners, different directions. */
    void setQuery(og::SimpleSetup &ss, const std::shared_ptr<RouteStateSpace> &space)
    {
        RouteState start(space), goal(space);
        RouteStateSpace::setPose(start.get(), {20, 20, 20}, {1, 0, 0});
        RouteStateSpace::setPose(goal.get(), {180, 170, 160}, {0, 0, 1});
        ss.setStartAndGoalStates(start, goal, 1e-6);
    }

    /** Checks every edge of \e path with the route space and returns the concatenated route. */
    Route checkedRoute(const og::PathGeometric &path, const RouteStateSpace &space)
    {
        Route whole;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const Route edge = space.steeredRoute(path.getState(i), path.getState(i + 1));
            if (!edge.empty())
                whole.append(edge);  // throws unless C¹ at the joint
        }
        return whole;
    }

    TEST(RoutePlanning, RrtConnectSolvesEmptyWorldWithTheMotionValidator)
    {
        Fixture f(0.0, 200.0);
        std::atomic<int> collisionCalls{0};
        f.setup([&](const Route &) {
            ++collisionCalls;
            return true;
        });
        og::SimpleSetup ss(f.si);
        setQuery(ss, f.space);
        ss.setPlanner(std::make_shared<og::RRTConnect>(f.si));
        const ob::PlannerStatus status = ss.solve(10.0);
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_GT(collisionCalls.load(), 0);

        const og::PathGeometric &path = ss.getSolutionPath();
        ASSERT_GE(path.getStateCount(), 2u);
        RouteState start(f.space), goal(f.space);
        RouteStateSpace::setPose(start.get(), {20, 20, 20}, {1, 0, 0});
        RouteStateSpace::setPose(goal.get(), {180, 170, 160}, {0, 0, 1});
        EXPECT_TRUE(f.space->equalStates(path.getState(0), start.get()));
        EXPECT_TRUE(f.space->equalStates(path.getState(path.getStateCount() - 1), goal.get()));

        double length = 0.0;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            EXPECT_TRUE(f.validator->checkMotion(path.getState(i), path.getState(i + 1))) << "edge " << i;
            length += f.space->distance(path.getState(i), path.getState(i + 1));
        }
        const Route whole = checkedRoute(path, *f.space);
        EXPECT_NEAR(whole.length(), length, 1e-6);
        // The chained route obeys the rules too: every edge has l_min/2 end legs.
        EXPECT_TRUE(whole.checkManufacturing(f.space->rules()).empty());
        EXPECT_NEAR((whole.startPose().position - Eigen::Vector3d(20, 20, 20)).norm(), 0.0, 1e-9);
        EXPECT_NEAR((whole.endPose().position - Eigen::Vector3d(180, 170, 160)).norm(), 0.0, 1e-9);
        EXPECT_GE(length, (Eigen::Vector3d(160, 150, 140)).norm());
    }

    TEST(RoutePlanning, RrtConnectAvoidsASphereObstacle)
    {
        const Eigen::Vector3d centre(100, 95, 90);
        const double radius = 45.0;
        const auto outside = [=](const Route &route) {
            for (const flexroute::CurveSample &sample : route.sample(0.5))
                if ((sample.position - centre).norm() <= radius)
                    return false;
            return true;
        };
        Fixture f(0.0, 200.0);
        f.si->setStateValidityChecker(
            [=](const ob::State *s) { return (positionOf(s) - centre).norm() > radius; });
        f.setup(outside);
        og::SimpleSetup ss(f.si);
        setQuery(ss, f.space);
        ss.setPlanner(std::make_shared<og::RRTConnect>(f.si));
        ASSERT_EQ(ss.solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
        const Route whole = checkedRoute(ss.getSolutionPath(), *f.space);
        EXPECT_TRUE(outside(whole));
        // The straight chord passes through the sphere, so the route must be longer than it.
        EXPECT_GT(whole.length(), (Eigen::Vector3d(160, 150, 140)).norm());
    }

    TEST(RoutePlanning, KpieceRunsOnTheDefaultProjection)
    {
        Fixture f(0.0, 200.0);
        f.setup();
        og::SimpleSetup ss(f.si);
        setQuery(ss, f.space);
        ss.getProblemDefinition()->getGoal()->as<ob::GoalState>()->setThreshold(60.0);
        ss.setPlanner(std::make_shared<og::KPIECE1>(f.si));
        const ob::PlannerStatus status = ss.solve(2.0);
        EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
            << status.asString();
        const og::PathGeometric &path = ss.getSolutionPath();
        ASSERT_GE(path.getStateCount(), 1u);
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            EXPECT_TRUE(f.validator->checkMotion(path.getState(i), path.getState(i + 1))) << "edge " << i;
    }
}  // namespace

namespace flexroute
{
    TEST(RouteMotionValidator, LastValidStateIsReachableByAValidMotion)
    {
        // Whatever a blocked motion reports as its last valid state, the motion from the start to that
        // state must itself be valid: planners add exactly that motion to their trees.
        Fixture f;
        f.setup([](const Route &route) { return staysBelowX(route, 60.0); });
        ompl::RNG rng(7);
        int blockedWithProgress = 0;
        for (int trial = 0; trial < 400; ++trial)
        {
            RouteState a(f.space), b(f.space), last(f.space);
            const Eigen::Vector3d da(rng.uniformReal(-1, 1), rng.uniformReal(-1, 1), rng.uniformReal(-1, 1));
            const Eigen::Vector3d db(rng.uniformReal(-1, 1), rng.uniformReal(-1, 1), rng.uniformReal(-1, 1));
            if (da.norm() < 0.1 || db.norm() < 0.1)
                continue;
            RouteStateSpace::setPose(a.get(), {rng.uniformReal(-150, 40), rng.uniformReal(-150, 150), 0.0}, da);
            RouteStateSpace::setPose(b.get(), {rng.uniformReal(-150, 150), rng.uniformReal(-150, 150), 0.0}, db);
            std::pair<ob::State *, double> lastValid{last.get(), -1.0};
            if (f.si->checkMotion(a.get(), b.get(), lastValid))
                continue;
            if (lastValid.second > 0.0)
            {
                ++blockedWithProgress;
                EXPECT_TRUE(f.si->checkMotion(a.get(), last.get())) << "trial " << trial;
            }
            else
                EXPECT_TRUE(f.space->equalStates(last.get(), a.get())) << "trial " << trial;
        }
        EXPECT_GT(blockedWithProgress, 10);
    }
}  // namespace flexroute
