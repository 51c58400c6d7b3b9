#ifndef FLEXROUTE_ROD_RODRESULTS_H
#define FLEXROUTE_ROD_RODRESULTS_H

#include <vector>

#include <Eigen/Core>

namespace flexroute
{
    /** \brief The rod's potential energy by part [N mm = mJ]. */
    struct EnergyParts
    {
        double stretchShear{0.0};  ///< Σ (h/2)(Γ−Γ⁰)ᵀK^Γ(Γ−Γ⁰)
        double bendTwist{0.0};     ///< Σ (ĥ/2)(Ω−Ω⁰)ᵀK^Ω(Ω−Ω⁰)
        double gravity{0.0};       ///< −Σ m_i gᵀφ_i (scaled by the load factor)
        double loads{0.0};         ///< −Σ (Fᵀφ_i + Mᵀψ_i) of the node loads (scaled by the load factor)
        double contact{0.0};       ///< W^C = Σ ĥ_i K^C d_i^{5/2}
        /** \brief The sum of all parts. */
        double total() const { return stretchShear + bendTwist + gravity + loads + contact; }
        /** \brief Elastic part only. */
        double elastic() const { return stretchShear + bendTwist; }
    };

    /** \brief What the rod looks like at one node (mm, N). */
    struct NodeResult
    {
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};     ///< [mm]
        Eigen::Matrix3d frame{Eigen::Matrix3d::Identity()};    ///< columns d1 d2 d3 (d3 tangent); a hold's frame at a held node
        double curvature{0.0};      ///< bending part of Ω [1/mm]
        double bendRadius{0.0};     ///< 1 / curvature [mm]; +inf when straight
        double clearance{0.0};      ///< centre-line distance − radius [mm]; +inf without contact field
        Eigen::Vector3d contactForce{Eigen::Vector3d::Zero()};  ///< force of the obstacle on the rod [N]
    };

    /** \brief The load a clamp puts on the rod: force [N] and moment [N mm] about the clamp point
        (world frame). Zero for a free end. */
    struct ClampReaction
    {
        Eigen::Vector3d force{Eigen::Vector3d::Zero()};
        Eigen::Vector3d moment{Eigen::Vector3d::Zero()};
    };

    /** \brief Results of a rod configuration: per node, the clamp reactions and the totals. */
    struct RodResults
    {
        std::vector<NodeResult> nodes;
        ClampReaction start;
        ClampReaction end;
        std::vector<ClampReaction> nodeClamps;                  ///< per node hold, in the order added
        EnergyParts energy;
        double contactEnergy{0.0};                              ///< W^C [N mm]
        Eigen::Vector3d totalContactForce{Eigen::Vector3d::Zero()};  ///< [N]
        Eigen::Vector3d weight{Eigen::Vector3d::Zero()};        ///< Σ m_i g at the load factor [N]
        Eigen::Vector3d appliedForce{Eigen::Vector3d::Zero()};  ///< Σ F of the node loads at the load factor [N]
        /** \brief Σ (φ_i × F_i + J(ψ)⁻ᵀ M_i) of the node loads about the origin at the load factor
            [N mm]: with the weight's and the holds' moments it balances (the moment a node moment
            really applies, see NodeLoad). */
        Eigen::Vector3d appliedMoment{Eigen::Vector3d::Zero()};
        double minClearance{0.0};                               ///< [mm]
        double minBendRadius{0.0};                              ///< [mm]
    };
}  // namespace flexroute

#endif
