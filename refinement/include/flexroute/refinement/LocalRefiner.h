#ifndef FLEXROUTE_REFINEMENT_LOCALREFINER_H
#define FLEXROUTE_REFINEMENT_LOCALREFINER_H

#include <atomic>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"
#include "flexroute/optimizers/Minimizer.h"
#include "flexroute/refinement/RefinementResult.h"
#include "flexroute/common/StopToken.h"

namespace flexroute
{
    /** \brief The clearance cost field φ at a point [mm] (paper Eq. 9, e.g. 1 / (1 + dist²)). */
    using ClearanceCost = std::function<double(const Eigen::Vector3d &)>;

    /** \brief Cost weights of the refinement objective (paper Eq. 23; the same w_L, w_φ as routing). */
    struct RefinementWeights
    {
        double length{1.0};      ///< w_L, per mm of deformed centre-line
        double clearance{0.0};   ///< w_φ, per mm of ∫ φ ds
        double bendRadius{1.0};  ///< w_r, per mm³ of ∫ min(0, r − r_min)² ds (Nelder–Mead only)

        /** \brief \throws InvalidArgument if a weight is negative or not finite. */
        void validate() const;
    };

    /** \brief Settings of LocalRefiner. Lengths in mm. */
    struct LocalRefinerOptions
    {
        double minBendRadius{0.0};       ///< r_min [mm]; 0 disables the bend requirement
        double lengthScaleLower{0.95};   ///< box of λ (inside the rod's [0.5, 2])
        double lengthScaleUpper{1.10};
        double lengthScaleStep{0.02};    ///< scale of λ: a change the shape is clearly sensitive to
        double twistLimit{3.14159265358979323846};  ///< twists in [−limit, limit] [rad]
        double twistStep{0.78539816339744830962};   ///< scale of a twist (π/4)
        int gravityStages{3};            ///< gravity g·k/K for k = 1..K, one optimiser run each (§4.3)
        /** Clearance the constraints ask for at the rod nodes [mm]: c_i >= margin. The deformed
            centre-line between two nodes can come closer to a convex obstacle than its ends (by about
            h² / 8R for element length h and curvature radius R of the surface), and reported samples
            are judged there too. */
        double clearanceMargin{0.0};
        /** Relative slack of the bend constraint in the intermediate gravity stages (g·k/K, k < K):
            r_i >= r_min (1 − slack) there, r_i >= r_min at full gravity. A route whose arcs lie
            exactly at r_min can bend slightly tighter than r_min under part of its weight although
            its fully loaded shape is within the limit; the ramp only has to steer towards it. */
        double bendRadiusSlack{0.0};
        /** Aggregate the node constraints into two KS functions (bend, clearance) instead of one
            constraint per node and requirement. KS is a lower bound of the minimum by up to
            log(N) / ρ, so it is conservative: on a route with many nodes at r_min the bend KS is
            negative although every node satisfies the limit (see docs/refinement.md). */
        bool aggregateConstraints{false};
        double ksSharpness{100.0};       ///< ρ of the KS aggregate −(1/ρ) log Σ exp(−ρ v_i) (v normalised)
        double clearanceCap{10.0};       ///< normalised clearances above this count as this
        int archiveSize{64};             ///< converged states kept for warm starts
        /** Wall-time limit of one refine() call [s], > 0; +inf (the default) = none. When it runs out,
            refine() ends at once with the best full-gravity configuration found so far (see
            LocalRefiner::refine). */
        double timeLimit{std::numeric_limits<double>::infinity()};
        SolverOptions solver;            ///< inner equilibrium solves

        /** \brief \throws InvalidArgument naming the first out-of-range field. */
        void validate() const;
    };

    /** \brief LocalRefiner (paper §4.2–4.3): tunes design variables x — by default the length scale λ
        and the twists at Q_S and Q_G — so that the deformed equilibrium q(x) of a clamped rod under
        gravity is collision-free and within its bend limit, and good with respect to the cost π.

        Objective (Eq. 23), on the deformed centre-line with node cells ds_i (half the neighbouring
        chords): f = w_L Σ ds_i + w_φ Σ φ(p_i) ds_i + w_r Σ min(0, r_i − r_min)² ds_i.
        The requirements are, per node i, 1 − r_min (1 − slack) κ_i >= 0 (bend; slack only below full
        gravity) and
        min((c_i − margin) / radius, cap) >= 0 (clearance c_i of the deformed configuration), or their
        two KS aggregates (LocalRefinerOptions::aggregateConstraints).
        With a Minimizer that supports constraints (Ipopt) the bend term of f is dropped and the
        requirements are constraints. Otherwise (Nelder–Mead) f keeps the bend term and the problem
        carries the violation v = Σ max(0, −g) of the same requirements, by which Nelder–Mead ranks
        points feasibility-first: Eq. 23 has no contact term, and without this a design in contact
        could beat every collision-free one.

        Gravity is ramped: the optimiser runs once per stage with gravity g·k/K, each stage starting
        from the previous optimum (Ipopt) or, for Nelder–Mead, from the previous optimum or the start
        design, whichever is better at this stage's gravity (smaller violation first, then smaller f);
        the last stage is at full g. Every inner solve is warm-started from the archived converged state nearest in (scaled x, gravity); a solve that does not converge
        costs +inf (and violates the constraints). The rod is left in the state of q(x*) with full
        gravity and the design x*. Deterministic; not thread-safe (it drives the rod it holds). */
    class LocalRefiner
    {
    public:
        /** \brief How one design variable acts on the rod. */
        struct Variable
        {
            std::string name;
            double lower{0.0};
            double upper{0.0};
            double scale{1.0};
            std::function<double(const CosseratRod &)> read;       ///< its current value
            std::function<void(CosseratRod &, double)> apply;      ///< sets it
        };

        /** \brief \e rod: clamped at both ends with its contact field and full gravity set; it must
            outlive the refiner. \e clearanceCost may be empty (φ = 0). Registers λ, twist at Q_S and
            twist at Q_G. \throws InvalidArgument if the options are invalid or an end is free. */
        LocalRefiner(CosseratRod &rod, ClearanceCost clearanceCost, LocalRefinerOptions options = {});

        /** \brief Adds a design variable after the default ones. \throws InvalidArgument if the box is
            empty, the scale is not > 0 or a function is missing. */
        void addVariable(Variable variable);

        const std::vector<Variable> &variables() const { return variables_; }
        const LocalRefinerOptions &options() const { return options_; }

        /** \brief Refines from the rod's current design values (projected into the box).

            Stops early when \e *cancel becomes true (\e cancel may be null) or options().timeLimit
            runs out: the flag and the deadline reach every inner solve and every optimiser
            evaluation, so refine() returns within one Newton iteration or line-search trial. The
            result then says why (RefinementResult::stopReason); \e after is the best configuration
            at full gravity evaluated so far (feasibility first, then the objective: the start design q
            when no later full-gravity solve had finished, not converged when not even q had), and
            the rod is left in it.
            \throws InvalidArgument if the weights are invalid. */
        RefinementResult refine(Minimizer &minimizer, const RefinementWeights &weights,
                                const std::atomic<bool> *cancel = nullptr);

        /** \brief Objective parts of the rod's current configuration (no solve). */
        ObjectiveParts objectiveParts(const RodResults &results) const;

    private:
        struct ArchivedState
        {
            Eigen::VectorXd z;
            double gravityFactor{1.0};
            RodState state;
        };
        struct Evaluation
        {
            Eigen::VectorXd x;
            double gravityFactor{-1.0};
            bool converged{false};
            RodState state;
            RodResults results;
            ObjectiveParts parts;
            Eigen::VectorXd constraints;
        };

        /** Steps of refine(): clear the state of the previous call; the start design x0 (projected into
            the box); the optimiser once per gravity stage; q(x*) at full gravity (after a stop the best
            full-gravity configuration seen, without another solve; \e x becomes its design); the rod
            left in it. */
        void reset(const RefinementWeights &weights, const std::atomic<bool> *cancel, bool constrained);
        Eigen::VectorXd startDesign() const;
        Eigen::VectorXd rampGravity(Minimizer &minimizer, const Eigen::VectorXd &x0,
                                    std::vector<RefinementStage> &stages);
        MinimizationProblem stageProblem(const Eigen::VectorXd &start, double gravityFactor);
        const Evaluation &optimumAtFullGravity(Eigen::VectorXd &x, const Eigen::VectorXd &x0);
        void leaveRodIn(const Eigen::VectorXd &x, const Evaluation &optimum);

        const Evaluation &evaluate(const Eigen::VectorXd &x, double gravityFactor);
        void keepIfBest(const Evaluation &evaluation);
        bool betterAtFullGravity(const Evaluation &a, const Evaluation &b) const;
        void solveAt(const Eigen::VectorXd &x, double gravityFactor, Evaluation &evaluation);
        void archive(const Eigen::VectorXd &x, double gravityFactor);
        const ArchivedState *nearest(const Eigen::VectorXd &z, double gravityFactor) const;
        Eigen::VectorXd constraintValues(const RodResults &results, double gravityFactor) const;
        int constraintCount() const;
        Eigen::VectorXd betterStart(const Eigen::VectorXd &previous, const Eigen::VectorXd &initial,
                                    double gravityFactor, bool constrained);
        static double violationOf(const Eigen::VectorXd &constraints);
        double objectiveValue(const Evaluation &evaluation, bool constrained) const;
        BoxBounds bounds() const;
        void applyDesign(const Eigen::VectorXd &x);
        double aggregate(const std::vector<double> &values) const;
        RefinedConfiguration configuration(const Evaluation &evaluation, const Eigen::VectorXd &x) const;

        CosseratRod &rod_;
        ClearanceCost clearanceCost_;
        LocalRefinerOptions options_;
        std::vector<Variable> variables_;
        EquilibriumSolver solver_;
        Eigen::Vector3d fullGravity_;
        RefinementWeights weights_;
        std::vector<ArchivedState> archive_;
        std::size_t archiveNext_{0};
        Evaluation last_;
        StopToken stop_;
        StopReason stopReason_{StopReason::None};  // why a solve or a minimiser was stopped
        bool constrained_{false};
        Evaluation bestFull_;  // best converged full-gravity evaluation of this refine() call
        int innerSolves_{0};
        int failedSolves_{0};
        int evaluations_{0};
    };
}  // namespace flexroute

#endif
