#ifndef FLEXROUTE_ROD_COSSERATROD_H
#define FLEXROUTE_ROD_COSSERATROD_H

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flexroute/rod/BandedHessian.h"
#include "flexroute/rod/CenterLine.h"
#include "flexroute/rod/ContactField.h"
#include "flexroute/rod/RodProperties.h"
#include "flexroute/rod/RodResults.h"
#include "flexroute/rod/RodState.h"

namespace flexroute
{
    /** \brief A discrete Cosserat rod (paper §4.1): N + 1 nodes φ_i and one unit quaternion p_j per
        edge on a staggered grid, with

        - shear/stretch strain per edge Γ_j = R(p_j)ᵀ(φ_{j+1} − φ_j)/h_j − e3 (Eq. 14),
        - bend/twist strain per interior node Ω_i = (2/ĥ_i) Im(p̄_{i−1} p_i) = (2/ĥ_i) sin(θ/2) n
          (second-order discrete Eq. 15, neighbours taken in one hemisphere),
        - energy W = Σ (h/2)(Γ−Γ⁰)ᵀK^Γ(Γ−Γ⁰) + Σ (ĥ/2)(Ω−Ω⁰)ᵀK^Ω(Ω−Ω⁰) − Σ m_i gᵀφ_i + Σ ĥ_i K^C d_i^{5/2}
          with K^Γ = diag(GA, GA, EA), K^Ω = diag(EI, EI, GJ), lumped masses m_i = ρA ĥ_i and the
          Hertz penetration d_i = max(0, radius − distance(φ_i)) (Eqs. 16–20).

        Rest state: the rest strains Γ⁰, Ω⁰ come from the discretised centre-line with rotation-
        minimising (Bishop) frames and the same formulas (preformed), or are zero (straight); the rest
        lengths h_j are the arc-length cells of the centre-line, scaled by the length scale λ.

        Each end is clamped (position fixed, frame = port frame turned by the end's twist about the
        port tangent; the bend term between clamp frame and first edge uses the half cell h/2) or free.

        Units: internally SI (m, N, J, kg); the centre-line, the contact field and the results are in
        mm (forces in N, moments in N m). The free degrees of freedom are ordered node, edge, node, ...
        (3 each: a position offset [m] or a body-frame rotation vector δθ [rad], p ← p ⊗ exp(δθ/2)),
        clamped nodes left out, which makes the Hessian block-banded. */
    class CosseratRod
    {
    public:
        /** \brief The two ends of the rod. */
        enum class End
        {
            Start,
            Goal
        };

        /** \brief \e preformed: the centre-line is the stress-free shape; otherwise the rest shape is
            straight with the same arc length. Both ends start clamped with zero twist, λ = 1, gravity
            (0, 0, −9.81) m/s² and no contact field.
            \throws InvalidArgument if the centre-line or the properties are invalid. */
        CosseratRod(const CenterLine &centerLine, const RodProperties &properties, bool preformed);

        /** \brief Number of edges N. */
        int elementCount() const { return static_cast<int>(restLength0_.size()); }
        /** \brief Number of nodes N + 1. */
        int nodeCount() const { return elementCount() + 1; }

        /** \brief Clamps (true) or frees (false) an end. */
        void setClamped(End end, bool clamped);
        /** \brief Whether \e end is clamped. */
        bool isClamped(End end) const { return clamped_[index(end)]; }

        /** \brief The clamp twist [rad] about the port tangent (a design variable; any finite value,
            several turns allowed). For a clamped end the current state's edges turn about their
            tangents by the change, spread linearly from the other clamp (a predictor for the next warm
            solve). \throws InvalidArgument if not finite. */
        void setTwist(End end, double radians);
        /** \brief The clamp twist of \e end [rad]. */
        double twist(End end) const { return twist_[index(end)]; }

        /** \brief The length scale λ > 0: rest lengths (and masses) scale by λ, rest curvature per unit
            length stays, clamps stay. \throws InvalidArgument unless finite and in [0.5, 2]. */
        void setLengthScale(double lambda);
        /** \brief The length scale λ. */
        double lengthScale() const { return lengthScale_; }

        /** \brief Gravitational acceleration [m/s²]. \throws InvalidArgument if not finite. */
        void setGravity(const Eigen::Vector3d &gravity);
        /** \brief Gravitational acceleration [m/s²]. */
        const Eigen::Vector3d &gravity() const { return gravity_; }

        /** \brief The obstacles (non-owning; must outlive the rod's use; nullptr = none). */
        void setContactField(const ContactField *field) { contactField_ = field; }
        /** \brief The contact field (nullptr = none). */
        const ContactField *contactField() const { return contactField_; }

        /** \brief The effective stiffnesses after defaults and caps: EA, GA [N], EI, GJ [N m²], K^C [N/m^{2.5}]. */
        double axialStiffness() const { return stiffnessGamma_[2]; }
        double shearStiffness() const { return stiffnessGamma_[0]; }
        double bendingStiffness() const { return stiffnessOmega_[0]; }
        double torsionalStiffness() const { return stiffnessOmega_[2]; }
        double contactStiffness() const { return contactStiffness_; }
        double radius() const { return radius_; }  ///< [m]

        /** \brief Total rest length λ·L [m]. */
        double restLength() const;
        /** \brief Total mass ρA·λL [kg]. */
        double mass() const { return properties_.massPerLength * restLength(); }

        /** \brief The current configuration (what the solver works on and results() reports). */
        const RodState &state() const { return state_; }
        /** \brief \throws InvalidArgument if the sizes are wrong, a value is not finite or a quaternion
            is not unit length (to 1e-6; it is renormalised). Clamped nodes are reset to the ports. */
        void setState(RodState state);
        /** \brief The start configuration of a cold solve: the centre-line with the rest frames, the
            clamp twists spread linearly along the arc length. */
        RodState initialState() const;

        /** \brief Number of free degrees of freedom. */
        int dofCount() const { return 3 * freeBlockCount(); }
        /** \brief Blocks of 3 free DOF (nodes and edges interleaved). */
        int freeBlockCount() const;

        /** \brief Time spent in contact queries by the assemble() calls so far [s]. */
        double contactQuerySeconds() const { return contactSeconds_; }

        /** \brief Energy of \e state with gravity scaled by \e loadFactor; \e parts (optional) gets the split. */
        double energy(const RodState &state, double loadFactor = 1.0, EnergyParts *parts = nullptr) const;

        /** \brief Energy, gradient over the free DOF (resized) and, when \e hessian is given, the
            Hessian (set to zero first; size dofCount()). The contact Hessian treats the obstacle normal
            as constant (exact for planes). */
        double assemble(const RodState &state, double loadFactor, Eigen::VectorXd &gradient,
                        BandedHessian *hessian, EnergyParts *parts = nullptr) const;

        /** \brief \e state moved by \e step over the free DOF (positions add, rotations p ⊗ exp(δθ/2)). */
        RodState retract(const RodState &state, const Eigen::VectorXd &step) const;

        /** \brief Estimated round-off noise of one edge's elastic force in \e state [N]:
            ε · max(EA, GA) · (2 + 2 max|φ| / h_min) — positions are absolute, so a strain formed from
            them carries ε |φ| / h of noise. The solver does not demand residuals below this floor. */
        double roundoffForce(const RodState &state) const;

        /** \brief The solver's update: \e state moved by \e step with the same first-order effect as
            retract(), but each chord turns exactly with its edge's rotation (c' = Q c + (δc − ω × c))
            and the positions are re-integrated from a clamped (or the start) end, a closure gap at the
            other clamp spread linearly over the arc length. This keeps stiff edges from stretching
            under large rotation steps (the second-order error of the linear position update that
            otherwise forces tiny Newton steps); quadratic convergence is unaffected. */
        RodState update(const RodState &state, const Eigen::VectorXd &step) const;

        /** \brief Per free block: true for an edge (rotation) block, false for a node block. */
        bool isRotationBlock(int freeBlock) const;
        /** \brief Rest length of the cell a free block belongs to [m] (edge length, or a node's dual length). */
        double blockLength(int freeBlock) const;

        /** \brief Results of the current state at \e loadFactor. */
        RodResults results(double loadFactor = 1.0) const;

        /** \brief The clamp frame of an end (port frame turned by the twist), as a quaternion. */
        Eigen::Quaterniond clampFrame(End end) const;

    private:
        static int index(End end) { return end == End::Start ? 0 : 1; }
        void buildRest(const CenterLine &centerLine, bool preformed);
        void resolveStiffness();
        int freeBlockOfNode(int node) const;
        int freeBlockOfEdge(int edge) const;
        double restLength(int edge) const { return lengthScale_ * restLength0_[edge]; }
        double dualLength(int node) const;
        double nodeMass(int node) const { return properties_.massPerLength * dualLength(node); }
        void clampNodes(RodState &state) const;

        // Energy pieces; each adds its energy and, if given, gradient and Hessian contributions.
        double addEdge(const RodState &state, int edge, Eigen::VectorXd *gradient, BandedHessian *hessian) const;
        double addBend(const Eigen::Quaterniond &pa, const Eigen::Quaterniond &pb, double dual,
                       const Eigen::Vector3d &restOmega, int blockA, int blockB, Eigen::VectorXd *gradient,
                       BandedHessian *hessian) const;
        double addBends(const RodState &state, Eigen::VectorXd *gradient, BandedHessian *hessian) const;
        double addGravity(const RodState &state, double loadFactor, Eigen::VectorXd *gradient) const;
        double addContact(const RodState &state, Eigen::VectorXd *gradient, BandedHessian *hessian) const;
        double penetration(const Eigen::Vector3d &position, Eigen::Vector3d &normal, double &clearance) const;
        double evaluate(const RodState &state, double loadFactor, Eigen::VectorXd *gradient, BandedHessian *hessian,
                        EnergyParts *parts) const;

        RodProperties properties_;
        std::vector<Eigen::Vector3d> centerNodes_;       // [m]
        std::vector<double> restLength0_;                // h_j at λ = 1 [m]
        std::vector<Eigen::Vector3d> restGamma_;         // Γ⁰_j
        std::vector<Eigen::Vector3d> restOmega_;         // Ω⁰_i, interior nodes 1..N−1 (index i)
        Eigen::Vector3d restOmegaStart_{Eigen::Vector3d::Zero()};
        Eigen::Vector3d restOmegaEnd_{Eigen::Vector3d::Zero()};
        std::vector<Eigen::Quaterniond> restFrames_;     // Bishop frames of the centre-line edges
        Eigen::Quaterniond portFrame_[2];                // untwisted port frames
        std::vector<double> midArcLength_;               // arc length of edge midpoints / total, in [0, 1]
        Eigen::Vector3d stiffnessGamma_{Eigen::Vector3d::Zero()};
        Eigen::Vector3d stiffnessOmega_{Eigen::Vector3d::Zero()};
        double contactStiffness_{0.0};
        double radius_{0.0};
        bool clamped_[2]{true, true};
        double twist_[2]{0.0, 0.0};
        double lengthScale_{1.0};
        Eigen::Vector3d gravity_{0.0, 0.0, -9.81};
        const ContactField *contactField_{nullptr};
        RodState state_;
        mutable double contactSeconds_{0.0};
    };
}  // namespace flexroute

#endif
