#ifndef FLEXROUTE_ROD_RODSTATE_H
#define FLEXROUTE_ROD_RODSTATE_H

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flexroute
{
    /** \brief A configuration of a discrete Cosserat rod: node positions [mm], one unit quaternion per
        edge (frame [d1 d2 d3], d3 along the edge's tangent) and the rotation about the tangent of each
        pivot hold [rad] (CosseratRod::addNodeClamp with ClampHold::Pivot, in the order added), and the
        design it was made for (length scale λ, twists of the ends and node holds): when the rod's design
        differs, the solver first scales every chord by the ratio of λ (keeping the strains) and turns
        the edges by the twist changes (spread between the holds), so that a state solved for another
        design is a good warm start. Held nodes are part of the state but the solver never moves them. */
    struct RodState
    {
        std::vector<Eigen::Vector3d> positions;      ///< N + 1 nodes [mm]
        std::vector<Eigen::Quaterniond> rotations;   ///< N edges, unit quaternions
        std::vector<double> pivotAngles;             ///< one per pivot hold [rad]
        double lengthScale{1.0};                     ///< λ of the rest lengths this configuration belongs to
        std::vector<double> twists;                  ///< twists (start, goal, node holds...) it belongs to; empty: the rod's
    };
}  // namespace flexroute

#endif
