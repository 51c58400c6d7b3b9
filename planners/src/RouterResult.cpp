#include "flexroute/planners/RouterResult.h"

namespace flexroute
{
    const char *toString(RouterStatus status)
    {
        switch (status)
        {
            case RouterStatus::Solved:
                return "solved";
            case RouterStatus::NoRoute:
                return "no_route";
            case RouterStatus::TimeLimit:
                return "time_limit";
            case RouterStatus::MemoryLimit:
                return "memory_limit";
            case RouterStatus::Cancelled:
                return "cancelled";
        }
        return "unknown";
    }
}  // namespace flexroute
