#include "flexroute/refinement/LocalRefiner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        constexpr double kJoulesPerNewtonMillimetre = 1.0e-3;  // the rod's energies are in N mm
        // Gravity mismatch of an archived state counts like this many scaled design units per unit of
        // gravity factor when looking for the nearest warm start.
        constexpr double kGravityDistanceWeight = 10.0;
        // Relative margin of the bend constraint at full gravity, so that q* passes the strict test.
        constexpr double kStrictBendMargin = 1e-6;

        void requireFinite(double value, const char *field, bool positive)
        {
            if (!std::isfinite(value) || (positive ? !(value > 0.0) : !(value >= 0.0)))
                throw InvalidArgument(std::string("LocalRefinerOptions: ") + field + " must be finite and " +
                                      (positive ? "> 0" : ">= 0") + ", got " + formatNumber(value));
        }

        /** Node cells ds_i: half the neighbouring chords of the deformed centre-line [mm]. */
        std::vector<double> nodeCells(const RodResults &results)
        {
            const std::size_t count = results.nodes.size();
            std::vector<double> cells(count, 0.0);
            for (std::size_t i = 0; i + 1 < count; ++i)
            {
                const double chord = (results.nodes[i + 1].position - results.nodes[i].position).norm();
                cells[i] += 0.5 * chord;
                cells[i + 1] += 0.5 * chord;
            }
            return cells;
        }
    }  // namespace

    void RefinementWeights::validate() const
    {
        const double values[] = {length, clearance, bendRadius};
        const char *names[] = {"length", "clearance", "bendRadius"};
        for (int i = 0; i < 3; ++i)
            if (!std::isfinite(values[i]) || values[i] < 0.0)
                throw InvalidArgument(std::string("RefinementWeights: ") + names[i] + " must be finite and >= 0, got " +
                                      formatNumber(values[i]));
    }

    void LocalRefinerOptions::validate() const
    {
        requireFinite(minBendRadius, "minBendRadius", false);
        requireFinite(lengthScaleLower, "lengthScaleLower", true);
        requireFinite(lengthScaleUpper, "lengthScaleUpper", true);
        requireFinite(lengthScaleStep, "lengthScaleStep", true);
        requireFinite(twistLimit, "twistLimit", false);
        requireFinite(twistStep, "twistStep", true);
        requireFinite(ksSharpness, "ksSharpness", true);
        requireFinite(clearanceCap, "clearanceCap", true);
        requireFinite(clearanceMargin, "clearanceMargin", false);
        requireFinite(bendRadiusSlack, "bendRadiusSlack", false);
        if (!(timeLimit > 0.0))
            throw InvalidArgument("LocalRefinerOptions: timeLimit must be > 0 (or +inf), got " +
                                  formatNumber(timeLimit));
        if (bendRadiusSlack >= 1.0)
            throw InvalidArgument("LocalRefinerOptions: bendRadiusSlack must be < 1, got " +
                                  formatNumber(bendRadiusSlack));
        if (lengthScaleLower < 0.5 || lengthScaleUpper > 2.0 || lengthScaleLower > lengthScaleUpper)
            throw InvalidArgument("LocalRefinerOptions: the length scale box [" + formatNumber(lengthScaleLower) + ", " +
                                  formatNumber(lengthScaleUpper) + "] must be ordered and inside [0.5, 2]");
        if (gravityStages < 1)
            throw InvalidArgument("LocalRefinerOptions: gravityStages must be >= 1, got " +
                                  std::to_string(gravityStages));
        if (archiveSize < 1)
            throw InvalidArgument("LocalRefinerOptions: archiveSize must be >= 1, got " + std::to_string(archiveSize));
        solver.validate();
    }

    LocalRefiner::LocalRefiner(CosseratRod &rod, ClearanceCost clearanceCost, LocalRefinerOptions options)
      : rod_(rod)
      , clearanceCost_(std::move(clearanceCost))
      , options_((options.validate(), options))
      , solver_(options_.solver)
      , fullGravity_(rod.gravity())
    {
        using End = CosseratRod::End;
        if (!rod.isClamped(End::Start) || !rod.isClamped(End::Goal))
            throw InvalidArgument(std::string("LocalRefiner: the rod must be clamped at both ports (") +
                                  (rod.isClamped(End::Start) ? "goal" : "start") + " end is free)");
        variables_.push_back({"length-scale", options_.lengthScaleLower, options_.lengthScaleUpper,
                              options_.lengthScaleStep, [](const CosseratRod &r) { return r.lengthScale(); },
                              [](CosseratRod &r, double v) { r.setLengthScale(v); }});
        variables_.push_back({"twist-start", -options_.twistLimit, options_.twistLimit, options_.twistStep,
                              [](const CosseratRod &r) { return r.twist(End::Start); },
                              [](CosseratRod &r, double v) { r.setTwist(End::Start, v); }});
        variables_.push_back({"twist-goal", -options_.twistLimit, options_.twistLimit, options_.twistStep,
                              [](const CosseratRod &r) { return r.twist(End::Goal); },
                              [](CosseratRod &r, double v) { r.setTwist(End::Goal, v); }});
    }

    void LocalRefiner::addVariable(Variable variable)
    {
        if (!variable.read || !variable.apply)
            throw InvalidArgument("LocalRefiner::addVariable: variable '" + variable.name + "' lacks read or apply");
        // BoxBounds checks finiteness, order and scale and names the value.
        (void)BoxBounds(Eigen::VectorXd::Constant(1, variable.lower), Eigen::VectorXd::Constant(1, variable.upper),
                        Eigen::VectorXd::Constant(1, variable.scale));
        variables_.push_back(std::move(variable));
    }

    BoxBounds LocalRefiner::bounds() const
    {
        const int n = static_cast<int>(variables_.size());
        Eigen::VectorXd lower(n), upper(n), scale(n);
        for (int i = 0; i < n; ++i)
        {
            lower[i] = variables_[i].lower;
            upper[i] = variables_[i].upper;
            scale[i] = variables_[i].scale;
        }
        return BoxBounds(lower, upper, scale);
    }

    void LocalRefiner::applyDesign(const Eigen::VectorXd &x)
    {
        for (std::size_t i = 0; i < variables_.size(); ++i)
            variables_[i].apply(rod_, x[static_cast<int>(i)]);
    }

    ObjectiveParts LocalRefiner::objectiveParts(const RodResults &results) const
    {
        ObjectiveParts parts;
        const std::vector<double> cells = nodeCells(results);
        for (std::size_t i = 0; i < cells.size(); ++i)
        {
            const NodeResult &node = results.nodes[i];
            parts.length += cells[i];
            if (clearanceCost_)
                parts.clearanceIntegral += clearanceCost_(node.position) * cells[i];
            const double shortfall = std::min(0.0, node.bendRadius - options_.minBendRadius);
            parts.bendViolation += shortfall * shortfall * cells[i];
        }
        return parts;
    }

    double LocalRefiner::aggregate(const std::vector<double> &values) const
    {
        // Kreisselmeier–Steinhauser lower bound of the minimum, shifted for stability:
        // KS = m − (1/ρ) log Σ exp(−ρ (v_i − m)) with m = min v_i; KS in [m − log(N)/ρ, m].
        const double m = *std::min_element(values.begin(), values.end());
        double sum = 0.0;
        for (double v : values)
            sum += std::exp(-options_.ksSharpness * (v - m));
        return m - std::log(sum) / options_.ksSharpness;
    }

    Eigen::VectorXd LocalRefiner::constraintValues(const RodResults &results, double gravityFactor) const
    {
        const double radius = rod_.radius();  // [mm]
        // At full gravity ask a hair more than r_min: Ipopt may end 1e-8 outside its constraints.
        const double slack = gravityFactor < 1.0 ? options_.bendRadiusSlack : -kStrictBendMargin;
        const double bendLimit = options_.minBendRadius * (1.0 - slack);
        std::vector<double> bend, clearance;
        for (const NodeResult &node : results.nodes)
        {
            bend.push_back(1.0 - bendLimit * node.curvature);
            clearance.push_back(std::min((node.clearance - options_.clearanceMargin) / radius, options_.clearanceCap));
        }
        if (options_.aggregateConstraints)
            return Eigen::Vector2d(aggregate(bend), aggregate(clearance));
        Eigen::VectorXd values(static_cast<int>(bend.size() + clearance.size()));
        for (std::size_t i = 0; i < bend.size(); ++i)
        {
            values[static_cast<int>(i)] = bend[i];
            values[static_cast<int>(bend.size() + i)] = clearance[i];
        }
        return values;
    }

    int LocalRefiner::constraintCount() const
    {
        return options_.aggregateConstraints ? 2 : 2 * rod_.nodeCount();
    }

    double LocalRefiner::violationOf(const Eigen::VectorXd &constraints)
    {
        // The worst node, not the sum: a sum rewards lifting many nodes off an obstacle while a few
        // dig deeper (e.g. a compressed cable buckling into an arch that still touches).
        double violation = 0.0;
        for (int j = 0; j < constraints.size(); ++j)
            violation = std::max(violation, -constraints[j]);  // −inf (failed solve) gives +inf
        return violation;
    }

    double LocalRefiner::objectiveValue(const Evaluation &evaluation, bool constrained) const
    {
        if (!evaluation.converged)
            return kInfinity;
        const ObjectiveParts &p = evaluation.parts;
        double f = weights_.length * p.length + weights_.clearance * p.clearanceIntegral;
        if (!constrained)
            f += weights_.bendRadius * p.bendViolation;
        return f;
    }

    const LocalRefiner::ArchivedState *LocalRefiner::nearest(const Eigen::VectorXd &z, double gravityFactor) const
    {
        const ArchivedState *best = nullptr;
        double bestDistance = kInfinity;
        for (const ArchivedState &entry : archive_)
        {
            const double dg = kGravityDistanceWeight * (entry.gravityFactor - gravityFactor);
            const double distance = (entry.z - z).squaredNorm() + dg * dg;
            if (distance < bestDistance)
            {
                bestDistance = distance;
                best = &entry;
            }
        }
        return best;
    }

    void LocalRefiner::archive(const Eigen::VectorXd &x, double gravityFactor)
    {
        ArchivedState entry{bounds().toScaled(x), gravityFactor, rod_.state()};
        if (archive_.size() < static_cast<std::size_t>(options_.archiveSize))
            archive_.push_back(std::move(entry));
        else
        {
            archive_[archiveNext_] = std::move(entry);
            archiveNext_ = (archiveNext_ + 1) % archive_.size();
        }
    }

    void LocalRefiner::solveAt(const Eigen::VectorXd &x, double gravityFactor, Evaluation &evaluation)
    {
        applyDesign(x);
        rod_.setGravity(gravityFactor * fullGravity_);
        const ArchivedState *start = nearest(bounds().toScaled(x), gravityFactor);
        ++innerSolves_;
        SolveReport report;
        if (start)
        {
            rod_.setState(start->state);
            report = solver_.solveWarm(rod_, stop_);
        }
        else
            report = solver_.solve(rod_, stop_);
        evaluation.converged = report.converged();
        if (report.stopped())
        {
            stopReason_ = report.stopReason;
            evaluation.constraints = Eigen::VectorXd::Constant(constraintCount(), -kInfinity);
            return;
        }
        if (!evaluation.converged)
        {
            ++failedSolves_;
            evaluation.constraints = Eigen::VectorXd::Constant(constraintCount(), -kInfinity);
            return;
        }
        archive(x, gravityFactor);
        evaluation.state = rod_.state();
        evaluation.results = rod_.results();
        evaluation.parts = objectiveParts(evaluation.results);
        evaluation.constraints = constraintValues(evaluation.results, gravityFactor);
    }

    const LocalRefiner::Evaluation &LocalRefiner::evaluate(const Eigen::VectorXd &x, double gravityFactor)
    {
        if (last_.gravityFactor == gravityFactor && last_.x.size() == x.size() && last_.x == x)
            return last_;
        Evaluation evaluation;
        evaluation.x = x;
        evaluation.gravityFactor = gravityFactor;
        solveAt(x, gravityFactor, evaluation);
        keepIfBest(evaluation);
        last_ = std::move(evaluation);
        return last_;
    }

    bool LocalRefiner::betterAtFullGravity(const Evaluation &a, const Evaluation &b) const
    {
        const double violationA = violationOf(a.constraints);
        const double violationB = violationOf(b.constraints);
        if (violationA != violationB)
            return violationA < violationB;
        return objectiveValue(a, constrained_) < objectiveValue(b, constrained_);
    }

    void LocalRefiner::keepIfBest(const Evaluation &evaluation)
    {
        if (evaluation.gravityFactor != 1.0 || !evaluation.converged)
            return;
        if (!bestFull_.converged || betterAtFullGravity(evaluation, bestFull_))
            bestFull_ = evaluation;
    }

    RefinedConfiguration LocalRefiner::configuration(const Evaluation &evaluation, const Eigen::VectorXd &x) const
    {
        RefinedConfiguration c;
        c.x = x;
        c.converged = evaluation.converged;
        c.f = objectiveValue(evaluation, false);
        if (!c.converged)
            return c;
        c.state = evaluation.state;
        c.results = evaluation.results;
        c.parts = evaluation.parts;
        c.minClearance = evaluation.results.minClearance;
        c.minBendRadius = evaluation.results.minBendRadius;
        c.contactEnergy = kJoulesPerNewtonMillimetre * evaluation.results.contactEnergy;
        c.feasible = c.minClearance >= 0.0 && c.minBendRadius >= options_.minBendRadius;
        return c;
    }

    Eigen::VectorXd LocalRefiner::betterStart(const Eigen::VectorXd &previous, const Eigen::VectorXd &initial,
                                              double gravityFactor, bool constrained)
    {
        if (previous == initial)
            return previous;
        const Evaluation &a = evaluate(initial, gravityFactor);
        const double violationInitial = violationOf(a.constraints);
        const double fInitial = objectiveValue(a, constrained);
        const Evaluation &b = evaluate(previous, gravityFactor);
        const double violationPrevious = violationOf(b.constraints);
        const bool initialWins = violationInitial != violationPrevious ? violationInitial < violationPrevious
                                                                        : fInitial < objectiveValue(b, constrained);
        return initialWins ? initial : previous;
    }

    void LocalRefiner::reset(const RefinementWeights &weights, const std::atomic<bool> *cancel, bool constrained)
    {
        weights_ = weights;
        archive_.clear();
        archiveNext_ = 0;
        last_ = Evaluation{};
        bestFull_ = Evaluation{};
        stop_ = StopToken::after(options_.timeLimit, cancel);
        stopReason_ = StopReason::None;
        constrained_ = constrained;
        innerSolves_ = failedSolves_ = evaluations_ = 0;
    }

    Eigen::VectorXd LocalRefiner::startDesign() const
    {
        Eigen::VectorXd x0(static_cast<int>(variables_.size()));
        for (std::size_t i = 0; i < variables_.size(); ++i)
            x0[static_cast<int>(i)] = variables_[i].read(rod_);
        return bounds().project(x0);
    }

    MinimizationProblem LocalRefiner::stageProblem(const Eigen::VectorXd &start, double gravityFactor)
    {
        MinimizationProblem problem;
        problem.bounds = bounds();
        problem.start = start;
        const bool constrained = constrained_;
        problem.objective = [this, gravityFactor, constrained](const Eigen::VectorXd &point) {
            ++evaluations_;
            return objectiveValue(evaluate(point, gravityFactor), constrained);
        };
        if (constrained)
        {
            problem.constraintCount = constraintCount();
            problem.constraints = [this, gravityFactor](const Eigen::VectorXd &point) {
                return evaluate(point, gravityFactor).constraints;
            };
        }
        else
            problem.violation = [this, gravityFactor](const Eigen::VectorXd &point) {
                return violationOf(evaluate(point, gravityFactor).constraints);
            };
        problem.stop = stop_;
        return problem;
    }

    Eigen::VectorXd LocalRefiner::rampGravity(Minimizer &minimizer, const Eigen::VectorXd &x0,
                                              std::vector<RefinementStage> &stages)
    {
        Eigen::VectorXd x = x0;
        for (int stage = 1; stage <= options_.gravityStages; ++stage)
        {
            if (stopReason_ == StopReason::None)
                stopReason_ = stop_.reason();
            if (stopReason_ != StopReason::None)
                break;
            const double factor = static_cast<double>(stage) / options_.gravityStages;
            // Nelder–Mead ranks feasibility-first and needs a good vertex to start from; Ipopt copes
            // with an infeasible start itself (and restarting it from x0 measured worse on three-tori).
            if (!constrained_)
                x = betterStart(x, x0, factor, constrained_);
            RefinementStage record{factor, minimizer.minimize(stageProblem(x, factor))};
            // A cancellation wins over a time limit, as in StopToken::reason.
            if (record.minimizer.stopReason == StopReason::Cancelled || stopReason_ == StopReason::None)
                stopReason_ = record.minimizer.stopReason;
            if (std::isfinite(record.minimizer.f))
                x = record.minimizer.x;
            stages.push_back(std::move(record));
        }
        return x;
    }

    const LocalRefiner::Evaluation &LocalRefiner::optimumAtFullGravity(Eigen::VectorXd &x, const Eigen::VectorXd &x0)
    {
        if (stopReason_ == StopReason::None)
            evaluate(x, 1.0);
        if (stopReason_ == StopReason::None)
            return last_;
        x = bestFull_.converged ? bestFull_.x : x0;
        return bestFull_;  // not converged (Evaluation{}) when no full-gravity solve finished
    }

    void LocalRefiner::leaveRodIn(const Eigen::VectorXd &x, const Evaluation &optimum)
    {
        applyDesign(x);
        rod_.setGravity(fullGravity_);
        if (optimum.converged)
            rod_.setState(optimum.state);
    }

    RefinementResult LocalRefiner::refine(Minimizer &minimizer, const RefinementWeights &weights,
                                          const std::atomic<bool> *cancel)
    {
        weights.validate();
        const auto begin = std::chrono::steady_clock::now();
        reset(weights, cancel, minimizer.supportsConstraints());
        const Eigen::VectorXd x0 = startDesign();

        RefinementResult result;
        result.optimizer = minimizer.name();
        // q: a cold solve (the solver ramps gravity itself) at the start design and full gravity.
        result.before = configuration(evaluate(x0, 1.0), x0);
        Eigen::VectorXd x = rampGravity(minimizer, x0, result.stages);
        const Evaluation &optimum = optimumAtFullGravity(x, x0);
        result.after = configuration(optimum, x);
        result.stopReason = stopReason_;
        // Leave the rod in q(x*): the last solve may have been at another point (cache hit).
        leaveRodIn(x, optimum);
        result.evaluations = evaluations_;
        result.innerSolves = innerSolves_;
        result.failedSolves = failedSolves_;
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        return result;
    }
}  // namespace flexroute
