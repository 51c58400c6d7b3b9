#ifndef FLEXROUTE_ROD_NODELOAD_H
#define FLEXROUTE_ROD_NODELOAD_H

#include <Eigen/Core>

namespace flexroute
{
    /** \brief An external load at a node, in the world frame: a dead force [N] (constant in direction
        and size) and a moment [N mm] about a fixed axis.

        The moment does work on the total rotation ψ of the node's cross-section from its rest frame
        (potential −M·ψ, ψ the rotation vector of R Rᵀ_rest, as concentrated moments of Abaqus and other
        large-rotation codes): exact for a rotation about a fixed axis (every planar problem), in 3D
        the moment applied is J(ψ)⁻ᵀ M, which differs from M at second order in |ψ|. Valid for
        |ψ| < π. Like gravity, node loads scale with the solver's load factor. */
    struct NodeLoad
    {
        int node{0};                                         ///< 0..N
        Eigen::Vector3d force{Eigen::Vector3d::Zero()};      ///< [N]
        Eigen::Vector3d moment{Eigen::Vector3d::Zero()};     ///< [N mm]
    };
}  // namespace flexroute

#endif
