#include "flexroute/rod/CosseratRod.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "RotationMath.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        constexpr double kStandardGravity = 9.81;
        constexpr double kMetresPerMillimetre = 1.0e-3;
        // K^C [N/m^2.5] → [N mm / (mm · mm^2.5)]: energy per length [N] = K d^2.5 with d in m, = 1e-7.5 K d^2.5 with d in mm.
        const double kContactToMillimetre = std::pow(10.0, -7.5);
        // Step of the central difference that gives a node moment's Hessian from its analytic gradient.
        constexpr double kMomentDifferenceStep = 1e-5;
        // Turning a span's edges to close its gap: a few Gauss–Newton iterations, each turning an edge
        // by at most this much; the regularisation (relative to the trace) keeps a straight span from
        // asking for huge turns along its own direction (it cannot close there: that is stretch).
        constexpr int kCloseIterations = 3;
        constexpr double kMaxCloseTurn = 0.3;
        constexpr double kCloseRegularisation = 1e-2;
        // A gap below this (relative to the span) is left to the relaxation. (1e-10 changed the inner
        // solutions by ~1e-10, enough to send the Ipopt refinement of three-tori, whose finite-difference
        // gradients cross contact kinks, to an infeasible design: ThreeToriLoop.Ipopt... is that sensitive.)
        constexpr double kCloseTolerance = 1e-12;

        using rotation::skew;

        /** Shear/stretch term of one edge at the current state. */
        struct EdgeTerm
        {
            Eigen::Matrix3d rotation;
            Eigen::Vector3d u;  // Rᵀ t
            Eigen::Vector3d w;  // K^Γ (Γ − Γ⁰)
            double energy;
        };

        EdgeTerm edgeTerm(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Quaterniond &p, double h,
                          const Eigen::Vector3d &restGamma, const Eigen::Vector3d &stiffness)
        {
            EdgeTerm term;
            term.rotation = p.toRotationMatrix();
            term.u = term.rotation.transpose() * ((b - a) / h);
            Eigen::Vector3d strain = term.u - restGamma;
            strain.z() -= 1.0;
            term.w = stiffness.cwiseProduct(strain);
            term.energy = 0.5 * h * strain.dot(term.w);
            return term;
        }

        /** Bend/twist term between two frames at the current state. */
        struct BendTerm
        {
            Eigen::Vector3d omega;  // Ω
            Eigen::Vector3d z;      // K^Ω (Ω − Ω⁰)
            Eigen::Matrix3d aA;     // ĥ ∂Ω/∂θ_a
            Eigen::Matrix3d aB;     // ĥ ∂Ω/∂θ_b
            double w;
            Eigen::Vector3d v;
            double energy;
        };

        BendTerm bendTerm(const Eigen::Quaterniond &pa, const Eigen::Quaterniond &pb, double dual,
                          const Eigen::Vector3d &restOmega, const Eigen::Vector3d &stiffness)
        {
            BendTerm term;
            const Eigen::Quaterniond q = rotation::relative(pa, pb);
            term.w = q.w();
            term.v = q.vec();
            term.omega = (2.0 / dual) * term.v;
            const Eigen::Vector3d strain = term.omega - restOmega;
            term.z = stiffness.cwiseProduct(strain);
            term.energy = 0.5 * dual * strain.dot(term.z);
            const Eigen::Matrix3d vx = skew(term.v);
            term.aA = -term.w * Eigen::Matrix3d::Identity() + vx;
            term.aB = term.w * Eigen::Matrix3d::Identity() + vx;
            return term;
        }

        /** Rotation vector ψ of frame \e p from its reference \e reference (world frame), and whether |ψ| < π. */
        bool rotationFrom(const Eigen::Quaterniond &p, const Eigen::Quaterniond &reference, Eigen::Vector3d &psi)
        {
            psi = rotation::log(p * reference.conjugate());
            return psi.norm() < kPi - 1e-6;
        }

        /** Body-frame gradient of −Mᵀψ(p) (ψ from \e reference): −Rᵀ J_l(ψ)⁻ᵀ M. */
        Eigen::Vector3d momentGradient(const Eigen::Quaterniond &p, const Eigen::Quaterniond &reference,
                                       const Eigen::Vector3d &moment)
        {
            Eigen::Vector3d psi;
            rotationFrom(p, reference, psi);
            return -(p.toRotationMatrix().transpose() * (rotation::leftJacobianInverse(psi).transpose() * moment));
        }

        void addTo(Eigen::VectorXd *gradient, int block, const Eigen::Vector3d &g)
        {
            if (gradient && block >= 0)
                gradient->segment<3>(3 * block) += g;
        }

        void addTo(BandedHessian *hessian, int row, int col, const Eigen::Matrix3d &m)
        {
            if (hessian && row >= 0 && col >= 0)
                hessian->addBlock(row, col, m);
        }

        void requireFiniteValue(double value, const char *name)
        {
            if (!std::isfinite(value))
                throw InvalidArgument(std::string(name) + " " + formatNumber(value) + " must be finite");
        }

        void requireUnitFrame(const Eigen::Quaterniond &frame, const char *name)
        {
            const double norm = frame.norm();
            if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6)
                throw InvalidArgument(std::string(name) + " frame quaternion has norm " + formatNumber(norm) +
                                      ", must be unit length");
        }

        Eigen::Quaterniond aboutTangent(double angle)
        {
            return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
        }
    }  // namespace

    CosseratRod::CosseratRod(const CenterLine &centerLine, const RodProperties &properties, bool preformed)
      : properties_(properties)
    {
        centerLine.validate();
        properties_.validate();
        buildRest(centerLine, preformed);
        resolveStiffness();
        clampPosition_[0] = centerNodes_.front();
        clampPosition_[1] = centerNodes_.back();
        clampBase_[0] = portFrame_[0];
        clampBase_[1] = portFrame_[1];
        holdOfNode_.assign(nodeCount(), -1);
        buildBlocks();
        state_ = initialState();
    }

    void CosseratRod::buildRest(const CenterLine &centerLine, bool preformed)
    {
        preformed_ = preformed;
        const int n = static_cast<int>(centerLine.nodes.size()) - 1;
        centerNodes_ = centerLine.nodes;
        const double total = centerLine.length();
        for (int j = 0; j < n; ++j)
        {
            restLength0_.push_back(centerLine.arcLength[j + 1] - centerLine.arcLength[j]);
            midArcLength_.push_back(0.5 * (centerLine.arcLength[j + 1] + centerLine.arcLength[j]) / total);
        }
        for (int i = 0; i <= n; ++i)
            nodeArcLength_.push_back(centerLine.arcLength[i] / total);
        // Rotation-minimising frames: transport the start port frame along the chords.
        portFrame_[0] = rotation::frameFromTangent(centerLine.startTangent);
        Eigen::Vector3d tangent = centerLine.startTangent;
        Eigen::Quaterniond frame = portFrame_[0];
        for (int j = 0; j < n; ++j)
        {
            const Eigen::Vector3d chord = (centerNodes_[j + 1] - centerNodes_[j]).normalized();
            frame = (rotation::transport(tangent, chord) * frame).normalized();
            restFrames_.push_back(frame);
            tangent = chord;
        }
        portFrame_[1] = (rotation::transport(tangent, centerLine.endTangent) * frame).normalized();

        restGamma_.assign(n, Eigen::Vector3d::Zero());
        restOmega_.assign(n + 1, Eigen::Vector3d::Zero());
        if (!preformed)
            return;
        const Eigen::Vector3d ones = Eigen::Vector3d::Ones();
        for (int j = 0; j < n; ++j)
        {
            const EdgeTerm term = edgeTerm(centerNodes_[j], centerNodes_[j + 1], restFrames_[j], restLength0_[j],
                                           Eigen::Vector3d::Zero(), ones);
            restGamma_[j] = term.w;  // K = 1: the strain itself
        }
        for (int i = 1; i < n; ++i)
            restOmega_[i] = bendTerm(restFrames_[i - 1], restFrames_[i], 0.5 * (restLength0_[i - 1] + restLength0_[i]),
                                     Eigen::Vector3d::Zero(), ones).omega;
        restOmegaStart_ = bendTerm(portFrame_[0], restFrames_[0], 0.5 * restLength0_[0], Eigen::Vector3d::Zero(), ones).omega;
        restOmegaEnd_ = bendTerm(restFrames_[n - 1], portFrame_[1], 0.5 * restLength0_[n - 1], Eigen::Vector3d::Zero(), ones).omega;
    }

    void CosseratRod::resolveStiffness()
    {
        const double ei = properties_.bendingStiffness;
        const double ea = properties_.effectiveAxialStiffness();
        const double ga = properties_.effectiveShearStiffness();
        stiffnessGamma_ = Eigen::Vector3d(ga, ga, ea);
        stiffnessOmega_ = Eigen::Vector3d(ei, ei, properties_.effectiveTorsionalStiffness()) / kSquareMetresPerSquareMillimetre;
        radius_ = properties_.radius;
        if (properties_.contactStiffness)
            contactStiffness_ = *properties_.contactStiffness;
        else
        {
            const double length = kMetresPerMillimetre * restLength();
            const double loadPerLength =
                std::max(properties_.massPerLength * kStandardGravity, ei / (length * length * length));
            contactStiffness_ = loadPerLength / (2.5 * std::pow(0.01 * kMetresPerMillimetre * radius_, 1.5));
        }
        contactScale_ = contactStiffness_ * kContactToMillimetre;
    }

    bool CosseratRod::holdsPosition(int node) const
    {
        if (node == 0 && clamped_[0])
            return true;
        if (node == elementCount() && clamped_[1])
            return true;
        return holdOfNode_[node] >= 0;
    }

    bool CosseratRod::holdsAnyPosition() const { return clamped_[0] || clamped_[1] || !holds_.empty(); }

    void CosseratRod::buildBlocks()
    {
        const int n = elementCount();
        blockOfNode_.assign(n + 1, -1);
        blockOfEdge_.assign(n, -1);
        positionSlotOfNode_.assign(n + 1, -1);
        blockKind_.clear();
        blockLength0_.clear();
        positionBlocks_.clear();
        positionNodes_.clear();
        auto dual0 = [&](int node) {
            if (node == 0)
                return 0.5 * restLength0_[0];
            if (node == n)
                return 0.5 * restLength0_[n - 1];
            return 0.5 * (restLength0_[node - 1] + restLength0_[node]);
        };
        for (int node = 0; node <= n; ++node)
        {
            const int hold = holdOfNode_[node];
            if (hold >= 0 && holds_[hold].hold == ClampHold::Pivot)
            {
                blockOfNode_[node] = freeBlockCount();
                blockKind_.push_back(BlockKind::Pivot);
                blockLength0_.push_back(dual0(node));
            }
            else if (!holdsPosition(node))
            {
                blockOfNode_[node] = freeBlockCount();
                positionSlotOfNode_[node] = positionBlockCount();
                positionBlocks_.push_back(freeBlockCount());
                positionNodes_.push_back(node);
                blockKind_.push_back(BlockKind::Position);
                blockLength0_.push_back(dual0(node));
            }
            if (node < n)
            {
                blockOfEdge_[node] = freeBlockCount();
                blockKind_.push_back(BlockKind::Rotation);
                blockLength0_.push_back(restLength0_[node]);
            }
        }
    }

    void CosseratRod::setClamped(End end, bool clamped)
    {
        clamped_[index(end)] = clamped;
        buildBlocks();
        resetHeldNodes(state_);
    }

    void CosseratRod::setTwist(End end, double radians)
    {
        requireFiniteValue(radians, "clamp twist");
        twist_[index(end)] = radians;
    }

    std::vector<double> CosseratRod::designTwists() const
    {
        std::vector<double> twists{twist_[0], twist_[1]};
        for (const NodeClamp &hold : holds_)
            twists.push_back(hold.twist);
        return twists;
    }

    std::vector<std::pair<double, double>> CosseratRod::rotationHolds(const std::vector<double> &values) const
    {
        // (arc length fraction, value) of the ends that are clamped and the Clamp holds, in arc-length order.
        std::vector<std::pair<double, double>> holds;
        if (clamped_[0])
            holds.emplace_back(0.0, values[0]);
        for (int node = 1; node < elementCount(); ++node)
        {
            const int hold = holdOfNode_[node];
            if (hold >= 0 && holds_[hold].hold == ClampHold::Clamp)
                holds.emplace_back(nodeArcLength_[node], values[2 + hold]);
        }
        if (clamped_[1])
            holds.emplace_back(1.0, values[1]);
        return holds;
    }

    double CosseratRod::interpolate(const std::vector<std::pair<double, double>> &holds, double s)
    {
        if (holds.empty())
            return 0.0;
        if (s <= holds.front().first)
            return holds.front().second;
        for (std::size_t k = 1; k < holds.size(); ++k)
            if (s <= holds[k].first)
            {
                const auto &[s0, r0] = holds[k - 1];
                const auto &[s1, r1] = holds[k];
                return r0 + (r1 - r0) * (s - s0) / (s1 - s0);
            }
        return holds.back().second;
    }

    void CosseratRod::predictTwists(RodState &state) const
    {
        // A state made at other twists: turn every edge about its tangent by the change, interpolated
        // linearly in arc length between the rotation holds (uniform torsion), before the solve.
        const std::vector<double> current = designTwists();
        if (state.twists.size() != current.size())
        {
            state.twists = current;
            return;
        }
        std::vector<double> change(current.size());
        bool changed = false;
        for (std::size_t k = 0; k < current.size(); ++k)
        {
            change[k] = current[k] - state.twists[k];
            changed = changed || change[k] != 0.0;
        }
        state.twists = current;
        if (!changed)
            return;
        const std::vector<std::pair<double, double>> holds = rotationHolds(change);
        for (int j = 0; j < elementCount(); ++j)
        {
            const double angle = interpolate(holds, midArcLength_[j]);
            if (angle != 0.0)
                state.rotations[j] = (state.rotations[j] * aboutTangent(angle)).normalized();
        }
    }

    void CosseratRod::setClampPose(End end, const Eigen::Vector3d &position, const Eigen::Quaterniond &frame)
    {
        if (!position.allFinite())
            throw InvalidArgument("clamp position must be finite");
        requireUnitFrame(frame, "clamp");
        clampPosition_[index(end)] = position;
        clampBase_[index(end)] = frame.normalized();
        resetHeldNodes(state_);
    }

    Eigen::Quaterniond CosseratRod::clampFrame(End end) const
    {
        return clampBase_[index(end)] * aboutTangent(twist_[index(end)]);
    }

    int CosseratRod::addNodeClamp(const NodeClamp &hold)
    {
        const int n = elementCount();
        if (hold.node < 1 || hold.node >= n)
            throw InvalidArgument("node hold at node " + std::to_string(hold.node) + ": must be an interior node 1.." +
                                  std::to_string(n - 1));
        if (holdOfNode_[hold.node] >= 0)
            throw InvalidArgument("node " + std::to_string(hold.node) + " is held already");
        if (!hold.position.allFinite())
            throw InvalidArgument("node hold position must be finite");
        requireFiniteValue(hold.twist, "node hold twist");
        requireUnitFrame(hold.frame, "node hold");
        NodeClamp stored = hold;
        stored.frame.normalize();
        if (stored.hold == ClampHold::Pivot)
            stored.twist = 0.0;
        HoldData data;
        const int i = hold.node;
        Eigen::Quaterniond after = restFrames_[i];
        if (after.coeffs().dot(restFrames_[i - 1].coeffs()) < 0.0)
            after.coeffs() = -after.coeffs();
        data.restFrame = restFrames_[i - 1].slerp(0.5, after).normalized();
        if (preformed_)
        {
            const Eigen::Vector3d ones = Eigen::Vector3d::Ones();
            data.restOmegaBefore =
                bendTerm(restFrames_[i - 1], data.restFrame, 0.5 * restLength0_[i - 1], Eigen::Vector3d::Zero(), ones).omega;
            data.restOmegaAfter =
                bendTerm(data.restFrame, restFrames_[i], 0.5 * restLength0_[i], Eigen::Vector3d::Zero(), ones).omega;
        }
        if (stored.hold == ClampHold::Pivot)
        {
            int pivots = 0;
            for (const NodeClamp &other : holds_)
                pivots += other.hold == ClampHold::Pivot ? 1 : 0;
            data.pivot = pivots;
        }
        holds_.push_back(stored);
        holdData_.push_back(data);
        holdOfNode_[i] = static_cast<int>(holds_.size()) - 1;
        // Pivot indices follow the order of the holds.
        buildBlocks();
        state_ = initialState();
        return static_cast<int>(holds_.size()) - 1;
    }

    int CosseratRod::addNodeClamp(int node, const Eigen::Vector3d &position, const Eigen::Vector3d &tangent,
                                  ClampHold hold)
    {
        if (node < 1 || node >= elementCount())
            throw InvalidArgument("node hold at node " + std::to_string(node) + ": must be an interior node 1.." +
                                  std::to_string(elementCount() - 1));
        if (!tangent.allFinite() || !(tangent.norm() > 0.0))
            throw InvalidArgument("node hold tangent must be finite and non-zero");
        Eigen::Quaterniond after = restFrames_[node];
        if (after.coeffs().dot(restFrames_[node - 1].coeffs()) < 0.0)
            after.coeffs() = -after.coeffs();
        const Eigen::Quaterniond rest = restFrames_[node - 1].slerp(0.5, after).normalized();
        NodeClamp clamp;
        clamp.node = node;
        clamp.position = position;
        clamp.frame = (rotation::transport(rest * Eigen::Vector3d::UnitZ(), tangent.normalized()) * rest).normalized();
        clamp.hold = hold;
        return addNodeClamp(clamp);
    }

    void CosseratRod::setNodeClampTwist(int index, double radians)
    {
        if (index < 0 || index >= static_cast<int>(holds_.size()))
            throw InvalidArgument("no node hold " + std::to_string(index));
        if (holds_[index].hold != ClampHold::Clamp)
            throw InvalidArgument("node hold " + std::to_string(index) + " is a pivot: its rotation is free");
        requireFiniteValue(radians, "node hold twist");
        holds_[index].twist = radians;
    }

    void CosseratRod::clearNodeClamps()
    {
        holds_.clear();
        holdData_.clear();
        holdOfNode_.assign(nodeCount(), -1);
        buildBlocks();
        state_ = initialState();
    }

    void CosseratRod::addNodeLoad(const NodeLoad &load)
    {
        if (load.node < 0 || load.node > elementCount())
            throw InvalidArgument("node load at node " + std::to_string(load.node) + ": must be in 0.." +
                                  std::to_string(elementCount()));
        if (!load.force.allFinite() || !load.moment.allFinite())
            throw InvalidArgument("node load at node " + std::to_string(load.node) + " must be finite");
        loads_.push_back(load);
    }

    void CosseratRod::setLengthScale(double lambda)
    {
        if (!std::isfinite(lambda) || lambda < 0.5 || lambda > 2.0)
            throw InvalidArgument("length scale " + formatNumber(lambda) + " must be in [0.5, 2]");
        lengthScale_ = lambda;
    }

    void CosseratRod::setGravity(const Eigen::Vector3d &gravity)
    {
        if (!gravity.allFinite())
            throw InvalidArgument("gravity must be finite");
        gravity_ = gravity;
    }

    double CosseratRod::restLength() const
    {
        double total = 0.0;
        for (double h : restLength0_)
            total += h;
        return lengthScale_ * total;
    }

    double CosseratRod::loadScale() const
    {
        double scale = mass() * gravity_.norm();
        for (const NodeLoad &load : loads_)
            scale += load.force.norm() + load.moment.norm() / restLength();
        return scale;
    }

    double CosseratRod::dualLength(int node) const
    {
        const int n = elementCount();
        if (node == 0)
            return 0.5 * restLength(0);
        if (node == n)
            return 0.5 * restLength(n - 1);
        return 0.5 * (restLength(node - 1) + restLength(node));
    }

    double CosseratRod::blockLength(int freeBlock) const { return lengthScale_ * blockLength0_[freeBlock]; }

    double CosseratRod::nodeWeight(int node, double loadFactor, Eigen::Vector3d &weight) const
    {
        const double mass = properties_.massPerLength * kMetresPerMillimetre * dualLength(node);  // kg
        weight = loadFactor * mass * gravity_;
        return mass;
    }

    void CosseratRod::resetHeldNodes(RodState &state) const
    {
        if (state.positions.empty())
            return;
        if (clamped_[0])
            state.positions.front() = clampPosition_[0];
        if (clamped_[1])
            state.positions.back() = clampPosition_[1];
        for (const NodeClamp &hold : holds_)
            state.positions[hold.node] = hold.position;
    }

    Eigen::Quaterniond CosseratRod::holdFrame(int hold, const RodState &state) const
    {
        const NodeClamp &h = holds_[hold];
        const double angle = h.hold == ClampHold::Pivot ? state.pivotAngles[holdData_[hold].pivot] : h.twist;
        return h.frame * aboutTangent(angle);
    }

    double CosseratRod::holdRoll(int hold) const
    {
        return holds_[hold].twist + rotation::twistAngle(holdData_[hold].restFrame.conjugate() * holds_[hold].frame);
    }

    double CosseratRod::endRoll(End end) const
    {
        const int e = index(end);
        return twist_[e] + rotation::twistAngle(portFrame_[e].conjugate() * clampBase_[e]);
    }

    RodState CosseratRod::initialState() const
    {
        // Roll of the rotation holds along the arc length: piecewise linear between them, constant beyond.
        std::vector<double> roll{endRoll(End::Start), endRoll(End::Goal)};
        for (std::size_t k = 0; k < holds_.size(); ++k)
            roll.push_back(holds_[k].hold == ClampHold::Clamp ? holdRoll(static_cast<int>(k)) : 0.0);
        const std::vector<std::pair<double, double>> rolls = rotationHolds(roll);
        auto rollAt = [&](double s) { return interpolate(rolls, s); };
        RodState state;
        state.lengthScale = lengthScale_;
        state.twists = designTwists();
        state.positions = centerNodes_;
        resetHeldNodes(state);
        for (int j = 0; j < elementCount(); ++j)
            state.rotations.push_back(restFrames_[j] * aboutTangent(rollAt(midArcLength_[j])));
        for (std::size_t k = 0; k < holds_.size(); ++k)
            if (holds_[k].hold == ClampHold::Pivot)
                state.pivotAngles.push_back(rollAt(nodeArcLength_[holds_[k].node]) -
                                            rotation::twistAngle(holdData_[k].restFrame.conjugate() * holds_[k].frame));
        return state;
    }

    void CosseratRod::setState(RodState state)
    {
        if (static_cast<int>(state.positions.size()) != nodeCount() ||
            static_cast<int>(state.rotations.size()) != elementCount() ||
            state.pivotAngles.size() != state_.pivotAngles.size())
            throw InvalidArgument("rod state with " + std::to_string(state.positions.size()) + " nodes, " +
                                  std::to_string(state.rotations.size()) + " edges and " +
                                  std::to_string(state.pivotAngles.size()) + " pivot angles, expected " +
                                  std::to_string(nodeCount()) + ", " + std::to_string(elementCount()) + " and " +
                                  std::to_string(state_.pivotAngles.size()));
        for (std::size_t i = 0; i < state.positions.size(); ++i)
            if (!state.positions[i].allFinite())
                throw InvalidArgument("rod state position " + std::to_string(i) + " is not finite");
        for (std::size_t j = 0; j < state.rotations.size(); ++j)
        {
            const double norm = state.rotations[j].norm();
            if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6)
                throw InvalidArgument("rod state quaternion " + std::to_string(j) + " has norm " + formatNumber(norm));
            state.rotations[j].normalize();
        }
        for (double angle : state.pivotAngles)
            requireFiniteValue(angle, "rod state pivot angle");
        if (!std::isfinite(state.lengthScale) || !(state.lengthScale > 0.0))
            throw InvalidArgument("rod state length scale " + formatNumber(state.lengthScale) + " must be finite and > 0");
        resetHeldNodes(state);
        state_ = std::move(state);
    }

    int CosseratRod::nodeSlot(int node, bool positionsOnly) const
    {
        if (positionsOnly)
            return positionSlotOfNode_[node];
        return positionSlotOfNode_[node] >= 0 ? blockOfNode_[node] : -1;
    }

    double CosseratRod::addEdge(const RodState &state, int edge, Eigen::VectorXd *gradient, BandedHessian *hessian,
                                bool positionsOnly) const
    {
        const double h = restLength(edge);
        const EdgeTerm term = edgeTerm(state.positions[edge], state.positions[edge + 1], state.rotations[edge], h,
                                       restGamma_[edge], stiffnessGamma_);
        if (!gradient && !hessian)
            return term.energy;
        const int a = nodeSlot(edge, positionsOnly);
        const int b = nodeSlot(edge + 1, positionsOnly);
        const int r = positionsOnly ? -1 : blockOfEdge_[edge];
        const Eigen::Vector3d force = term.rotation * term.w;
        addTo(gradient, a, -force);
        addTo(gradient, b, force);
        addTo(gradient, r, h * term.w.cross(term.u));
        if (!hessian)
            return term.energy;
        const Eigen::Matrix3d &rot = term.rotation;
        const Eigen::Matrix3d k = stiffnessGamma_.asDiagonal();
        const Eigen::Matrix3d hpp = rot * k * rot.transpose() / h;
        addTo(hessian, a, a, hpp);
        addTo(hessian, b, b, hpp);
        addTo(hessian, b, a, -hpp);
        if (r < 0)
            return term.energy;
        const Eigen::Matrix3d ux = skew(term.u);
        const Eigen::Matrix3d hbr = rot * (k * ux - skew(term.w));
        const Eigen::Matrix3d hrr = h * (ux.transpose() * k * ux + 0.5 * (term.u * term.w.transpose() + term.w * term.u.transpose()) -
                                         term.u.dot(term.w) * Eigen::Matrix3d::Identity());
        addTo(hessian, r, r, hrr);
        addTo(hessian, b, r, hbr);
        addTo(hessian, a, r, -hbr);
        return term.energy;
    }

    double CosseratRod::addBend(const Eigen::Quaterniond &pa, const Eigen::Quaterniond &pb, double dual,
                                const Eigen::Vector3d &restOmega, int blockA, int blockB, Eigen::VectorXd *gradient,
                                BandedHessian *hessian) const
    {
        const BendTerm term = bendTerm(pa, pb, dual, restOmega, stiffnessOmega_);
        addTo(gradient, blockA, term.aA.transpose() * term.z);
        addTo(gradient, blockB, term.aB.transpose() * term.z);
        if (!hessian)
            return term.energy;
        const Eigen::Matrix3d k = stiffnessOmega_.asDiagonal();
        const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
        const double zv = term.z.dot(term.v);
        const Eigen::Matrix3d haa = term.aA.transpose() * k * term.aA / dual - 0.5 * zv * identity;
        const Eigen::Matrix3d hbb = term.aB.transpose() * k * term.aB / dual - 0.5 * zv * identity;
        const Eigen::Matrix3d hab = term.aA.transpose() * k * term.aB / dual +
                                    0.5 * (term.v * term.z.transpose() + term.z * term.v.transpose() +
                                           term.w * skew(term.z) - zv * identity);
        addTo(hessian, blockA, blockA, haa);
        addTo(hessian, blockB, blockB, hbb);
        addTo(hessian, blockA, blockB, hab);
        return term.energy;
    }

    double CosseratRod::addBends(const RodState &state, Eigen::VectorXd *gradient, BandedHessian *hessian) const
    {
        const int n = elementCount();
        double energy = 0.0;
        for (int i = 1; i < n; ++i)
        {
            const int hold = holdOfNode_[i];
            if (hold < 0)
            {
                energy += addBend(state.rotations[i - 1], state.rotations[i], dualLength(i), restOmega_[i],
                                  blockOfEdge_[i - 1], blockOfEdge_[i], gradient, hessian);
                continue;
            }
            const Eigen::Quaterniond frame = holdFrame(hold, state);
            const int pivot = blockOfNode_[i];  // the pivot block, or −1 for a clamp
            energy += addBend(state.rotations[i - 1], frame, 0.5 * restLength(i - 1), holdData_[hold].restOmegaBefore,
                              blockOfEdge_[i - 1], pivot, gradient, hessian);
            energy += addBend(frame, state.rotations[i], 0.5 * restLength(i), holdData_[hold].restOmegaAfter, pivot,
                              blockOfEdge_[i], gradient, hessian);
        }
        if (clamped_[0])
            energy += addBend(clampFrame(End::Start), state.rotations[0], 0.5 * restLength(0), restOmegaStart_, -1,
                              blockOfEdge_[0], gradient, hessian);
        if (clamped_[1])
            energy += addBend(state.rotations[n - 1], clampFrame(End::Goal), 0.5 * restLength(n - 1), restOmegaEnd_,
                              blockOfEdge_[n - 1], -1, gradient, hessian);
        return energy;
    }

    double CosseratRod::addGravityAndForces(const RodState &state, double loadFactor, Eigen::VectorXd *gradient,
                                            bool positionsOnly, double &forceEnergy) const
    {
        double energy = 0.0;
        for (int i = 0; i < nodeCount(); ++i)
        {
            Eigen::Vector3d weight;
            nodeWeight(i, loadFactor, weight);
            energy -= weight.dot(state.positions[i]);
            addTo(gradient, nodeSlot(i, positionsOnly), -weight);
        }
        for (const NodeLoad &load : loads_)
        {
            const Eigen::Vector3d force = loadFactor * load.force;
            forceEnergy -= force.dot(state.positions[load.node]);
            addTo(gradient, nodeSlot(load.node, positionsOnly), -force);
        }
        return energy;
    }

    double CosseratRod::addMoments(const RodState &state, double loadFactor, Eigen::VectorXd *gradient,
                                   BandedHessian *hessian) const
    {
        const int n = elementCount();
        double energy = 0.0;
        auto addOnEdge = [&](int edge, const Eigen::Vector3d &moment) {
            const Eigen::Quaterniond &p = state.rotations[edge];
            const Eigen::Quaterniond &reference = restFrames_[edge];
            Eigen::Vector3d psi;
            if (!rotationFrom(p, reference, psi))
            {
                energy = std::numeric_limits<double>::infinity();  // beyond the half turn the load is not defined
                return;
            }
            energy -= moment.dot(psi);
            const int block = blockOfEdge_[edge];
            const Eigen::Vector3d g = momentGradient(p, reference, moment);
            addTo(gradient, block, g);
            if (!hessian)
                return;
            // Chart Hessian ∂²/∂δ² V(p ⊗ exp(δ)) = ∂G/∂δ − ½[G]× (G the body gradient, differentiated
            // centrally); the skew term drops out of the symmetric part that is stored.
            Eigen::Matrix3d dg;
            for (int k = 0; k < 3; ++k)
            {
                const Eigen::Vector3d step = kMomentDifferenceStep * Eigen::Vector3d::Unit(k);
                const Eigen::Vector3d plus = momentGradient(p * rotation::exp(step), reference, moment);
                const Eigen::Vector3d minus = momentGradient(p * rotation::exp(-step), reference, moment);
                dg.col(k) = (plus - minus) / (2.0 * kMomentDifferenceStep);
            }
            addTo(hessian, block, block, 0.5 * (dg + dg.transpose()));
        };
        for (const NodeLoad &load : loads_)
        {
            if (load.moment.squaredNorm() == 0.0)
                continue;
            const Eigen::Vector3d moment = loadFactor * load.moment;
            if (load.node == 0)
                addOnEdge(0, moment);
            else if (load.node == n)
                addOnEdge(n - 1, moment);
            else
            {
                addOnEdge(load.node - 1, 0.5 * moment);
                addOnEdge(load.node, 0.5 * moment);
            }
        }
        return energy;
    }

    void CosseratRod::setContactField(const ContactField *field)
    {
        contactField_ = field;
        queriedPosition_.assign(nodeCount(), Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
        queried_.assign(nodeCount(), {});
    }

    const std::vector<ContactQuery> &CosseratRod::contactsAt(int node, const Eigen::Vector3d &position) const
    {
        if (!(queriedPosition_[node] == position))
        {
            contactField_->queryAll(position, radius_, queried_[node]);
            queriedPosition_[node] = position;
        }
        return queried_[node];
    }

    double CosseratRod::addContact(const RodState &state, Eigen::VectorXd *gradient, BandedHessian *hessian,
                                   bool positionsOnly) const
    {
        if (!contactField_)
            return 0.0;
        const auto begin = std::chrono::steady_clock::now();
        double energy = 0.0;
        for (int i = 0; i < nodeCount(); ++i)
            for (const ContactQuery &contact : contactsAt(i, state.positions[i]))
            {
                // Every obstacle the node reaches adds its own Hertz penalty.
                const double depth = std::isfinite(contact.distance) ? radius_ - contact.distance : 0.0;
                if (depth <= 0.0)
                    continue;
                const double scale = dualLength(i) * contactScale_;
                const double root = std::sqrt(depth);
                energy += scale * depth * depth * root;
                const int block = nodeSlot(i, positionsOnly);
                addTo(gradient, block, -2.5 * scale * depth * root * contact.normal);
                addTo(hessian, block, block, 3.75 * scale * root * contact.normal * contact.normal.transpose());
            }
        contactSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        return energy;
    }

    double CosseratRod::evaluate(const RodState &state, double loadFactor, Eigen::VectorXd *gradient,
                                 BandedHessian *hessian, EnergyParts *parts) const
    {
        if (gradient)
            gradient->setZero(dofCount());
        if (hessian)
        {
            if (hessian->size() != dofCount() || hessian->bandwidth() != 8)
                *hessian = BandedHessian(freeBlockCount());
            hessian->setZero();
        }
        EnergyParts energy;
        for (int j = 0; j < elementCount(); ++j)
            energy.stretchShear += addEdge(state, j, gradient, hessian, false);
        energy.bendTwist = addBends(state, gradient, hessian);
        energy.gravity = addGravityAndForces(state, loadFactor, gradient, false, energy.loads);
        energy.loads += addMoments(state, loadFactor, gradient, hessian);
        energy.contact = addContact(state, gradient, hessian, false);
        // A pivot turns about its tangent only: its other two components are inert.
        for (int block = 0; block < freeBlockCount(); ++block)
        {
            if (blockKind_[block] != BlockKind::Pivot)
                continue;
            if (gradient)
                gradient->segment<2>(3 * block).setZero();
            if (hessian)
            {
                const double inert = stiffnessOmega_[2] / blockLength(block);
                hessian->isolate(3 * block, inert);
                hessian->isolate(3 * block + 1, inert);
            }
        }
        if (parts)
            *parts = energy;
        return energy.total();
    }

    double CosseratRod::energy(const RodState &state, double loadFactor, EnergyParts *parts) const
    {
        return evaluate(state, loadFactor, nullptr, nullptr, parts);
    }

    double CosseratRod::assemble(const RodState &state, double loadFactor, Eigen::VectorXd &gradient,
                                 BandedHessian *hessian, EnergyParts *parts) const
    {
        return evaluate(state, loadFactor, &gradient, hessian, parts);
    }

    double CosseratRod::assemblePositions(const RodState &state, double loadFactor, Eigen::VectorXd &gradient,
                                          BandedHessian *hessian) const
    {
        const int blocks = positionBlockCount();
        gradient.setZero(3 * blocks);
        if (hessian)
        {
            if (hessian->size() != 3 * blocks || hessian->bandwidth() != 5)
                *hessian = BandedHessian(std::max(1, blocks), 1);
            hessian->setZero();
        }
        double energy = 0.0;
        for (int j = 0; j < elementCount(); ++j)
            energy += addEdge(state, j, &gradient, hessian, true);
        double forceEnergy = 0.0;
        energy += addGravityAndForces(state, loadFactor, &gradient, true, forceEnergy);
        energy += forceEnergy;
        energy += addContact(state, &gradient, hessian, true);
        return energy;
    }

    double CosseratRod::rotationEnergy(const RodState &state, double loadFactor) const
    {
        return addBends(state, nullptr, nullptr) + addMoments(state, loadFactor, nullptr, nullptr);
    }

    RodState CosseratRod::retract(const RodState &state, const Eigen::VectorXd &step) const
    {
        RodState moved = state;
        for (int i = 0; i < nodeCount(); ++i)
        {
            const int block = nodeSlot(i, false);
            if (block >= 0)
                moved.positions[i] += step.segment<3>(3 * block);
        }
        for (int j = 0; j < elementCount(); ++j)
        {
            Eigen::Quaterniond &p = moved.rotations[j];
            p = (p * rotation::exp(step.segment<3>(3 * blockOfEdge_[j]))).normalized();
            if (j > 0 && p.coeffs().dot(moved.rotations[j - 1].coeffs()) < 0.0)
                p.coeffs() = -p.coeffs();
        }
        for (std::size_t k = 0; k < holds_.size(); ++k)
            if (holds_[k].hold == ClampHold::Pivot)
                moved.pivotAngles[holdData_[k].pivot] += step[3 * blockOfNode_[holds_[k].node] + 2];
        return moved;
    }

    RodState CosseratRod::update(const RodState &state, const Eigen::VectorXd &step) const
    {
        const int n = elementCount();
        auto nodeStep = [&](int node) -> Eigen::Vector3d {
            const int block = nodeSlot(node, false);
            return block >= 0 ? Eigen::Vector3d(step.segment<3>(3 * block)) : Eigen::Vector3d::Zero();
        };
        RodState moved = state;
        predictTwists(moved);
        moved.lengthScale = lengthScale_;
        const double stretch = lengthScale_ / state.lengthScale;  // a state made for another λ keeps its strains
        std::vector<Eigen::Vector3d> chords(n);
        for (int j = 0; j < n; ++j)
        {
            const Eigen::Vector3d theta = step.segment<3>(3 * blockOfEdge_[j]);
            Eigen::Quaterniond &p = moved.rotations[j];
            const Eigen::Vector3d omega = p * theta;  // world-frame rotation vector
            p = (p * rotation::exp(theta)).normalized();
            if (j > 0 && p.coeffs().dot(moved.rotations[j - 1].coeffs()) < 0.0)
                p.coeffs() = -p.coeffs();
            const Eigen::Vector3d chord = stretch * (state.positions[j + 1] - state.positions[j]);
            const Eigen::Vector3d chordStep = nodeStep(j + 1) - nodeStep(j);
            chords[j] = rotation::exp(omega) * chord + (chordStep - omega.cross(chord));
        }
        for (std::size_t k = 0; k < holds_.size(); ++k)
            if (holds_[k].hold == ClampHold::Pivot)
                moved.pivotAngles[holdData_[k].pivot] += step[3 * blockOfNode_[holds_[k].node] + 2];
        integrateAndClose(moved, chords, state.positions[0] + nodeStep(0));
        return moved;
    }

    void CosseratRod::integrateAndClose(RodState &state, std::vector<Eigen::Vector3d> &chords,
                                        const Eigen::Vector3d &freeStart) const
    {
        const int n = elementCount();
        std::vector<int> held;
        for (int node = 0; node <= n; ++node)
            if (holdsPosition(node))
                held.push_back(node);
        resetHeldNodes(state);
        if (held.empty())
        {
            state.positions[0] = freeStart;
            for (int j = 0; j < n; ++j)
                state.positions[j + 1] = state.positions[j] + chords[j];
            return;
        }
        for (int j = held.front() - 1; j >= 0; --j)
            state.positions[j] = state.positions[j + 1] - chords[j];
        for (std::size_t k = 1; k < held.size(); ++k)
            closeSpan(state, chords, held[k - 1], held[k]);
        for (int j = held.back(); j < n; ++j)
            state.positions[j + 1] = state.positions[j] + chords[j];
        for (int j = 1; j < n; ++j)
            if (state.rotations[j].coeffs().dot(state.rotations[j - 1].coeffs()) < 0.0)
                state.rotations[j].coeffs() = -state.rotations[j].coeffs();
    }

    void CosseratRod::closeSpan(RodState &state, std::vector<Eigen::Vector3d> &chords, int first, int last) const
    {
        double span = 0.0;
        for (int j = first; j < last; ++j)
            span += restLength(j);
        auto gapOf = [&]() {
            Eigen::Vector3d end = state.positions[first];
            for (int j = first; j < last; ++j)
                end += chords[j];
            return Eigen::Vector3d(end - state.positions[last]);
        };
        Eigen::Vector3d gap = gapOf();
        // Turn the edges, ω_j = μ × t_j: Σ ω_j × c_j = −A μ with A = Σ |c_j| (I − t_j t_jᵀ); solve A μ = gap.
        for (int iteration = 0; iteration < kCloseIterations && gap.norm() > kCloseTolerance * span; ++iteration)
        {
            Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
            for (int j = first; j < last; ++j)
            {
                const double length = chords[j].norm();
                const Eigen::Vector3d t = chords[j] / length;
                a += length * (Eigen::Matrix3d::Identity() - t * t.transpose());
            }
            a += kCloseRegularisation * a.trace() / 3.0 * Eigen::Matrix3d::Identity();
            Eigen::Vector3d mu = a.ldlt().solve(gap);
            double largest = 0.0;
            for (int j = first; j < last; ++j)
                largest = std::max(largest, mu.cross(chords[j].normalized()).norm());
            if (!std::isfinite(largest))
                break;
            if (largest > kMaxCloseTurn)
                mu *= kMaxCloseTurn / largest;
            for (int j = first; j < last; ++j)
            {
                const Eigen::Quaterniond turn = rotation::exp(mu.cross(chords[j].normalized()));
                state.rotations[j] = (turn * state.rotations[j]).normalized();
                chords[j] = turn * chords[j];
            }
            gap = gapOf();
        }
        // What turning could not close is spread over the span's nodes (stretch).
        for (int j = first; j < last; ++j)
        {
            if (j + 1 < last)
                state.positions[j + 1] = state.positions[j] + chords[j] - (restLength(j) / span) * gap;
        }
    }

    double CosseratRod::roundoffForce(const RodState &state) const
    {
        double largest = 0.0;
        for (const Eigen::Vector3d &p : state.positions)
            largest = std::max(largest, p.lpNorm<Eigen::Infinity>());
        const double shortest = lengthScale_ * *std::min_element(restLength0_.begin(), restLength0_.end());
        return std::numeric_limits<double>::epsilon() * stiffnessGamma_.maxCoeff() * (2.0 + 2.0 * largest / shortest);
    }

    RodResults CosseratRod::results(double loadFactor) const
    {
        const RodState &state = state_;
        const int n = elementCount();
        RodResults results;
        evaluate(state, loadFactor, nullptr, nullptr, &results.energy);
        results.contactEnergy = results.energy.contact;
        results.nodes.resize(nodeCount());
        results.minClearance = std::numeric_limits<double>::infinity();
        results.minBendRadius = std::numeric_limits<double>::infinity();
        std::vector<Eigen::Vector3d> external(nodeCount(), Eigen::Vector3d::Zero());  // weight + contact + node forces
        for (const NodeLoad &load : loads_)
        {
            const Eigen::Vector3d force = loadFactor * load.force;
            external[load.node] += force;
            results.appliedForce += force;
            results.appliedMoment += state.positions[load.node].cross(force);
        }
        auto appliedEdgeMoment = [&](int edge, const Eigen::Vector3d &moment) {
            Eigen::Vector3d psi;
            rotationFrom(state.rotations[edge], restFrames_[edge], psi);
            results.appliedMoment += rotation::leftJacobianInverse(psi).transpose() * moment;
        };
        for (const NodeLoad &load : loads_)
        {
            const Eigen::Vector3d moment = loadFactor * load.moment;
            if (load.node == 0)
                appliedEdgeMoment(0, moment);
            else if (load.node == n)
                appliedEdgeMoment(n - 1, moment);
            else
            {
                appliedEdgeMoment(load.node - 1, 0.5 * moment);
                appliedEdgeMoment(load.node, 0.5 * moment);
            }
        }
        for (int i = 0; i <= n; ++i)
        {
            NodeResult &node = results.nodes[i];
            node.position = state.positions[i];
            Eigen::Vector3d omega = Eigen::Vector3d::Zero();
            Eigen::Quaterniond frame;
            const int hold = i > 0 && i < n ? holdOfNode_[i] : -1;
            if (hold >= 0)
            {
                frame = holdFrame(hold, state);
                const Eigen::Vector3d before = bendTerm(state.rotations[i - 1], frame, 0.5 * restLength(i - 1),
                                                        holdData_[hold].restOmegaBefore, stiffnessOmega_).omega;
                const Eigen::Vector3d after = bendTerm(frame, state.rotations[i], 0.5 * restLength(i),
                                                       holdData_[hold].restOmegaAfter, stiffnessOmega_).omega;
                omega = before.head<2>().norm() > after.head<2>().norm() ? before : after;
            }
            else if (i > 0 && i < n)
            {
                Eigen::Quaterniond next = state.rotations[i];
                if (next.coeffs().dot(state.rotations[i - 1].coeffs()) < 0.0)
                    next.coeffs() = -next.coeffs();
                frame = state.rotations[i - 1].slerp(0.5, next);
                omega = bendTerm(state.rotations[i - 1], state.rotations[i], dualLength(i), restOmega_[i], stiffnessOmega_).omega;
            }
            else if (i == 0)
            {
                frame = clamped_[0] ? clampFrame(End::Start) : state.rotations[0];
                if (clamped_[0])
                    omega = bendTerm(clampFrame(End::Start), state.rotations[0], 0.5 * restLength(0), restOmegaStart_, stiffnessOmega_).omega;
            }
            else
            {
                frame = clamped_[1] ? clampFrame(End::Goal) : state.rotations[n - 1];
                if (clamped_[1])
                    omega = bendTerm(state.rotations[n - 1], clampFrame(End::Goal), 0.5 * restLength(n - 1), restOmegaEnd_, stiffnessOmega_).omega;
            }
            node.frame = frame.normalized().toRotationMatrix();
            node.curvature = std::hypot(omega.x(), omega.y());
            node.bendRadius = node.curvature > 0.0 ? 1.0 / node.curvature : std::numeric_limits<double>::infinity();
            Eigen::Vector3d weight;
            nodeWeight(i, loadFactor, weight);
            results.weight += weight;
            external[i] += weight;
            node.clearance = std::numeric_limits<double>::infinity();
            if (contactField_)
            {
                const std::vector<ContactQuery> &contacts = contactsAt(i, state.positions[i]);
                node.clearance = contacts.front().distance - radius_;
                for (const ContactQuery &contact : contacts)
                {
                    const double depth = std::isfinite(contact.distance) ? radius_ - contact.distance : 0.0;
                    if (depth > 0.0)
                        node.contactForce +=
                            2.5 * dualLength(i) * contactScale_ * depth * std::sqrt(depth) * contact.normal;
                }
                external[i] += node.contactForce;
                results.totalContactForce += node.contactForce;
            }
            results.minClearance = std::min(results.minClearance, node.clearance);
            results.minBendRadius = std::min(results.minBendRadius, node.bendRadius);
        }
        // A hold's force is ∂W_elastic/∂φ minus the external load at its node; its moment ∂W/∂θ of its frame.
        auto elasticForce = [&](int node) {
            Eigen::Vector3d force = Eigen::Vector3d::Zero();
            if (node > 0)
            {
                const EdgeTerm edge = edgeTerm(state.positions[node - 1], state.positions[node], state.rotations[node - 1],
                                               restLength(node - 1), restGamma_[node - 1], stiffnessGamma_);
                force += edge.rotation * edge.w;
            }
            if (node < n)
            {
                const EdgeTerm edge = edgeTerm(state.positions[node], state.positions[node + 1], state.rotations[node],
                                               restLength(node), restGamma_[node], stiffnessGamma_);
                force -= edge.rotation * edge.w;
            }
            return force;
        };
        if (clamped_[0])
        {
            results.start.force = elasticForce(0) - external[0];
            const Eigen::Quaterniond clamp = clampFrame(End::Start);
            const BendTerm bend = bendTerm(clamp, state.rotations[0], 0.5 * restLength(0), restOmegaStart_, stiffnessOmega_);
            results.start.moment = clamp.toRotationMatrix() * (bend.aA.transpose() * bend.z);
        }
        if (clamped_[1])
        {
            results.end.force = elasticForce(n) - external[n];
            const Eigen::Quaterniond clamp = clampFrame(End::Goal);
            const BendTerm bend = bendTerm(state.rotations[n - 1], clamp, 0.5 * restLength(n - 1), restOmegaEnd_, stiffnessOmega_);
            results.end.moment = clamp.toRotationMatrix() * (bend.aB.transpose() * bend.z);
        }
        for (std::size_t k = 0; k < holds_.size(); ++k)
        {
            const int i = holds_[k].node;
            ClampReaction reaction;
            reaction.force = elasticForce(i) - external[i];
            const Eigen::Quaterniond frame = holdFrame(static_cast<int>(k), state);
            const BendTerm before = bendTerm(state.rotations[i - 1], frame, 0.5 * restLength(i - 1),
                                             holdData_[k].restOmegaBefore, stiffnessOmega_);
            const BendTerm after =
                bendTerm(frame, state.rotations[i], 0.5 * restLength(i), holdData_[k].restOmegaAfter, stiffnessOmega_);
            reaction.moment = frame.toRotationMatrix() * (before.aB.transpose() * before.z + after.aA.transpose() * after.z);
            results.nodeClamps.push_back(reaction);
        }
        return results;
    }
}  // namespace flexroute
