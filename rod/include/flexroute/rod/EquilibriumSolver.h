#ifndef FLEXROUTE_ROD_EQUILIBRIUMSOLVER_H
#define FLEXROUTE_ROD_EQUILIBRIUMSOLVER_H

#include <Eigen/SparseCholesky>

#include "flexroute/rod/BandedHessian.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/SolveReport.h"
#include "flexroute/common/StopToken.h"

namespace flexroute
{
    /** \brief Settings of the equilibrium solver (defaults suit rods of 20–400 elements). */
    struct SolverOptions
    {
        double tolerance{1e-9};          ///< converged when the relative residual is below this
        double stageTolerance{1e-5};     ///< residual of intermediate continuation stages
        int maxIterations{300};          ///< Newton steps per solve, all stages together
        int maxStageIterations{40};      ///< Newton steps per continuation stage
        int continuationSteps{2};        ///< initial gravity increments of a cold start (1/steps each)
        double minLoadIncrement{1.0 / 512.0};  ///< smallest increment before giving up
        double maxRotationStep{0.5};     ///< |δθ| limit per edge [rad]
        double maxTranslationStep{0.1};  ///< |δφ| limit per node as a fraction of the rod's rest length
        double armijo{1e-4};             ///< sufficient-decrease constant
        int maxBacktracks{40};           ///< step halvings per line search
        bool coldFallback{true};         ///< a failed warm solve retries cold

        /** \brief \throws InvalidArgument naming the first out-of-range field. */
        void validate() const;
    };

    /** \brief Static equilibrium δ(W + W^C) = 0 of a CosseratRod by modified Newton (paper §4.1–4.2).

        Each step assembles the analytic gradient and the block-banded Hessian, factorises it with
        Eigen::SimplicialLDLT (natural ordering, the pattern analysed once per DOF count), shifts the
        diagonal (H_ii += μ max(|H_ii|, ε), μ from a tenth of the last step's shift up by 4×) while a
        pivot is <= 0 or the step is not a descent direction; at an indefinite Hessian it adds a
        direction of negative curvature z = L⁻ᵀe_k of the most negative pivot d_k (so that a rod past a
        buckling load leaves the unstable branch quickly), limits the step (|δθ| <= 0.5 rad, |δφ| <= 0.1 L), and backtracks until the Armijo
        condition holds. Near convergence, when the predicted decrease is below round-off
        (1e-12 (1 + |W|)), a full step is accepted if it lowers the residual. A cold solve ramps gravity
        from 0 to g in adaptive increments; a warm solve starts from the rod's state at full load.

        Positions are absolute coordinates, so forces carry round-off of ε·EA·|φ|/h per edge; the
        solver accepts as converged a residual below that floor (CosseratRod::roundoffForce, times
        2 sqrt(N) / F) once a Newton step has been taken from within 100× the floor, or when a line
        search fails within 10× the floor.

        The residual is |g| / F with the rotational gradient divided by the element length (moment →
        force) and F = max(weight, EI / L²). The solver writes the result into the rod's state only
        when it is finite; it never returns NaN. Not thread-safe (it reuses its factorisation).

        Both solves poll a StopToken before every Newton step and line-search trial: when it asks to
        stop, the solve ends at once with status Cancelled or TimeLimit (no cold fallback), and the rod
        keeps its last converged state, as after any failure. */
    class EquilibriumSolver
    {
    public:
        /** \brief \throws InvalidArgument if the options are invalid. */
        explicit EquilibriumSolver(SolverOptions options = {});

        const SolverOptions &options() const { return options_; }

        /** \brief Cold solve: from rod.initialState() with gravity continuation 0 → g; ends early
            when \e stop asks (see the class comment). */
        SolveReport solve(CosseratRod &rod, const StopToken &stop = {});

        /** \brief Warm solve: from rod.state() at full gravity (falls back to a cold solve on failure
            when options().coldFallback, unless \e stop asked to stop). */
        SolveReport solveWarm(CosseratRod &rod, const StopToken &stop = {});

        /** \brief The relative residual of \e state (see the class comment). */
        static double residual(const CosseratRod &rod, const Eigen::VectorXd &gradient);

        /** \brief The round-off floor of the relative residual at \e state (see the class comment). */
        static double roundoffResidual(const CosseratRod &rod, const RodState &state);

    private:
        using Factorization = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>;

        bool newton(const CosseratRod &rod, RodState &state, double loadFactor, double tolerance, int maxIterations,
                    const StopToken &stop, SolveReport &report);
        bool newtonStep(const CosseratRod &rod, const Eigen::VectorXd &gradient, Eigen::VectorXd &step,
                        SolveReport &report);
        Eigen::VectorXd negativeCurvature(const CosseratRod &rod, const Eigen::VectorXd &gradient) const;
        void limitStep(const CosseratRod &rod, Eigen::VectorXd &step) const;
        void finish(CosseratRod &rod, const RodState &state, double loadFactor, SolveReport &report) const;

        SolverOptions options_;
        BandedHessian hessian_;
        Factorization factorization_;
        int analysedSize_{-1};
        double lastShift_{0.0};  // shift of the previous step: the next one starts near it
    };
}  // namespace flexroute

#endif
