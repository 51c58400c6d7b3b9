#ifndef FLEXROUTE_ROD_NODECLAMP_H
#define FLEXROUTE_ROD_NODECLAMP_H

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flexroute
{
    /** \brief What a hold at an interior node keeps fixed (the clips of scenario format /2). */
    enum class ClampHold
    {
        Clamp,  ///< position, tangent and the rotation about the tangent
        Pivot   ///< position and tangent; the cross-section turns freely about the tangent
    };

    /** \brief A hold at an interior node: the node's position [mm] and the frame [d1 d2 d3] of its cross-
        section, d3 the tangent. The rod splits there like two rods meeting at a clamp: each
        neighbouring edge bends against the hold's frame over a half cell. For a Clamp, \e twist turns
        the frame about d3 (a design variable like the end twists); for a Pivot the angle about d3 is
        a degree of freedom of the rod (RodState::pivotAngles). */
    struct NodeClamp
    {
        int node{1};                                            ///< 1..N−1
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};      ///< [mm]
        Eigen::Quaterniond frame{Eigen::Quaterniond::Identity()};  ///< d3 = the held tangent
        ClampHold hold{ClampHold::Clamp};
        double twist{0.0};                                      ///< [rad] about d3 (Clamp only)
    };
}  // namespace flexroute

#endif
