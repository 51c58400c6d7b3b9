#ifndef FLEXROUTE_OPTIMIZERS_MINIMIZERRESULT_H
#define FLEXROUTE_OPTIMIZERS_MINIMIZERRESULT_H

#include <string>

#include <Eigen/Core>

#include "flexroute/common/StopToken.h"

namespace flexroute
{
    /** \brief Why an outer optimiser stopped. */
    enum class Termination
    {
        Converged,         ///< the optimiser's convergence test holds
        EvaluationBudget,  ///< the budget of objective evaluations ran out
        IterationLimit,    ///< the iteration limit ran out
        Infeasible,        ///< the constraints could not be satisfied (constrained optimisers)
        Failed,            ///< no finite objective value, or the optimiser gave up otherwise
        Stopped            ///< MinimizationProblem::stop asked to stop (MinimizerResult::stopReason says why)
    };

    /** \brief "converged", "evaluation_budget", "iteration_limit", "infeasible", "failed" or "stopped". */
    const char *toString(Termination termination);

    /** \brief What a Minimizer returns: the best point found and how it got there. */
    struct MinimizerResult
    {
        Eigen::VectorXd x;                    ///< best point (inside the box)
        double f{0.0};                        ///< objective at x (+inf if no finite value was found)
        Eigen::VectorXd g;                    ///< constraints at x (empty without constraints)
        int evaluations{0};                   ///< objective evaluations (finite-difference ones included)
        int iterations{0};                    ///< optimiser iterations
        Termination termination{Termination::Failed};
        StopReason stopReason{StopReason::None};  ///< Cancelled or TimeLimit when termination is Stopped, else None
        std::string message;                  ///< one line on how it ended
        int derivativeTestErrors{-1};         ///< Ipopt derivative checker errors; -1 when not run
    };

    /** \brief toString(result.termination), with the stop reason when Stopped: "stopped (time_limit)". */
    std::string terminationText(const MinimizerResult &result);
}  // namespace flexroute

#endif
