#ifndef FLEXROUTE_TESTS_GEOMETRY_GEOMETRYTESTSUPPORT_H
#define FLEXROUTE_TESTS_GEOMETRY_GEOMETRYTESTSUPPORT_H

// Helpers shared by the geometry and statespace tests.

#include <Eigen/Core>

namespace flexroute::test
{
    /** The coordinate axes. */
    inline const Eigen::Vector3d X{1.0, 0.0, 0.0}, Y{0.0, 1.0, 0.0}, Z{0.0, 0.0, 1.0};
}  // namespace flexroute::test

#endif
