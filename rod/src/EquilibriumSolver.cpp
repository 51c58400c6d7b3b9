#include "flexroute/rod/EquilibriumSolver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        using Clock = std::chrono::steady_clock;
        constexpr double kAccept = 1e-4;          // ρ above this accepts a trial
        constexpr double kShrinkBelow = 0.25;     // ρ below this shrinks the trust region
        constexpr double kGrowAbove = 0.75;       // ρ above this (at the boundary) grows it
        constexpr double kBoundaryTolerance = 0.1;  // Moré–Sorensen stops within 10 % of Δ
        constexpr int kMaxSecularIterations = 20;
        constexpr double kRoundoffDecrease = 1e-12;  // relative to the energy terms' sizes
        constexpr double kCollapsedRadius = 1e-7;     // [rad]: a rejected step this small ends the solve
        // A warm start that needs steps this small is in the wrong basin (typically wedged at a kink of
        // the contact field, where two obstacles are equally near): give up early, the cold start is better.
        constexpr double kWarmCollapsedRadius = 1e-4;
        constexpr double kSquareMillimetresPerSquareMetre = 1.0e6;
        constexpr double kRelaxFraction = 1e-2;   // positions relaxed to this fraction of the outer residual

        double secondsSince(Clock::time_point begin)
        {
            return std::chrono::duration<double>(Clock::now() - begin).count();
        }

        /** Marks \e report as stopped when \e stop asks; true then. */
        bool stopRequested(const StopToken &stop, SolveReport &report)
        {
            const StopReason reason = stop.reason();
            if (reason == StopReason::None)
                return false;
            report.status = SolveStatus::Stopped;
            report.stopReason = reason;
            report.message = std::string(reason == StopReason::Cancelled ? "cancelled" : "time limit reached") +
                             " after " + std::to_string(report.iterations) + " Newton iterations";
            return true;
        }

        void requireRange(bool ok, const char *name, double value)
        {
            if (!ok)
                throw InvalidArgument(std::string("solver option ") + name + " " + formatNumber(value) + " is out of range");
        }

        /** F of the residual: the loads, or EI / L² for an unloaded rod [N]. */
        double forceScale(const CosseratRod &rod)
        {
            const double length = rod.restLength();
            return std::max(rod.loadScale(), kSquareMillimetresPerSquareMetre * rod.bendingStiffness() / (length * length));
        }

        /** ‖D s‖ with D² = \e weights. */
        double weightedNorm(const Eigen::VectorXd &step, const Eigen::VectorXd &weights)
        {
            return std::sqrt(weights.dot(step.cwiseAbs2()));
        }
    }  // namespace

    void SolverOptions::validate() const
    {
        requireRange(std::isfinite(tolerance) && tolerance > 0.0, "tolerance", tolerance);
        requireRange(std::isfinite(stageTolerance) && stageTolerance >= tolerance, "stageTolerance", stageTolerance);
        requireRange(maxIterations >= 1, "maxIterations", maxIterations);
        requireRange(maxStageIterations >= 1, "maxStageIterations", maxStageIterations);
        requireRange(continuationSteps >= 1, "continuationSteps", continuationSteps);
        requireRange(minLoadIncrement > 0.0 && minLoadIncrement <= 1.0, "minLoadIncrement", minLoadIncrement);
        requireRange(std::isfinite(initialTrustRadius) && initialTrustRadius > 0.0, "initialTrustRadius",
                     initialTrustRadius);
        requireRange(std::isfinite(maxTrustRadius) && maxTrustRadius >= initialTrustRadius, "maxTrustRadius",
                     maxTrustRadius);
        requireRange(maxRelaxIterations >= 1, "maxRelaxIterations", maxRelaxIterations);
    }

    EquilibriumSolver::EquilibriumSolver(SolverOptions options) : options_(options)
    {
        options_.validate();
    }

    double EquilibriumSolver::residual(const CosseratRod &rod, const Eigen::VectorXd &gradient)
    {
        double sum = 0.0;
        for (int block = 0; block < rod.freeBlockCount(); ++block)
        {
            const double scale = rod.isRotationBlock(block) ? 1.0 / rod.blockLength(block) : 1.0;
            sum += (scale * scale) * gradient.segment<3>(3 * block).squaredNorm();
        }
        return std::sqrt(sum) / forceScale(rod);
    }

    double EquilibriumSolver::roundoffResidual(const CosseratRod &rod, const RodState &state)
    {
        return 2.0 * std::sqrt(static_cast<double>(rod.elementCount())) * rod.roundoffForce(state) / forceScale(rod);
    }

    bool EquilibriumSolver::relax(const CosseratRod &rod, RodState &state, double loadFactor, double tolerance,
                                  const StopToken &stop, SolveReport &report, double &positionEnergy)
    {
        // With the rotations fixed the energy is convex in the positions (quadratic without a contact
        // field: one Newton step is exact); Newton with backtracking otherwise. Every evaluation brings
        // its Hessian along, so an accepted trial needs no second one.
        Eigen::VectorXd gradient;
        if (rod.positionBlockCount() == 0)
        {
            positionEnergy = rod.assemblePositions(state, loadFactor, gradient, nullptr);
            return true;
        }
        const bool quadratic = rod.contactField() == nullptr;
        const double scale = forceScale(rod);
        Eigen::VectorXd trialGradient;
        if (stopRequested(stop, report))
            return false;
        auto begin = Clock::now();
        double energy = rod.assemblePositions(state, loadFactor, gradient, &positionHessian_);
        report.assemblySeconds += secondsSince(begin);
        positionEnergy = energy;
        for (int iteration = 0; iteration < options_.maxRelaxIterations; ++iteration)
        {
            if (!std::isfinite(energy) || !gradient.allFinite())
                return false;
            const double floor = roundoffResidual(rod, state);
            const double residual = gradient.norm() / scale;
            if (residual <= std::max(tolerance, floor))
                return true;
            begin = Clock::now();
            ++report.factorizations;
            if (!positionFactor_.factorize(positionHessian_))
            {
                report.factorSeconds += secondsSince(begin);
                return true;  // not convex here (cannot happen with clamps): keep the positions as they are
            }
            const Eigen::VectorXd step = -positionFactor_.solve(gradient);
            report.factorSeconds += secondsSince(begin);
            const double slope = gradient.dot(step);
            if (quadratic)
            {
                for (int k = 0; k < rod.positionBlockCount(); ++k)
                    state.positions[rod.positionNode(k)] += step.segment<3>(3 * k);
                positionEnergy = energy + 0.5 * slope;  // exact for a quadratic: W − ½ gᵀH⁻¹g
                return true;
            }
            double alpha = 1.0;
            bool accepted = false;
            RodState trial;
            double trialEnergy = 0.0;
            for (int backtrack = 0; backtrack < 30 && !accepted; ++backtrack, alpha *= 0.5)
            {
                if (stopRequested(stop, report))
                    return false;
                trial = state;
                for (int k = 0; k < rod.positionBlockCount(); ++k)
                    trial.positions[rod.positionNode(k)] += alpha * step.segment<3>(3 * k);
                begin = Clock::now();
                trialEnergy = rod.assemblePositions(trial, loadFactor, trialGradient, &trialPositionHessian_);
                report.lineSearchSeconds += secondsSince(begin);
                accepted = std::isfinite(trialEnergy) &&
                           (trialEnergy <= energy + kAccept * alpha * slope ||
                            (-slope < kRoundoffDecrease * std::abs(energy) && trialGradient.norm() < gradient.norm()));
            }
            if (!accepted)
                return true;  // a kink of the distance field stops the relaxation: keep the best positions
            state = std::move(trial);
            energy = trialEnergy;
            positionEnergy = energy;
            std::swap(gradient, trialGradient);
            std::swap(positionHessian_, trialPositionHessian_);
        }
        return true;
    }

    bool EquilibriumSolver::trialEnergy(const CosseratRod &rod, RodState &trial, double loadFactor, double tolerance,
                                        const StopToken &stop, SolveReport &report, double &energy)
    {
        double positionEnergy = 0.0;
        if (!relax(rod, trial, loadFactor, tolerance, stop, report, positionEnergy))
        {
            energy = std::numeric_limits<double>::infinity();
            return !report.stopped();
        }
        const auto begin = Clock::now();
        energy = positionEnergy + rod.rotationEnergy(trial, loadFactor);
        report.lineSearchSeconds += secondsSince(begin);
        if (!std::isfinite(energy))
            energy = std::numeric_limits<double>::infinity();
        return true;
    }

    bool EquilibriumSolver::trustRegionStep(const Eigen::VectorXd &gradient, const Eigen::VectorXd &weights,
                                            double radius, Eigen::VectorXd &step, SolveReport &report)
    {
        // Moré–Sorensen: the λ >= 0 with H + λD² positive definite and ‖D s(λ)‖ = Δ (or λ = 0 inside),
        // by Newton's method on 1/‖Ds(λ)‖ − 1/Δ, safeguarded by a bracket [lower, upper] whose lower end
        // rises with the Rayleigh quotient of each failed factorisation's negative-curvature vector.
        const auto begin = Clock::now();
        Eigen::VectorXd curvature;  // a direction of non-positive curvature from the last failed factorisation
        double lower = 0.0;
        double upper = std::numeric_limits<double>::infinity();
        bool haveStep = false;
        bool triedZero = false;
        auto factorAt = [&](double shift) {
            ++report.factorizations;
            return factor_.factorize(hessian_, shift * weights);
        };
        double gradientScale = 0.0;  // ‖D⁻¹g‖: λ ≈ ‖D⁻¹g‖ / Δ when the Hessian is negligible
        for (int i = 0; i < gradient.size(); ++i)
            gradientScale += gradient[i] * gradient[i] / weights[i];
        gradientScale = std::sqrt(gradientScale);
        double lambda = lastLambda_;  // the previous step's λ: usually close
        for (int iteration = 0; iteration < kMaxSecularIterations; ++iteration)
        {
            triedZero = triedZero || lambda == 0.0;
            if (!factorAt(lambda))
            {
                curvature = factor_.negativeCurvature();
                const double quotient = weights.dot(curvature.cwiseAbs2());
                const double raise = quotient > 0.0 && curvature.allFinite() ? -factor_.failedPivot() / quotient : 0.0;
                lower = std::max(lower, lambda + raise);
                if (std::isfinite(upper))
                    lambda = std::max(0.5 * (lower + upper), lower * (1.0 + 1e-6));
                else
                    lambda = std::max({1.1 * lower + 1e-12 * gradientScale / radius, 4.0 * lambda, 1e-3 * gradientScale / radius});
                haveStep = false;
                continue;
            }
            step = -factor_.solve(gradient);
            haveStep = true;
            const double norm = weightedNorm(step, weights);
            if (lambda == 0.0 && norm <= radius)
                break;  // the Newton step is inside
            if (std::abs(norm - radius) <= kBoundaryTolerance * radius)
                break;
            if (norm < radius)
                upper = lambda;
            else
                lower = lambda;
            if (norm < radius && !triedZero)
            {
                lambda = 0.0;  // maybe no shift is needed at all
                continue;
            }
            if (std::isfinite(upper) && upper - lower <= 1e-9 * upper)
                break;  // hard case: λ is pinned at the bottom of the positive definite range
            const Eigen::VectorXd y = weights.cwiseProduct(step);
            const Eigen::VectorXd t = factor_.solve(y);
            double next = lambda + norm * norm * (norm - radius) / (radius * y.dot(t));
            if (!(next > lower && next < upper))
                next = std::isfinite(upper) ? 0.5 * (lower + upper) : std::max(4.0 * lambda, 1e-3 * gradientScale / radius);
            lambda = next;
            haveStep = false;
        }
        if (!haveStep)
        {
            // Out of iterations between two λ: take the safe (positive definite) upper one.
            if (!std::isfinite(upper) || !factorAt(upper))
            {
                report.factorSeconds += secondsSince(begin);
                return false;
            }
            lambda = upper;
            step = -factor_.solve(gradient);
        }
        const double norm = weightedNorm(step, weights);
        if (curvature.size() == step.size() && norm < (1.0 - kBoundaryTolerance) * radius)
        {
            // Hard case: move along the negative curvature to the boundary, downhill.
            const double a = weights.dot(curvature.cwiseAbs2());
            if (a > 0.0 && curvature.allFinite())
            {
                const double b = 2.0 * weights.dot(step.cwiseProduct(curvature));
                const double c = norm * norm - radius * radius;
                const double root = std::sqrt(b * b - 4.0 * a * c);
                const double tauPlus = (-b + root) / (2.0 * a);
                const double tauMinus = (-b - root) / (2.0 * a);
                const double tau = gradient.dot(curvature) <= 0.0 ? tauPlus : tauMinus;
                step += tau * curvature;
            }
        }
        lastLambda_ = lambda;
        if (lambda > 0.0)
            ++report.shifts;
        report.factorSeconds += secondsSince(begin);
        return step.allFinite();
    }

    bool EquilibriumSolver::newton(const CosseratRod &rod, RodState &state, double loadFactor, double tolerance,
                                   int maxIterations, const StopToken &stop, SolveReport &report)
    {
        const double collapsed = report.warmStart && options_.coldFallback ? kWarmCollapsedRadius : kCollapsedRadius;
        Eigen::VectorXd gradient;
        Eigen::VectorXd step;
        if (hessian_.size() != rod.dofCount())
            hessian_ = BandedHessian(rod.freeBlockCount());
        // D²: each block by its length over the rod's; positions in units of the rod's length (a
        // displacement of L counts as a turn of 1 rad), so that a small region also keeps the
        // relaxed positions close.
        const double length = rod.restLength();
        Eigen::VectorXd weights(rod.dofCount());
        for (int block = 0; block < rod.freeBlockCount(); ++block)
        {
            const double share = rod.blockLength(block) / length;
            weights.segment<3>(3 * block).setConstant(rod.isRotationBlock(block) ? share : share / (length * length));
        }
        // Start: consistent with the holds, positions relaxed.
        state = rod.update(state, Eigen::VectorXd::Zero(rod.dofCount()));
        double energy = 0.0;
        // Positions are relaxed to a fraction of the current residual (an inexact relaxation only makes
        // the full Newton step carry position components; the convergence test is on the full gradient).
        double relaxTolerance = std::max(0.1 * tolerance, kRelaxFraction);
        if (!trialEnergy(rod, state, loadFactor, relaxTolerance, stop, report, energy))
            return false;
        double radius = options_.initialTrustRadius;
        double previous = std::numeric_limits<double>::infinity();
        lastLambda_ = 0.0;
        for (;;)
        {
            if (stopRequested(stop, report))
                return false;
            auto begin = Clock::now();
            EnergyParts parts;
            energy = rod.assemble(state, loadFactor, gradient, &hessian_, &parts);
            report.assemblySeconds += secondsSince(begin);
            // Energies below this are noise: the terms' sizes times ~1e-12.
            const double energyScale = std::abs(parts.stretchShear) + std::abs(parts.bendTwist) + std::abs(parts.gravity) +
                                       std::abs(parts.loads) + std::abs(parts.contact) + 1e-300;
            const double residual = EquilibriumSolver::residual(rod, gradient);
            report.residual = residual;
            if (!std::isfinite(energy) || !std::isfinite(residual))
            {
                report.status = SolveStatus::LineSearchFailed;
                report.message = "non-finite energy or gradient";
                return false;
            }
            const double floor = roundoffResidual(rod, state);
            if (residual <= tolerance || (residual <= floor && residual > 0.5 * previous))
                return recordConverged(parts, residual);
            relaxTolerance = std::max(0.1 * tolerance, kRelaxFraction * residual);
            if (report.iterations >= maxIterations)
            {
                report.status = SolveStatus::MaxIterations;
                report.message = "no convergence after " + std::to_string(report.iterations) + " iterations (residual " +
                                 formatNumber(residual) + ")";
                return false;
            }
            bool accepted = false;
            RodState trial;
            while (!accepted)
            {
                if (!trustRegionStep(gradient, weights, radius, step, report))
                {
                    report.status = SolveStatus::LineSearchFailed;
                    report.message = "no trust-region step (residual " + formatNumber(residual) + ")";
                    return false;
                }
                const double stepNorm = weightedNorm(step, weights);
                const double predicted = -(gradient.dot(step) + 0.5 * step.dot(hessian_.multiply(step)));
                trial = rod.update(state, step);
                double trialValue = 0.0;
                if (!trialEnergy(rod, trial, loadFactor, relaxTolerance, stop, report, trialValue) || report.stopped())
                    return false;
                double ratio = 0.0;
                if (predicted < kRoundoffDecrease * energyScale)
                {
                    // Round-off regime: energy differences are noise; judge the step by its residual.
                    if (stopRequested(stop, report))
                        return false;
                    Eigen::VectorXd trialGradient;
                    begin = Clock::now();
                    rod.assemble(trial, loadFactor, trialGradient, nullptr);
                    report.lineSearchSeconds += secondsSince(begin);
                    accepted = std::isfinite(trialValue) && EquilibriumSolver::residual(rod, trialGradient) < residual;
                    ratio = accepted ? 1.0 : -1.0;
                }
                else
                {
                    ratio = (energy - trialValue) / predicted;
                    accepted = std::isfinite(trialValue) && ratio > kAccept;
                }
                if (!(ratio >= kShrinkBelow))
                    radius = 0.25 * std::min(radius, stepNorm);
                else if (ratio > kGrowAbove && stepNorm > (1.0 - 2.0 * kBoundaryTolerance) * radius)
                    radius = std::min(2.0 * radius, options_.maxTrustRadius);
                if (!accepted && radius < collapsed)
                {
                    if (residual <= 10.0 * floor)
                        return recordConverged(parts, residual);  // at round-off: no step lowers the residual
                    report.status = SolveStatus::LineSearchFailed;
                    report.message = "trust region collapsed (residual " + formatNumber(residual) +
                                     "): no step of " + formatNumber(collapsed) +
                                     " rad lowers the energy (a kink of the contact field?)";
                    return false;
                }
            }
            previous = residual;
            state = std::move(trial);
            ++report.iterations;
        }
    }

    bool EquilibriumSolver::recordConverged(const EnergyParts &parts, double residual)
    {
        finalParts_ = parts;
        finalResidual_ = residual;
        return true;
    }

    void EquilibriumSolver::finish(CosseratRod &rod, const RodState &state, double loadFactor, SolveReport &report,
                                   bool solvedState) const
    {
        rod.setState(state);
        report.loadFactor = loadFactor;
        if (solvedState)
        {
            // The state the last Newton solve converged on: its energy and residual are known.
            report.energy = finalParts_;
            report.residual = finalResidual_;
        }
        else
        {
            Eigen::VectorXd gradient;
            rod.assemble(rod.state(), loadFactor, gradient, nullptr, &report.energy);
            report.residual = residual(rod, gradient);
        }
        if (report.converged())
            report.message = "converged in " + std::to_string(report.iterations) + " iterations (residual " +
                             formatNumber(report.residual) + ")";
    }

    SolveReport EquilibriumSolver::solve(CosseratRod &rod, const StopToken &stop)
    {
        const auto begin = Clock::now();
        const double contactBefore = rod.contactQuerySeconds();
        SolveReport report;
        if (!rod.holdsAnyPosition())
        {
            report.status = SolveStatus::LineSearchFailed;
            report.message = "the rod is held nowhere (both ends free, no node hold): no equilibrium";
            report.totalSeconds = secondsSince(begin);
            return report;
        }
        RodState converged = rod.initialState();
        double load = 0.0;
        // Without loads there is nothing to ramp: one stage with the whole budget.
        double increment = rod.loadScale() > 0.0 ? 1.0 / options_.continuationSteps : 1.0;
        bool failed = false;
        while (load < 1.0 && !failed)
        {
            const double target = std::min(1.0, load + increment);
            const bool last = target >= 1.0;
            const int remaining = options_.maxIterations - report.iterations;
            const int budget = increment >= 1.0 ? options_.maxIterations
                                                : report.iterations + std::min(options_.maxStageIterations, remaining);
            RodState trial = converged;
            const int before = report.iterations;
            if (remaining > 0 &&
                newton(rod, trial, target, last ? options_.tolerance : options_.stageTolerance, budget, stop, report))
            {
                converged = std::move(trial);
                load = target;
                ++report.stages;
                if (report.iterations - before <= 4)
                    increment *= 2.0;
                continue;
            }
            if (report.stopped())
            {
                failed = true;
                break;
            }
            if (report.iterations >= options_.maxIterations)
            {
                report.status = SolveStatus::MaxIterations;
                failed = true;
            }
            increment *= 0.5;
            if (!failed && increment < options_.minLoadIncrement)
            {
                report.status = SolveStatus::ContinuationFailed;
                report.message = "load continuation stalled at load " + formatNumber(load) + ": " + report.message;
                failed = true;
            }
        }
        if (!failed)
            report.status = SolveStatus::Converged;
        const std::string message = report.message;
        finish(rod, converged, load, report, !failed);
        if (failed)
            report.message = message;
        report.contactSeconds = rod.contactQuerySeconds() - contactBefore;
        report.totalSeconds = secondsSince(begin);
        return report;
    }

    SolveReport EquilibriumSolver::solveWarm(CosseratRod &rod, const StopToken &stop)
    {
        const auto begin = Clock::now();
        const double contactBefore = rod.contactQuerySeconds();
        SolveReport report;
        report.warmStart = true;
        RodState state = rod.state();
        if (rod.holdsAnyPosition() && newton(rod, state, 1.0, options_.tolerance, options_.maxIterations, stop, report))
        {
            report.status = SolveStatus::Converged;
            finish(rod, state, 1.0, report, true);
        }
        else if (options_.coldFallback && !report.stopped() && rod.holdsAnyPosition())
        {
            SolveReport cold = solve(rod, stop);
            cold.iterations += report.iterations;
            cold.factorizations += report.factorizations;
            cold.message = "warm start failed (" + report.message + "); cold: " + cold.message;
            report = cold;
            report.warmStart = true;
        }
        else
        {
            if (!rod.holdsAnyPosition() && !report.stopped())
            {
                report.status = SolveStatus::LineSearchFailed;
                report.message = "the rod is held nowhere (both ends free, no node hold): no equilibrium";
            }
            const std::string message = report.message;
            finish(rod, rod.state(), 1.0, report, false);
            report.message = message;
        }
        report.contactSeconds = rod.contactQuerySeconds() - contactBefore;
        report.totalSeconds = secondsSince(begin);
        return report;
    }
}  // namespace flexroute
