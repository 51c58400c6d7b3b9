#include "flexroute/result/ResultStatus.h"

namespace flexroute
{
    const char *toString(ResultStatus status)
    {
        switch (status)
        {
        case ResultStatus::Solved: return "solved";
        case ResultStatus::NoRoute: return "no_route";
        case ResultStatus::Error: return "error";
        }
        return "error";
    }
}  // namespace flexroute
