#include "flexroute/rod/SolveReport.h"

namespace flexroute
{
    const char *toString(SolveStatus status)
    {
        switch (status)
        {
            case SolveStatus::Converged:
                return "converged";
            case SolveStatus::MaxIterations:
                return "max-iterations";
            case SolveStatus::LineSearchFailed:
                return "line-search-failed";
            case SolveStatus::ContinuationFailed:
                return "continuation-failed";
            case SolveStatus::Cancelled:
                return "cancelled";
            case SolveStatus::TimeLimit:
                return "time-limit";
        }
        return "unknown";
    }
}  // namespace flexroute
