#ifndef FLEXROUTE_OPTIMIZERS_NELDERMEAD_H
#define FLEXROUTE_OPTIMIZERS_NELDERMEAD_H

#include "flexroute/optimizers/Minimizer.h"

namespace flexroute
{
    /** \brief Settings of NelderMead (all in scaled variables z = x / scale). */
    struct NelderMeadOptions
    {
        double initialStep{1.0};       ///< edge of the initial simplex along each scaled axis
        double xTolerance{1e-6};       ///< converged when max_i |z_i − z_best|_∞ <= xTolerance ...
        double fTolerance{1e-10};      ///< ... and f_worst − f_best <= fTolerance (1 + |f_best|)
        int maxEvaluations{2000};      ///< objective evaluations over both runs
        bool adaptive{true};           ///< Gao & Han (2012) coefficients for n >= 2, else Lagarias et al.
        bool restart{true};            ///< restart once from the best point after convergence
        /** Third stop: a run ends when the best vertex has not improved (its violation did not fall
            and f did not fall by more than fTolerance (1 + |f|)) for this many iterations; 0 = off. */
        int stallIterations{0};

        /** \brief \throws InvalidArgument naming the first out-of-range field. */
        void validate() const;
    };

    /** \brief The Nelder–Mead simplex method as in Lagarias et al. (1998), with the adaptive
        coefficients of Gao & Han (2012): reflection 1, expansion 1 + 2/n, contraction 0.75 − 1/(2n),
        shrink 1 − 1/n (n >= 2; n = 1 uses 1, 2, 0.5, 0.5).

        Works in scaled variables; every trial point is projected onto the box. An evaluation that
        returns +inf or NaN (a failed inner solve) counts as +inf, so such points are never accepted
        over finite ones. With MinimizationProblem::violation set, points are ordered feasibility-first
        (a smaller violation wins, f decides among equal violations; Deb 2000) wherever the method
        compares values; otherwise by f alone. A run stops when both the simplex size and the spread
        of values (violations and f) are small, or when the best vertex has stalled for
        stallIterations iterations (if > 0); then it restarts once with a fresh simplex around the
        best point. The evaluation budget is a hard cap over both runs. MinimizationProblem::stop is
        polled around every evaluation; when it asks, the search returns its best vertex so far at once
        (termination Cancelled or TimeLimit).
        Ties are broken by the Lagarias rules (a new point goes after the old ones of equal value), so
        the run is deterministic. */
    class NelderMead : public Minimizer
    {
    public:
        /** \brief \throws InvalidArgument if the options are invalid. */
        explicit NelderMead(NelderMeadOptions options = {});

        const NelderMeadOptions &options() const { return options_; }

        MinimizerResult minimize(const MinimizationProblem &problem) override;
        bool supportsConstraints() const override { return false; }
        std::string name() const override { return "nelder-mead"; }

    private:
        NelderMeadOptions options_;
    };
}  // namespace flexroute

#endif
