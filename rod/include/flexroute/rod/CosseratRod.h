#ifndef FLEXROUTE_ROD_COSSERATROD_H
#define FLEXROUTE_ROD_COSSERATROD_H

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flexroute/rod/BandedHessian.h"
#include "flexroute/rod/CenterLine.h"
#include "flexroute/rod/ContactField.h"
#include "flexroute/rod/NodeClamp.h"
#include "flexroute/rod/NodeLoad.h"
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
          − Σ (Fᵀφ_i + Mᵀψ_i) with K^Γ = diag(GA, GA, EA), K^Ω = diag(EI, EI, GJ), lumped masses
          m_i = ρA ĥ_i, the Hertz penetration d_i = max(0, radius − distance(φ_i)) (Eqs. 16–20), summed
          over every obstacle the node reaches (ContactField::queryAll), and node loads (NodeLoad).

        Rest state: the rest strains Γ⁰, Ω⁰ come from the discretised centre-line with rotation-
        minimising (Bishop) frames and the same formulas (preformed), or are zero (straight); the rest
        lengths h_j are the arc-length cells of the centre-line, scaled by the length scale λ.

        Holds: each end is clamped (position and frame fixed; by default the centre-line's end and the
        port frame, or any absolute pose, setClampPose(); the twist turns the frame further about its
        tangent; the bend term between clamp frame and first edge uses the half cell h/2) or free.
        Interior nodes can be held by a NodeClamp (position, tangent and optionally the rotation about
        it), which splits the bend term there into two half cells against the hold's frame.

        Units at the API: millimetres for every length and position (nodes, radius, rest length,
        curvature in 1/mm), forces in N, moments and energies in N mm; the section constants as
        quoted (EI, GJ in N m², EA, GA in N, mass per length in kg/m, gravity in m/s², K^C in
        N/m^{2.5}). The same units are used inside, with EI and GJ converted once to N mm².

        Degrees of freedom: ordered node, edge, node, ... (3 each: a position offset [mm] or a
        body-frame rotation vector δθ [rad], p ← p ⊗ exp(δθ/2)); held nodes are left out, a pivot
        hold takes its node's place with the rotation about its tangent (its other two components are
        inert: zero gradient, unit Hessian diagonal). The Hessian is block-banded (block bandwidth 2). */
    class CosseratRod
    {
    public:
        /** \brief The two ends of the rod. */
        enum class End
        {
            Start,
            Goal
        };

        /** \brief What a free block of 3 DOF is. */
        enum class BlockKind
        {
            Position,  ///< a node's position [mm]
            Rotation,  ///< an edge's body-frame rotation vector [rad]
            Pivot      ///< a pivot hold's rotation about its tangent [rad] (third component only)
        };

        /** \brief \e preformed: the centre-line is the stress-free shape; otherwise the rest shape is
            straight with the same arc length. Both ends start clamped at the centre-line's ends with
            the port frames and zero twist, λ = 1, gravity (0, 0, −9.81) m/s², no loads, no interior
            holds and no contact field. \throws InvalidArgument if the centre-line or the properties are invalid. */
        CosseratRod(const CenterLine &centerLine, const RodProperties &properties, bool preformed);

        /** \brief Number of edges N. */
        int elementCount() const { return static_cast<int>(restLength0_.size()); }
        /** \brief Number of nodes N + 1. */
        int nodeCount() const { return elementCount() + 1; }

        /** \brief Clamps (true) or frees (false) an end. */
        void setClamped(End end, bool clamped);
        /** \brief Whether \e end is clamped. */
        bool isClamped(End end) const { return clamped_[index(end)]; }

        /** \brief The clamp twist [rad] about the clamp frame's tangent (a design variable; any finite
            value, several turns allowed). The next solve first turns the edges of a state made at other
            twists (RodState::twists) by the change, spread linearly in arc length towards the next
            rotation hold (a predictor for warm solves). \throws InvalidArgument if not finite. */
        void setTwist(End end, double radians);
        /** \brief The clamp twist of \e end [rad]. */
        double twist(End end) const { return twist_[index(end)]; }

        /** \brief Clamps \e end at an absolute pose: node position [mm] and frame [d1 d2 d3] (d3 = the
            rod's tangent there, pointing from start to goal). The twist keeps turning this frame about
            its d3. \throws InvalidArgument if not finite. */
        void setClampPose(End end, const Eigen::Vector3d &position, const Eigen::Quaterniond &frame);
        /** \brief The clamp position of \e end [mm]. */
        const Eigen::Vector3d &clampPosition(End end) const { return clampPosition_[index(end)]; }
        /** \brief The clamp frame of \e end (its pose's frame turned by the twist), as a quaternion. */
        Eigen::Quaterniond clampFrame(End end) const;
        /** \brief The port frame of \e end: the rest frame carried to the centre-line's port tangent
            (the default clamp frame; the frame the twist design variable refers to). */
        const Eigen::Quaterniond &portFrame(End end) const { return portFrame_[index(end)]; }

        /** \brief Holds interior node \e hold.node (1..N−1) as \e hold says. Returns its index among the
            node holds (the order of RodResults::nodeClamps). Resets the state to initialState().
            \throws InvalidArgument for an end node, a node held already, a non-unit frame or non-finite values. */
        int addNodeClamp(const NodeClamp &hold);
        /** \brief Holds \e node at \e position [mm] with tangent \e tangent (normalised): the frame is the
            rest cross-section frame at the node turned onto the tangent. \throws as above, or for a zero tangent. */
        int addNodeClamp(int node, const Eigen::Vector3d &position, const Eigen::Vector3d &tangent,
                         ClampHold hold = ClampHold::Clamp);
        /** \brief The rotation about the tangent of Clamp hold \e index [rad] (a design variable).
            \throws InvalidArgument for a bad index, a Pivot hold or a non-finite value. */
        void setNodeClampTwist(int index, double radians);
        /** \brief The node holds, in the order added. */
        const std::vector<NodeClamp> &nodeClamps() const { return holds_; }
        /** \brief Removes every node hold (resets the state to initialState()). */
        void clearNodeClamps();

        /** \brief Adds a load at a node (several loads at one node add up). \throws InvalidArgument for
            a node outside 0..N or non-finite values. */
        void addNodeLoad(const NodeLoad &load);
        /** \brief Removes every node load. */
        void clearNodeLoads() { loads_.clear(); }
        /** \brief The node loads, in the order added. */
        const std::vector<NodeLoad> &nodeLoads() const { return loads_; }

        /** \brief The length scale λ > 0: rest lengths (and masses) scale by λ, rest curvature per unit
            length stays, holds stay. The next solve scales the chords of the state (made for another
            λ, RodState::lengthScale) by the ratio first. \throws InvalidArgument unless finite and in [0.5, 2]. */
        void setLengthScale(double lambda);
        /** \brief The length scale λ. */
        double lengthScale() const { return lengthScale_; }

        /** \brief Gravitational acceleration [m/s²]. \throws InvalidArgument if not finite. */
        void setGravity(const Eigen::Vector3d &gravity);
        /** \brief Gravitational acceleration [m/s²]. */
        const Eigen::Vector3d &gravity() const { return gravity_; }

        /** \brief The obstacles (non-owning; must outlive the rod's use; nullptr = none). The rod keeps
            the last answer per node and asks again only when the node moved, so the field must not
            change while it is set (set it again after a change). */
        void setContactField(const ContactField *field);
        /** \brief The contact field (nullptr = none). */
        const ContactField *contactField() const { return contactField_; }

        /** \brief The effective stiffnesses after defaults: EA, GA [N], EI, GJ [N m²], K^C [N/m^{2.5}]. */
        double axialStiffness() const { return stiffnessGamma_[2]; }
        double shearStiffness() const { return stiffnessGamma_[0]; }
        double bendingStiffness() const { return kSquareMetresPerSquareMillimetre * stiffnessOmega_[0]; }
        double torsionalStiffness() const { return kSquareMetresPerSquareMillimetre * stiffnessOmega_[2]; }
        double contactStiffness() const { return contactStiffness_; }
        double radius() const { return radius_; }  ///< [mm]

        /** \brief Total rest length λ·L [mm]. */
        double restLength() const;
        /** \brief Total mass ρA·λL [kg]. */
        double mass() const { return properties_.massPerLength * 1.0e-3 * restLength(); }
        /** \brief The size of the external loads at full load factor [N]: weight + Σ |F| + Σ |M| / L. */
        double loadScale() const;

        /** \brief The current configuration (what the solver works on and results() reports). */
        const RodState &state() const { return state_; }
        /** \brief \throws InvalidArgument if the sizes are wrong, a value is not finite or a quaternion
            is not unit length (to 1e-6; it is renormalised). Held nodes are reset to their holds. */
        void setState(RodState state);
        /** \brief The start configuration of a cold solve: the centre-line (held nodes at their holds)
            with the rest frames, each turned about its tangent by the roll of the holds (twist and the
            hold frames' own roll) interpolated linearly in arc length between rotation holds. */
        RodState initialState() const;

        /** \brief Number of free degrees of freedom. */
        int dofCount() const { return 3 * freeBlockCount(); }
        /** \brief Blocks of 3 free DOF (nodes, edges and pivots interleaved). */
        int freeBlockCount() const { return static_cast<int>(blockKind_.size()); }
        /** \brief What free block \e freeBlock is. */
        BlockKind blockKind(int freeBlock) const { return blockKind_[freeBlock]; }
        /** \brief Per free block: true for an edge rotation or pivot block, false for a node block. */
        bool isRotationBlock(int freeBlock) const { return blockKind_[freeBlock] != BlockKind::Position; }
        /** \brief Rest length of the cell a free block belongs to [mm] (edge length, or a node's dual length). */
        double blockLength(int freeBlock) const;
        /** \brief Number of node position blocks (the unknowns of assemblePositions()). */
        int positionBlockCount() const { return static_cast<int>(positionBlocks_.size()); }
        /** \brief The free block of the k-th position block. */
        int positionBlock(int k) const { return positionBlocks_[k]; }
        /** \brief The node of the k-th position block. */
        int positionNode(int k) const { return positionNodes_[k]; }
        /** \brief Whether any node's position is held (an end clamp or a node hold). */
        bool holdsAnyPosition() const;

        /** \brief Time spent in contact queries by the assemble() calls so far [s]. */
        double contactQuerySeconds() const { return contactSeconds_; }

        /** \brief Energy of \e state [N mm] with gravity and loads scaled by \e loadFactor; \e parts
            (optional) gets the split. */
        double energy(const RodState &state, double loadFactor = 1.0, EnergyParts *parts = nullptr) const;

        /** \brief Energy [N mm], gradient over the free DOF (resized; N per mm, N mm per rad) and, when
            \e hessian is given, the Hessian (set to zero first; size dofCount()). The contact Hessian
            treats the obstacle normal as constant (exact for planes); node moments' Hessian is a
            central difference of their analytic gradient (relative error about 1e-10). */
        double assemble(const RodState &state, double loadFactor, Eigen::VectorXd &gradient,
                        BandedHessian *hessian, EnergyParts *parts = nullptr) const;

        /** \brief The part of the energy that depends on node positions (stretch/shear, gravity, contact,
            node forces), its gradient over the position blocks (3 per block, in their order) and their
            block-tridiagonal Hessian (blocks = positionBlockCount(), bandwidth 1), for relaxing the
            positions at fixed rotations. */
        double assemblePositions(const RodState &state, double loadFactor, Eigen::VectorXd &gradient,
                                 BandedHessian *hessian) const;

        /** \brief The part of the energy that depends on the rotations only (bend/twist, node moments) [N mm]:
            energy() = assemblePositions() + rotationEnergy(). */
        double rotationEnergy(const RodState &state, double loadFactor) const;

        /** \brief \e state moved by \e step over the free DOF (positions add, rotations p ⊗ exp(δθ/2)). */
        RodState retract(const RodState &state, const Eigen::VectorXd &step) const;

        /** \brief The solver's update: \e state moved by \e step with the same first-order effect as
            retract(), but each chord turns exactly with its edge's rotation (c' = Q c + (δc − ω × c)),
            positions are re-integrated outwards from the held nodes, and the gap at the next held node
            of every span between two held positions is closed by turning the span's edges (the
            least-squares turn ω_j = μ × t_j, iterated), not by stretching them; what a (nearly) straight
            span cannot close by turning is spread linearly over its nodes. The chords are first scaled
            by λ / \e state.lengthScale and the edges turned by the change of the twists since \e state.twists
            (a state made for another design). This keeps stiff edges from
            stretching under large rotation steps (the second-order error of a linear update that
            otherwise forces tiny Newton steps once EA L²/EI is large); the first-order effect, and so
            quadratic convergence, is unchanged. A zero step makes \e state consistent with the holds. */
        RodState update(const RodState &state, const Eigen::VectorXd &step) const;

        /** \brief Estimated round-off noise of one edge's elastic force in \e state [N]:
            ε · max(EA, GA) · (2 + 2 max|φ| / h_min) — positions are absolute, so a strain formed from
            them carries ε |φ| / h of noise. The solver does not demand residuals below this floor. */
        double roundoffForce(const RodState &state) const;

        /** \brief Results of the current state at \e loadFactor. */
        RodResults results(double loadFactor = 1.0) const;

    private:
        static constexpr double kSquareMetresPerSquareMillimetre = 1.0e-6;

        /** A node hold with its derived data. */
        struct HoldData
        {
            Eigen::Vector3d restOmegaBefore{Eigen::Vector3d::Zero()};  // half cell (p_{i−1}, C)
            Eigen::Vector3d restOmegaAfter{Eigen::Vector3d::Zero()};   // half cell (C, p_i)
            Eigen::Quaterniond restFrame{Eigen::Quaterniond::Identity()};  // rest cross-section frame at the node
            int pivot{-1};                                             // index into RodState::pivotAngles
        };

        static int index(End end) { return end == End::Start ? 0 : 1; }
        void buildRest(const CenterLine &centerLine, bool preformed);
        void resolveStiffness();
        void buildBlocks();
        int holdAt(int node) const { return holdOfNode_[node]; }
        bool holdsPosition(int node) const;
        double restLength(int edge) const { return lengthScale_ * restLength0_[edge]; }
        double dualLength(int node) const;
        double nodeWeight(int node, double loadFactor, Eigen::Vector3d &weight) const;
        void resetHeldNodes(RodState &state) const;
        Eigen::Quaterniond holdFrame(int hold, const RodState &state) const;
        double holdRoll(int hold) const;
        std::vector<double> designTwists() const;
        std::vector<std::pair<double, double>> rotationHolds(const std::vector<double> &values) const;
        static double interpolate(const std::vector<std::pair<double, double>> &holds, double s);
        void predictTwists(RodState &state) const;
        double endRoll(End end) const;
        void integrateAndClose(RodState &state, std::vector<Eigen::Vector3d> &chords,
                               const Eigen::Vector3d &freeStart) const;
        void closeSpan(RodState &state, std::vector<Eigen::Vector3d> &chords, int first, int last) const;

        // Energy pieces; each adds its energy and, if given, gradient and Hessian contributions.
        double addEdge(const RodState &state, int edge, Eigen::VectorXd *gradient, BandedHessian *hessian,
                       bool positionsOnly) const;
        double addBend(const Eigen::Quaterniond &pa, const Eigen::Quaterniond &pb, double dual,
                       const Eigen::Vector3d &restOmega, int blockA, int blockB, Eigen::VectorXd *gradient,
                       BandedHessian *hessian) const;
        double addBends(const RodState &state, Eigen::VectorXd *gradient, BandedHessian *hessian) const;
        double addGravityAndForces(const RodState &state, double loadFactor, Eigen::VectorXd *gradient,
                                   bool positionsOnly, double &forceEnergy) const;
        double addMoments(const RodState &state, double loadFactor, Eigen::VectorXd *gradient,
                          BandedHessian *hessian) const;
        double addContact(const RodState &state, Eigen::VectorXd *gradient, BandedHessian *hessian,
                          bool positionsOnly) const;
        const std::vector<ContactQuery> &contactsAt(int node, const Eigen::Vector3d &position) const;
        double evaluate(const RodState &state, double loadFactor, Eigen::VectorXd *gradient, BandedHessian *hessian,
                        EnergyParts *parts) const;
        int nodeSlot(int node, bool positionsOnly) const;

        RodProperties properties_;
        std::vector<Eigen::Vector3d> centerNodes_;       // [mm]
        std::vector<double> restLength0_;                // h_j at λ = 1 [mm]
        std::vector<Eigen::Vector3d> restGamma_;         // Γ⁰_j
        std::vector<Eigen::Vector3d> restOmega_;         // Ω⁰_i [1/mm], interior nodes 1..N−1 (index i)
        Eigen::Vector3d restOmegaStart_{Eigen::Vector3d::Zero()};
        Eigen::Vector3d restOmegaEnd_{Eigen::Vector3d::Zero()};
        std::vector<Eigen::Quaterniond> restFrames_;     // Bishop frames of the centre-line edges
        bool preformed_{true};
        Eigen::Quaterniond portFrame_[2];                // untwisted port frames
        Eigen::Quaterniond clampBase_[2];                // clamp frames before the twist
        Eigen::Vector3d clampPosition_[2];               // [mm]
        std::vector<double> midArcLength_;               // arc length of edge midpoints / total, in [0, 1]
        std::vector<double> nodeArcLength_;              // arc length of nodes / total, in [0, 1]
        Eigen::Vector3d stiffnessGamma_{Eigen::Vector3d::Zero()};  // GA, GA, EA [N]
        Eigen::Vector3d stiffnessOmega_{Eigen::Vector3d::Zero()};  // EI, EI, GJ [N mm²]
        double contactStiffness_{0.0};                   // [N/m^2.5]
        double contactScale_{0.0};                       // K^C in N/mm^2.5·(energy per mm): K^C · 1e-7.5
        double radius_{0.0};                             // [mm]
        bool clamped_[2]{true, true};
        double twist_[2]{0.0, 0.0};
        double lengthScale_{1.0};
        Eigen::Vector3d gravity_{0.0, 0.0, -9.81};
        const ContactField *contactField_{nullptr};
        std::vector<NodeClamp> holds_;
        std::vector<HoldData> holdData_;
        std::vector<int> holdOfNode_;                    // hold index or −1, per node
        std::vector<NodeLoad> loads_;
        // Free blocks: per node / edge its block (−1 when held), per block its kind.
        std::vector<int> blockOfNode_;
        std::vector<int> blockOfEdge_;
        std::vector<BlockKind> blockKind_;
        std::vector<double> blockLength0_;               // at λ = 1 [mm]
        std::vector<int> positionBlocks_;                // free blocks that are node positions
        std::vector<int> positionNodes_;                 // their nodes
        std::vector<int> positionSlotOfNode_;            // position block index per node, −1 when held
        RodState state_;
        mutable double contactSeconds_{0.0};
        mutable std::vector<Eigen::Vector3d> queriedPosition_;  // per node: where the field was last asked
        mutable std::vector<std::vector<ContactQuery>> queried_;  // and what it answered (nearest first)
    };
}  // namespace flexroute

#endif
