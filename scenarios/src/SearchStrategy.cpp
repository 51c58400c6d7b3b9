#include "flexroute/scenarios/Scenario.h"

namespace flexroute
{
    namespace
    {
        struct StrategyName
        {
            SearchStrategy strategy;
            const char *name;
        };
        constexpr StrategyName kStrategyNames[] = {{SearchStrategy::Dijkstra, "dijkstra"},
                                                   {SearchStrategy::BiDijkstra, "bidijkstra"},
                                                   {SearchStrategy::AStarEuclid, "astar-euclid"},
                                                   {SearchStrategy::AStarSweep, "astar-sweep"},
                                                   {SearchStrategy::BiAStar, "bi-astar"}};
    }  // namespace

    std::optional<SearchStrategy> parseSearchStrategy(const std::string &name)
    {
        for (const auto &entry : kStrategyNames)
            if (name == entry.name)
                return entry.strategy;
        return std::nullopt;
    }

    const char *toString(SearchStrategy strategy)
    {
        for (const auto &entry : kStrategyNames)
            if (strategy == entry.strategy)
                return entry.name;
        return "unknown";
    }
}  // namespace flexroute
