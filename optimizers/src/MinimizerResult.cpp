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
                return "evaluation-budget";
            case Termination::IterationLimit:
                return "iteration-limit";
            case Termination::Infeasible:
                return "infeasible";
            case Termination::Cancelled:
                return "cancelled";
            case Termination::TimeLimit:
                return "time-limit";
            case Termination::Failed:
                break;
        }
        return "failed";
    }
}  // namespace flexroute
