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

    const char *toString(NoRouteProof proof)
    {
        switch (proof)
        {
            case NoRouteProof::None:
                return "none";
            case NoRouteProof::NoFreeTube:
                return "no_free_tube";
            case NoRouteProof::RoadmapExhausted:
                return "roadmap_exhausted";
            case NoRouteProof::TimeLimit:
                return "time_limit";
            case NoRouteProof::MemoryLimit:
                return "memory_limit";
        }
        return "unknown";
    }

    std::optional<NoRouteProof> parseNoRouteProof(const std::string &text)
    {
        for (NoRouteProof proof : {NoRouteProof::None, NoRouteProof::NoFreeTube, NoRouteProof::RoadmapExhausted,
                                   NoRouteProof::TimeLimit, NoRouteProof::MemoryLimit})
            if (text == toString(proof))
                return proof;
        return std::nullopt;
    }
}  // namespace flexroute
