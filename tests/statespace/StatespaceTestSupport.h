#ifndef FLEXROUTE_TESTS_STATESPACE_STATESPACETESTSUPPORT_H
#define FLEXROUTE_TESTS_STATESPACE_STATESPACETESTSUPPORT_H

// Helpers shared by the statespace tests.

#include <Eigen/Core>
#include <ompl/base/State.h>

#include "flexroute/statespace/RouteStateSpace.h"

namespace flexroute::test
{
    /** The coordinate axes. */
    inline const Eigen::Vector3d X{1.0, 0.0, 0.0}, Y{0.0, 1.0, 0.0}, Z{0.0, 0.0, 1.0};

    /** The position of a RouteStateSpace state. */
    inline Eigen::Vector3d positionOf(const ompl::base::State *state)
    {
        return RouteStateSpace::getPose(state).position;
    }
}  // namespace flexroute::test

#endif
