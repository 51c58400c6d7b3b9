#include "flexroute/optimizers/MinimizerResult.h"

namespace flexroute
{
    const char *toString(Termination termination)
    {
        switch (termination)
        {
            case Termination::Converged:
                return "converged";
            case Termination::EvaluationBudget:
                return "evaluation_budget";
            case Termination::IterationLimit:
                return "iteration_limit";
            case Termination::Infeasible:
                return "infeasible";
            case Termination::Stopped:
                return "stopped";
            case Termination::Failed:
                break;
        }
        return "failed";
    }

    std::string terminationText(const MinimizerResult &result)
    {
        if (result.termination != Termination::Stopped)
            return toString(result.termination);
        return std::string(toString(result.termination)) + " (" + toString(result.stopReason) + ")";
    }
}  // namespace flexroute
