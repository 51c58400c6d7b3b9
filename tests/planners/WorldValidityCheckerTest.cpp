// WorldValidityChecker: the World as an OMPL state validity checker on pose states.

#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>

#include "flexroute/common/Errors.h"
#include "flexroute/planners/WorldValidityChecker.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/statespace/PoseStateSpace.h"

using namespace flexroute;
using Eigen::Vector3d;

TEST(WorldValidityChecker, PoseStatesAgainstTheWorld)
{
    Scenario s;
    s.name = "validity-test";
    s.component.radius = 4.0;
    s.component.minBendRadius = 20.0;
    s.start = Pose{{-80, 0, 0}, {1, 0, 0}};
    s.goal = Pose{{80, 0, 0}, {1, 0, 0}};
    s.bounds = Bounds{{-100, -50, -50}, {100, 50, 50}};
    s.obstacles.push_back({SphereSpec{{0, 0, 0}, 10.0}, "obstacles[0].sphere"});
    const auto world = World::build(s);
    auto space = std::make_shared<PoseStateSpace>();
    space->setBounds(world->bounds().min, world->bounds().max);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    auto checker = std::make_shared<WorldValidityChecker>(si, world, 4.0);
    ompl::base::State *state = space->allocState();
    PoseStateSpace::setPose(state, Vector3d(0, 0, 15), Vector3d(1, 0, 0));
    EXPECT_TRUE(checker->isValid(state));
    EXPECT_DOUBLE_EQ(checker->clearance(state), 1.0);
    PoseStateSpace::setPose(state, Vector3d(0, 0, 13.5), Vector3d(1, 0, 0));
    EXPECT_FALSE(checker->isValid(state));
    EXPECT_DOUBLE_EQ(checker->clearance(state), -0.5);
    PoseStateSpace::setPose(state, Vector3d(0, 0, 60), Vector3d(1, 0, 0));  // outside the bounds
    EXPECT_FALSE(checker->isValid(state));
    WorldValidityChecker withClearance(si, world, 4.0, 2.0);
    PoseStateSpace::setPose(state, Vector3d(0, 0, 15), Vector3d(1, 0, 0));
    EXPECT_FALSE(withClearance.isValid(state));
    EXPECT_DOUBLE_EQ(withClearance.clearance(state), -1.0);
    // A custom position extractor.
    WorldValidityChecker shifted(si, world, 4.0, 0.0, [](const ompl::base::State *st) {
        return Vector3d(PoseStateSpace::getPose(st).position + Vector3d(0, 0, -15));
    });
    EXPECT_FALSE(shifted.isValid(state));
    space->freeState(state);
    EXPECT_THROW(WorldValidityChecker(si, nullptr, 4.0), InvalidArgument);
}
