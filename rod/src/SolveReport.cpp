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
                return "max_iterations";
            case SolveStatus::LineSearchFailed:
                return "line_search_failed";
            case SolveStatus::ContinuationFailed:
                return "continuation_failed";
            case SolveStatus::Stopped:
                return "stopped";
        }
        return "unknown";
    }
}  // namespace flexroute
