#ifndef FLEXROUTE_ROD_EQUILIBRIUMSOLVER_H
#define FLEXROUTE_ROD_EQUILIBRIUMSOLVER_H

#include "flexroute/rod/BandedCholesky.h"
#include "flexroute/rod/BandedHessian.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/SolveReport.h"
#include "flexroute/common/StopToken.h"

namespace flexroute
{
    /** \brief Settings of the equilibrium solver (the defaults suit rods of 10–1000 elements, any
        material: EA h²/EI from 1e-2 to 1e6). */
    struct SolverOptions
    {
        double tolerance{1e-9};          ///< converged when the relative residual is below this
        double stageTolerance{1e-5};     ///< residual of intermediate continuation stages
        int maxIterations{500};          ///< trust-region steps per solve, all stages together
        int maxStageIterations{200};     ///< trust-region steps per continuation stage
        int continuationSteps{1};        ///< initial load increments of a cold start (1/steps each; 1 = none)
        double minLoadIncrement{0.25};         ///< smallest load increment before giving up
        double initialTrustRadius{0.5};  ///< [rad], in the rotation norm (see EquilibriumSolver)
        double maxTrustRadius{8.0};      ///< [rad]
        int maxRelaxIterations{30};      ///< Newton steps of one position relaxation (with contact)
        bool coldFallback{true};         ///< a failed warm solve retries cold

        /** \brief \throws InvalidArgument naming the first out-of-range field. */
        void validate() const;
    };

    /** \brief Static equilibrium δ(W + W^C) = 0 of a CosseratRod by a trust-region Newton method on the
        exact Hessian, reduced to the rotations by relaxing the positions (docs/rod.md, "Solver").

        Every iterate has its node positions relaxed: with the rotations fixed, the energy is a convex
        function of the positions (quadratic without contact), minimised exactly by a block-tridiagonal
        Newton solve. The stiff stretch and shear forces are then the ones equilibrium demands, never
        round-off of EA times a strain error, and a Newton step on the full banded Hessian is the
        Newton step of the reduced energy W(θ) = min_φ W(φ, θ) (its Hessian is the Schur complement).
        Its conditioning is that of bending: it does not grow with EA h²/EI.

        The step solves the trust-region problem min gᵀs + ½ sᵀHs, ‖Ds‖ <= Δ by Moré–Sorensen:
        Cholesky factorisations (BandedCholesky) of H + λD², λ >= 0 by Newton's method on the secular
        equation; D² weighs each rotation block by its length over the rod's length (so that ‖Ds‖ is
        the length-weighted RMS rotation, mesh independent) and the positions by 0 (they follow). When
        H is indefinite and the step stays inside (the hard case, e.g. a twisted straight rod past
        its buckling twist, whose gradient has no component along the buckling mode) a direction of
        negative curvature from the failed factorisation is added up to the boundary. A trial point is
        CosseratRod::update() (edges turn, each span closed by turning, not stretching) with the
        positions relaxed; ρ = actual / predicted decrease accepts it (ρ > 1e-4) and sets Δ
        (ρ < 1/4: Δ = ‖Ds‖/4; ρ > 3/4 at the boundary: 2Δ). Near convergence, when the predicted
        decrease is below round-off (1e-12 (1 + |W|)), a step is accepted if it lowers the residual.

        The residual is |g| / F with the rotational gradient divided by the element length (moment →
        force) and F = max(loads, EI / L²) (CosseratRod::loadScale). Positions are absolute
        coordinates, so forces carry round-off of ε·EA·|φ|/h per edge; the solver accepts as converged
        a residual below that floor (CosseratRod::roundoffForce, times 2 sqrt(N) / F) once a step has
        been taken from within 100× the floor, or when a step fails within 10× the floor.

        A cold solve starts from rod.initialState(), made consistent with the holds, at full load
        (continuationSteps = 1; more ramp the load in stages); a warm solve starts from rod.state().
        The solver writes the result into the rod's state only when it is finite; it never returns
        NaN. Not thread-safe (it reuses its factorisation). Both solves poll a StopToken before every
        evaluation of the energy: when it asks to stop, the solve ends at once with status Cancelled or
        TimeLimit (no cold fallback), and the rod keeps its last converged state, as after any failure.
        A rod with no held position (both ends free, no node hold) is rejected (no equilibrium). */
    class EquilibriumSolver
    {
    public:
        /** \brief \throws InvalidArgument if the options are invalid. */
        explicit EquilibriumSolver(SolverOptions options = {});

        const SolverOptions &options() const { return options_; }

        /** \brief Cold solve from rod.initialState(); ends early when \e stop asks (see the class comment). */
        SolveReport solve(CosseratRod &rod, const StopToken &stop = {});

        /** \brief Warm solve: from rod.state() at full load (falls back to a cold solve on failure
            when options().coldFallback, unless \e stop asked to stop). */
        SolveReport solveWarm(CosseratRod &rod, const StopToken &stop = {});

        /** \brief The relative residual of \e gradient (see the class comment). */
        static double residual(const CosseratRod &rod, const Eigen::VectorXd &gradient);

        /** \brief The round-off floor of the relative residual at \e state (see the class comment). */
        static double roundoffResidual(const CosseratRod &rod, const RodState &state);

    private:
        bool newton(const CosseratRod &rod, RodState &state, double loadFactor, double tolerance, int maxIterations,
                    const StopToken &stop, SolveReport &report);
        bool relax(const CosseratRod &rod, RodState &state, double loadFactor, double tolerance, const StopToken &stop,
                   SolveReport &report, double &positionEnergy);
        bool trialEnergy(const CosseratRod &rod, RodState &trial, double loadFactor, double tolerance,
                         const StopToken &stop, SolveReport &report, double &energy);
        bool trustRegionStep(const Eigen::VectorXd &gradient, const Eigen::VectorXd &weights, double radius,
                             Eigen::VectorXd &step, SolveReport &report);
        bool recordConverged(const EnergyParts &parts, double residual);
        void finish(CosseratRod &rod, const RodState &state, double loadFactor, SolveReport &report,
                    bool solvedState) const;

        SolverOptions options_;
        BandedHessian hessian_;
        BandedHessian positionHessian_{1, 1};
        BandedHessian trialPositionHessian_{1, 1};
        BandedCholesky factor_;
        BandedCholesky positionFactor_;
        double lastLambda_{0.0};  // λ of the previous step: a start for the next one
        EnergyParts finalParts_;  // energy and residual of the state the last Newton solve converged on
        double finalResidual_{0.0};
    };
}  // namespace flexroute

#endif
