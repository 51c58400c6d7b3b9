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
        constexpr double kMillimetre = 1.0e-3;  // m per mm
        constexpr double kStandardGravity = 9.81;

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
    }  // namespace

    CosseratRod::CosseratRod(const CenterLine &centerLine, const RodProperties &properties, bool preformed)
      : properties_(properties)
    {
        centerLine.validate();
        properties_.validate();
        buildRest(centerLine, preformed);
        resolveStiffness();
        state_ = initialState();
    }

    void CosseratRod::buildRest(const CenterLine &centerLine, bool preformed)
    {
        const int n = static_cast<int>(centerLine.nodes.size()) - 1;
        for (const Eigen::Vector3d &node : centerLine.nodes)
            centerNodes_.push_back(kMillimetre * node);
        const double total = centerLine.length();
        for (int j = 0; j < n; ++j)
        {
            restLength0_.push_back(kMillimetre * (centerLine.arcLength[j + 1] - centerLine.arcLength[j]));
            midArcLength_.push_back(0.5 * (centerLine.arcLength[j + 1] + centerLine.arcLength[j]) / total);
        }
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
        const double shortest = *std::min_element(restLength0_.begin(), restLength0_.end());
        const double cap = properties_.axialCapFactor * ei / (shortest * shortest);
        const double ea = properties_.axialStiffness ? std::min(*properties_.axialStiffness, cap) : cap;
        const double ga = properties_.shearStiffness ? std::min(*properties_.shearStiffness, cap) : cap;
        stiffnessGamma_ = Eigen::Vector3d(ga, ga, ea);
        stiffnessOmega_ = Eigen::Vector3d(ei, ei, properties_.effectiveTorsionalStiffness());
        radius_ = properties_.radius;
        if (properties_.contactStiffness)
            contactStiffness_ = *properties_.contactStiffness;
        else
        {
            const double length = restLength();
            const double loadPerLength =
                std::max(properties_.massPerLength * kStandardGravity, ei / (length * length * length));
            contactStiffness_ = loadPerLength / (2.5 * std::pow(0.01 * radius_, 1.5));
        }
    }

    void CosseratRod::setClamped(End end, bool clamped)
    {
        clamped_[index(end)] = clamped;
        clampNodes(state_);
    }

    void CosseratRod::setTwist(End end, double radians)
    {
        requireFiniteValue(radians, "clamp twist");
        const double change = radians - twist_[index(end)];
        twist_[index(end)] = radians;
        if (!clamped_[index(end)] || change == 0.0 || state_.rotations.empty())
            return;
        // Predictor for the next warm start: spread the change linearly from the other end
        // (uniform torsion), each edge turning about its own tangent.
        const bool otherClamped = clamped_[1 - index(end)];
        for (int j = 0; j < elementCount(); ++j)
        {
            const double share = !otherClamped ? 1.0 : (end == End::Goal ? midArcLength_[j] : 1.0 - midArcLength_[j]);
            state_.rotations[j] = (state_.rotations[j] *
                                   Eigen::Quaterniond(Eigen::AngleAxisd(share * change, Eigen::Vector3d::UnitZ())))
                                      .normalized();
        }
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

    double CosseratRod::dualLength(int node) const
    {
        const int n = elementCount();
        if (node == 0)
            return 0.5 * restLength(0);
        if (node == n)
            return 0.5 * restLength(n - 1);
        return 0.5 * (restLength(node - 1) + restLength(node));
    }

    Eigen::Quaterniond CosseratRod::clampFrame(End end) const
    {
        const double angle = twist_[index(end)];
        return portFrame_[index(end)] * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
    }

    void CosseratRod::clampNodes(RodState &state) const
    {
        if (state.positions.empty())
            return;
        if (clamped_[0])
            state.positions.front() = centerNodes_.front();
        if (clamped_[1])
            state.positions.back() = centerNodes_.back();
    }

    RodState CosseratRod::initialState() const
    {
        double startTwist = clamped_[0] ? twist_[0] : (clamped_[1] ? twist_[1] : 0.0);
        double endTwist = clamped_[1] ? twist_[1] : startTwist;
        RodState state;
        state.positions = centerNodes_;
        for (int j = 0; j < elementCount(); ++j)
        {
            const double angle = startTwist + (endTwist - startTwist) * midArcLength_[j];
            state.rotations.push_back(restFrames_[j] * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())));
        }
        return state;
    }

    void CosseratRod::setState(RodState state)
    {
        if (static_cast<int>(state.positions.size()) != nodeCount() ||
            static_cast<int>(state.rotations.size()) != elementCount())
            throw InvalidArgument("rod state with " + std::to_string(state.positions.size()) + " nodes and " +
                                  std::to_string(state.rotations.size()) + " edges, expected " +
                                  std::to_string(nodeCount()) + " and " + std::to_string(elementCount()));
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
        clampNodes(state);
        state_ = std::move(state);
    }

    int CosseratRod::freeBlockCount() const
    {
        return 2 * elementCount() + 1 - (clamped_[0] ? 1 : 0) - (clamped_[1] ? 1 : 0);
    }

    int CosseratRod::freeBlockOfNode(int node) const
    {
        if ((node == 0 && clamped_[0]) || (node == elementCount() && clamped_[1]))
            return -1;
        return 2 * node - (clamped_[0] ? 1 : 0);
    }

    int CosseratRod::freeBlockOfEdge(int edge) const { return 2 * edge + 1 - (clamped_[0] ? 1 : 0); }

    bool CosseratRod::isRotationBlock(int freeBlock) const
    {
        const int full = freeBlock + (clamped_[0] ? 1 : 0);
        return full % 2 == 1;
    }

    double CosseratRod::blockLength(int freeBlock) const
    {
        const int full = freeBlock + (clamped_[0] ? 1 : 0);
        return full % 2 == 1 ? restLength(full / 2) : dualLength(full / 2);
    }

    double CosseratRod::addEdge(const RodState &state, int edge, Eigen::VectorXd *gradient, BandedHessian *hessian) const
    {
        const double h = restLength(edge);
        const EdgeTerm term = edgeTerm(state.positions[edge], state.positions[edge + 1], state.rotations[edge], h,
                                       restGamma_[edge], stiffnessGamma_);
        if (!gradient && !hessian)
            return term.energy;
        const int a = freeBlockOfNode(edge);
        const int b = freeBlockOfNode(edge + 1);
        const int r = freeBlockOfEdge(edge);
        const Eigen::Vector3d force = term.rotation * term.w;
        addTo(gradient, a, -force);
        addTo(gradient, b, force);
        addTo(gradient, r, h * term.w.cross(term.u));
        if (!hessian)
            return term.energy;
        const Eigen::Matrix3d &rot = term.rotation;
        const Eigen::Matrix3d k = stiffnessGamma_.asDiagonal();
        const Eigen::Matrix3d ux = skew(term.u);
        const Eigen::Matrix3d hpp = rot * k * rot.transpose() / h;
        const Eigen::Matrix3d hbr = rot * (k * ux - skew(term.w));
        const Eigen::Matrix3d hrr = h * (ux.transpose() * k * ux + 0.5 * (term.u * term.w.transpose() + term.w * term.u.transpose()) -
                                         term.u.dot(term.w) * Eigen::Matrix3d::Identity());
        addTo(hessian, a, a, hpp);
        addTo(hessian, b, b, hpp);
        addTo(hessian, b, a, -hpp);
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
            energy += addBend(state.rotations[i - 1], state.rotations[i], dualLength(i), restOmega_[i], freeBlockOfEdge(i - 1),
                              freeBlockOfEdge(i), gradient, hessian);
        if (clamped_[0])
            energy += addBend(clampFrame(End::Start), state.rotations[0], 0.5 * restLength(0), restOmegaStart_, -1,
                              freeBlockOfEdge(0), gradient, hessian);
        if (clamped_[1])
            energy += addBend(state.rotations[n - 1], clampFrame(End::Goal), 0.5 * restLength(n - 1), restOmegaEnd_,
                              freeBlockOfEdge(n - 1), -1, gradient, hessian);
        return energy;
    }

    double CosseratRod::addGravity(const RodState &state, double loadFactor, Eigen::VectorXd *gradient) const
    {
        double energy = 0.0;
        for (int i = 0; i < nodeCount(); ++i)
        {
            const Eigen::Vector3d weight = loadFactor * nodeMass(i) * gravity_;
            energy -= weight.dot(state.positions[i]);
            addTo(gradient, freeBlockOfNode(i), -weight);
        }
        return energy;
    }

    double CosseratRod::penetration(const Eigen::Vector3d &position, Eigen::Vector3d &normal, double &clearance) const
    {
        const ContactQuery query = contactField_->query(position / kMillimetre);
        normal = query.normal;
        clearance = query.distance - radius_ / kMillimetre;
        if (!std::isfinite(query.distance))
            return 0.0;
        return std::max(0.0, radius_ - kMillimetre * query.distance);
    }

    double CosseratRod::addContact(const RodState &state, Eigen::VectorXd *gradient, BandedHessian *hessian) const
    {
        if (!contactField_)
            return 0.0;
        const auto begin = std::chrono::steady_clock::now();
        double energy = 0.0;
        for (int i = 0; i < nodeCount(); ++i)
        {
            Eigen::Vector3d normal;
            double clearance = 0.0;
            const double depth = penetration(state.positions[i], normal, clearance);
            if (depth <= 0.0)
                continue;
            const double scale = dualLength(i) * contactStiffness_;
            const double root = std::sqrt(depth);
            energy += scale * depth * depth * root;
            const int block = freeBlockOfNode(i);
            addTo(gradient, block, -2.5 * scale * depth * root * normal);
            addTo(hessian, block, block, 3.75 * scale * root * normal * normal.transpose());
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
            if (hessian->size() != dofCount())
                *hessian = BandedHessian(freeBlockCount());
            hessian->setZero();
        }
        EnergyParts energy;
        for (int j = 0; j < elementCount(); ++j)
            energy.stretchShear += addEdge(state, j, gradient, hessian);
        energy.bendTwist = addBends(state, gradient, hessian);
        energy.gravity = addGravity(state, loadFactor, gradient);
        energy.contact = addContact(state, gradient, hessian);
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

    RodState CosseratRod::retract(const RodState &state, const Eigen::VectorXd &step) const
    {
        RodState moved = state;
        for (int i = 0; i < nodeCount(); ++i)
        {
            const int block = freeBlockOfNode(i);
            if (block >= 0)
                moved.positions[i] += step.segment<3>(3 * block);
        }
        for (int j = 0; j < elementCount(); ++j)
        {
            Eigen::Quaterniond &p = moved.rotations[j];
            p = (p * rotation::exp(step.segment<3>(3 * freeBlockOfEdge(j)))).normalized();
            if (j > 0 && p.coeffs().dot(moved.rotations[j - 1].coeffs()) < 0.0)
                p.coeffs() = -p.coeffs();
        }
        return moved;
    }

    RodState CosseratRod::update(const RodState &state, const Eigen::VectorXd &step) const
    {
        const int n = elementCount();
        auto nodeStep = [&](int node) -> Eigen::Vector3d {
            const int block = freeBlockOfNode(node);
            return block >= 0 ? Eigen::Vector3d(step.segment<3>(3 * block)) : Eigen::Vector3d::Zero();
        };
        RodState moved = state;
        std::vector<Eigen::Vector3d> chords(n);
        for (int j = 0; j < n; ++j)
        {
            const Eigen::Vector3d theta = step.segment<3>(3 * freeBlockOfEdge(j));
            const Eigen::Quaterniond turn = rotation::exp(theta);
            Eigen::Quaterniond &p = moved.rotations[j];
            const Eigen::Vector3d omega = p * theta;  // world-frame rotation vector
            p = (p * turn).normalized();
            if (j > 0 && p.coeffs().dot(moved.rotations[j - 1].coeffs()) < 0.0)
                p.coeffs() = -p.coeffs();
            const Eigen::Vector3d chord = state.positions[j + 1] - state.positions[j];
            const Eigen::Vector3d chordStep = nodeStep(j + 1) - nodeStep(j);
            const Eigen::Quaterniond worldTurn = rotation::exp(omega);
            chords[j] = worldTurn * chord + (chordStep - omega.cross(chord));
        }
        const bool fromStart = clamped_[0] || !clamped_[1];
        if (fromStart)
        {
            moved.positions[0] = state.positions[0] + nodeStep(0);
            for (int j = 0; j < n; ++j)
                moved.positions[j + 1] = moved.positions[j] + chords[j];
        }
        else
        {
            moved.positions[n] = state.positions[n];
            for (int j = n - 1; j >= 0; --j)
                moved.positions[j] = moved.positions[j + 1] - chords[j];
        }
        if (clamped_[0] && clamped_[1])
        {
            const Eigen::Vector3d gap = moved.positions[n] - state.positions[n];
            double s = 0.0;
            const double total = restLength();
            for (int i = 1; i <= n; ++i)
            {
                s += restLength(i - 1);
                moved.positions[i] -= (s / total) * gap;
            }
        }
        clampNodes(moved);
        return moved;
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
        std::vector<Eigen::Vector3d> nodeForce(nodeCount(), Eigen::Vector3d::Zero());  // ∂W/∂φ_i except elastic
        for (int i = 0; i <= n; ++i)
        {
            NodeResult &node = results.nodes[i];
            node.position = state.positions[i] / kMillimetre;
            Eigen::Vector3d omega = Eigen::Vector3d::Zero();
            Eigen::Quaterniond frame;
            if (i > 0 && i < n)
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
            node.curvature = std::hypot(omega.x(), omega.y()) * kMillimetre;
            node.bendRadius = node.curvature > 0.0 ? 1.0 / node.curvature : std::numeric_limits<double>::infinity();
            const Eigen::Vector3d weight = loadFactor * nodeMass(i) * gravity_;
            results.weight += weight;
            nodeForce[i] -= weight;
            node.clearance = std::numeric_limits<double>::infinity();
            if (contactField_)
            {
                Eigen::Vector3d normal;
                const double depth = penetration(state.positions[i], normal, node.clearance);
                if (depth > 0.0)
                    node.contactForce = 2.5 * dualLength(i) * contactStiffness_ * depth * std::sqrt(depth) * normal;
                nodeForce[i] -= node.contactForce;
                results.totalContactForce += node.contactForce;
            }
            results.minClearance = std::min(results.minClearance, node.clearance);
            results.minBendRadius = std::min(results.minBendRadius, node.bendRadius);
        }
        if (clamped_[0])
        {
            const EdgeTerm edge = edgeTerm(state.positions[0], state.positions[1], state.rotations[0], restLength(0),
                                           restGamma_[0], stiffnessGamma_);
            results.start.force = nodeForce[0] - edge.rotation * edge.w;
            const Eigen::Quaterniond clamp = clampFrame(End::Start);
            const BendTerm bend = bendTerm(clamp, state.rotations[0], 0.5 * restLength(0), restOmegaStart_, stiffnessOmega_);
            results.start.moment = clamp.toRotationMatrix() * (bend.aA.transpose() * bend.z);
        }
        if (clamped_[1])
        {
            const EdgeTerm edge = edgeTerm(state.positions[n - 1], state.positions[n], state.rotations[n - 1],
                                           restLength(n - 1), restGamma_[n - 1], stiffnessGamma_);
            results.end.force = nodeForce[n] + edge.rotation * edge.w;
            const Eigen::Quaterniond clamp = clampFrame(End::Goal);
            const BendTerm bend = bendTerm(state.rotations[n - 1], clamp, 0.5 * restLength(n - 1), restOmegaEnd_, stiffnessOmega_);
            results.end.moment = clamp.toRotationMatrix() * (bend.aB.transpose() * bend.z);
        }
        return results;
    }
}  // namespace flexroute
