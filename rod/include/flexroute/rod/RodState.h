#ifndef FLEXROUTE_ROD_RODSTATE_H
#define FLEXROUTE_ROD_RODSTATE_H

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flexroute
{
    /** \brief A configuration of a discrete Cosserat rod in internal units: node positions [m] and one
        unit quaternion per edge (frame [d1 d2 d3], d3 along the edge's tangent). Clamped nodes are
        part of the state but the solver never moves them. */
    struct RodState
    {
        std::vector<Eigen::Vector3d> positions;      ///< N + 1 nodes [m]
        std::vector<Eigen::Quaterniond> rotations;   ///< N edges, unit quaternions
    };
}  // namespace flexroute

#endif
