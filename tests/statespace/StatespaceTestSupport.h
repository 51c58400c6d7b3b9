#ifndef FLEXROUTE_TESTS_STATESPACE_STATESPACETESTSUPPORT_H
#define FLEXROUTE_TESTS_STATESPACE_STATESPACETESTSUPPORT_H

// Helpers shared by the statespace tests.

#include <Eigen/Core>
#include <ompl/base/State.h>

#include "flexroute/statespace/RouteStateSpace.h"
#include "geometry/GeometryTestSupport.h"

namespace flexroute::test
{
    /** The position of a RouteStateSpace state. */
    inline Eigen::Vector3d positionOf(const ompl::base::State *state)
    {
        return RouteStateSpace::getPose(state).position;
    }
}  // namespace flexroute::test

#endif
