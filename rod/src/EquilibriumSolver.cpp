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
        // Size of the negative-curvature nudge relative to the step limits: a nudge, not a leap
        // (larger values made the over-twisted rod test take 3-20x more iterations).
        constexpr double kCurvatureScale = 0.01;

        double secondsSince(Clock::time_point begin)
        {
            return std::chrono::duration<double>(Clock::now() - begin).count();
        }

        /** Marks \e report as stopped when \e stop asks; true then. */
        bool stopRequested(const StopToken &stop, int iteration, SolveReport &report)
        {
            const StopReason reason = stop.reason();
            if (reason == StopReason::None)
                return false;
            report.status = SolveStatus::Stopped;
            report.stopReason = reason;
            report.message = std::string(reason == StopReason::Cancelled ? "cancelled" : "time limit reached") +
                             " after " + std::to_string(iteration) + " Newton iterations";
            return true;
        }

        void requireRange(bool ok, const char *name, double value)
        {
            if (!ok)
                throw InvalidArgument(std::string("solver option ") + name + " " + formatNumber(value) + " is out of range");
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
        requireRange(maxRotationStep > 0.0 && std::isfinite(maxRotationStep), "maxRotationStep", maxRotationStep);
        requireRange(maxTranslationStep > 0.0 && std::isfinite(maxTranslationStep), "maxTranslationStep", maxTranslationStep);
        requireRange(armijo > 0.0 && armijo < 0.5, "armijo", armijo);
        requireRange(maxBacktracks >= 1, "maxBacktracks", maxBacktracks);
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
        const double length = rod.restLength();
        const double force = std::max(rod.mass() * rod.gravity().norm(), rod.bendingStiffness() / (length * length));
        return std::sqrt(sum) / force;
    }

    double EquilibriumSolver::roundoffResidual(const CosseratRod &rod, const RodState &state)
    {
        const double length = rod.restLength();
        const double force = std::max(rod.mass() * rod.gravity().norm(), rod.bendingStiffness() / (length * length));
        return 2.0 * std::sqrt(static_cast<double>(rod.elementCount())) * rod.roundoffForce(state) / force;
    }

    void EquilibriumSolver::limitStep(const CosseratRod &rod, Eigen::VectorXd &step) const
    {
        double factor = 1.0;
        for (int block = 0; block < rod.freeBlockCount(); ++block)
        {
            const double size = step.segment<3>(3 * block).norm();
            const double limit = rod.isRotationBlock(block) ? options_.maxRotationStep
                                                            : options_.maxTranslationStep * rod.restLength();
            if (size * factor > limit)
                factor = limit / size;
        }
        step *= factor;
    }

    Eigen::VectorXd EquilibriumSolver::negativeCurvature(const CosseratRod &rod, const Eigen::VectorXd &gradient) const
    {
        // With H = L D Lᵀ and d_k < 0, z = L⁻ᵀ e_k has zᵀHz = d_k < 0: a direction of negative curvature.
        const Eigen::VectorXd &pivots = factorization_.vectorD();
        Eigen::Index k = 0;
        pivots.minCoeff(&k);
        Eigen::VectorXd direction = Eigen::VectorXd::Unit(pivots.size(), k);
        factorization_.matrixU().solveInPlace(direction);
        if (!direction.allFinite())
            return Eigen::VectorXd::Zero(pivots.size());
        if (gradient.dot(direction) > 0.0)
            direction = -direction;
        // Scale to kCurvatureScale of the step limits; the line search decides how much of it to take.
        double largest = 0.0;
        for (int block = 0; block < rod.freeBlockCount(); ++block)
        {
            const double limit = rod.isRotationBlock(block) ? options_.maxRotationStep
                                                            : options_.maxTranslationStep * rod.restLength();
            largest = std::max(largest, direction.segment<3>(3 * block).norm() / limit);
        }
        return largest > 0.0 ? Eigen::VectorXd(kCurvatureScale / largest * direction) : direction;
    }

    bool EquilibriumSolver::newtonStep(const CosseratRod &rod, const Eigen::VectorXd &gradient, Eigen::VectorXd &step,
                                       SolveReport &report)
    {
        const auto begin = Clock::now();
        const int n = hessian_.size();
        if (analysedSize_ != n)
        {
            factorization_.analyzePattern(hessian_.lower());
            analysedSize_ = n;
            lastShift_ = 0.0;
        }
        Eigen::VectorXd diagonal(n);
        double largest = 0.0;
        for (int i = 0; i < n; ++i)
        {
            diagonal[i] = hessian_.diagonal(i);
            largest = std::max(largest, std::abs(diagonal[i]));
        }
        const double floor = 1e-12 * std::max(largest, 1e-300);
        double shift = 0.0;
        bool found = false;
        Eigen::VectorXd curvature;
        for (int attempt = 0; attempt < 40 && !found; ++attempt)
        {
            if (attempt > 0)
            {
                shift = attempt == 1 ? std::max(1e-10, 0.1 * lastShift_) : 4.0 * shift;
                for (int i = 0; i < n; ++i)
                    hessian_.addDiagonal(i, diagonal[i] + shift * std::max(std::abs(diagonal[i]), floor) - hessian_.diagonal(i));
            }
            factorization_.factorize(hessian_.lower());
            ++report.factorizations;
            const bool factored = factorization_.info() == Eigen::Success;
            if (factored && attempt == 0 && factorization_.vectorD().minCoeff() < 0.0)
                curvature = negativeCurvature(rod, gradient);
            if (!factored || !(factorization_.vectorD().minCoeff() > 0.0))
                continue;
            step = -factorization_.solve(gradient);
            found = step.allFinite() && gradient.dot(step) < 0.0;
        }
        lastShift_ = shift;
        if (shift > 0.0)
            ++report.shifts;
        if (found && curvature.size() == step.size())
            step += curvature;
        report.factorSeconds += secondsSince(begin);
        return found;
    }

    bool EquilibriumSolver::newton(const CosseratRod &rod, RodState &state, double loadFactor, double tolerance,
                                   int maxIterations, const StopToken &stop, SolveReport &report)
    {
        Eigen::VectorXd gradient;
        Eigen::VectorXd step;
        if (hessian_.size() != rod.dofCount())
            hessian_ = BandedHessian(rod.freeBlockCount());
        double previous = std::numeric_limits<double>::infinity();
        for (int iteration = 0;; ++iteration)
        {
            if (stopRequested(stop, report.iterations, report))
                return false;
            auto begin = Clock::now();
            const double energy = rod.assemble(state, loadFactor, gradient, &hessian_);
            report.assemblySeconds += secondsSince(begin);
            const double residual = EquilibriumSolver::residual(rod, gradient);
            report.residual = residual;
            if (!std::isfinite(energy) || !std::isfinite(residual))
            {
                report.status = SolveStatus::LineSearchFailed;
                report.message = "non-finite energy or gradient";
                return false;
            }
            const double floor = roundoffResidual(rod, state);
            if (residual <= tolerance || (residual <= floor && previous <= 100.0 * floor))
                return true;
            previous = residual;
            if (iteration >= maxIterations)
            {
                report.status = SolveStatus::MaxIterations;
                report.message = "no convergence after " + std::to_string(iteration) + " iterations (residual " +
                                 formatNumber(residual) + ")";
                return false;
            }
            if (!newtonStep(rod, gradient, step, report))
            {
                report.status = SolveStatus::LineSearchFailed;
                report.message = "no descent direction (residual " + formatNumber(residual) + ")";
                return false;
            }
            limitStep(rod, step);
            const double slope = gradient.dot(step);
            begin = Clock::now();
            bool accepted = false;
            RodState trial;
            if (-slope < 1e-12 * (1.0 + std::abs(energy)))
            {
                // Round-off regime: energy differences are noise; judge the full step by its residual.
                trial = rod.update(state, step);
                Eigen::VectorXd trialGradient;
                rod.assemble(trial, loadFactor, trialGradient, nullptr);
                accepted = EquilibriumSolver::residual(rod, trialGradient) < residual;
            }
            double alpha = 1.0;
            for (int backtrack = 0; !accepted && backtrack < options_.maxBacktracks; ++backtrack, alpha *= 0.5)
            {
                if (stopRequested(stop, report.iterations, report))
                    return false;
                trial = rod.update(state, alpha * step);
                const double trialEnergy = rod.energy(trial, loadFactor);
                accepted = std::isfinite(trialEnergy) && trialEnergy <= energy + options_.armijo * alpha * slope;
            }
            report.lineSearchSeconds += secondsSince(begin);
            if (!accepted && residual <= 10.0 * floor)
                return true;  // converged to round-off: no step can lower the energy measurably
            if (!accepted)
            {
                report.status = SolveStatus::LineSearchFailed;
                report.message = "line search failed (residual " + formatNumber(residual) + ")";
                return false;
            }
            state = std::move(trial);
            ++report.iterations;
        }
    }

    void EquilibriumSolver::finish(CosseratRod &rod, const RodState &state, double loadFactor, SolveReport &report) const
    {
        rod.setState(state);
        report.loadFactor = loadFactor;
        Eigen::VectorXd gradient;
        rod.assemble(rod.state(), loadFactor, gradient, nullptr, &report.energy);
        report.residual = residual(rod, gradient);
        if (report.converged())
            report.message = "converged in " + std::to_string(report.iterations) + " iterations (residual " +
                             formatNumber(report.residual) + ")";
    }

    SolveReport EquilibriumSolver::solve(CosseratRod &rod, const StopToken &stop)
    {
        const auto begin = Clock::now();
        const double contactBefore = rod.contactQuerySeconds();
        SolveReport report;
        RodState converged = rod.initialState();
        double load = 0.0;
        // Without weight there is nothing to ramp: one stage with the whole budget.
        double increment = rod.mass() * rod.gravity().norm() > 0.0 ? 1.0 / options_.continuationSteps : 1.0;
        bool failed = false;
        while (load < 1.0 && !failed)
        {
            const double target = std::min(1.0, load + increment);
            const bool last = target >= 1.0;
            const int remaining = options_.maxIterations - report.iterations;
            const int budget = increment >= 1.0 ? remaining : std::min(options_.maxStageIterations, remaining);
            RodState trial = converged;
            const int before = report.iterations;
            if (budget > 0 &&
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
                report.message = "gravity continuation stalled at load " + formatNumber(load) + ": " + report.message;
                failed = true;
            }
        }
        if (!failed)
            report.status = SolveStatus::Converged;
        const std::string message = report.message;
        finish(rod, converged, load, report);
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
        if (newton(rod, state, 1.0, options_.tolerance, options_.maxIterations, stop, report))
        {
            report.status = SolveStatus::Converged;
            finish(rod, state, 1.0, report);
        }
        else if (options_.coldFallback && !report.stopped())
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
            const std::string message = report.message;
            finish(rod, rod.state(), 1.0, report);
            report.message = message;
        }
        report.contactSeconds = rod.contactQuerySeconds() - contactBefore;
        report.totalSeconds = secondsSince(begin);
        return report;
    }
}  // namespace flexroute
