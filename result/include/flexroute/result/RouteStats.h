#ifndef FLEXROUTE_RESULT_ROUTESTATS_H
#define FLEXROUTE_RESULT_ROUTESTATS_H

#include <cstdint>
#include <optional>

#include "flexroute/planners/RouterResult.h"
#include "flexroute/scenarios/Scenario.h"

namespace flexroute
{
    /** \brief The `stats` of a component's result: the search statistics of the paper's Table 1 and
        the wall time of each phase. */
    struct RouteStats
    {
        /** \brief `stats.time` [s]. */
        struct Times
        {
            double prepare{0.0};  ///< world preparation and the router's grids, stencil, port connections
            double sweep{0.0};    ///< the R³ sweep
            double search{0.0};   ///< all roadmap searches
            double refine{0.0};   ///< all refinement
            double total{0.0};    ///< the whole run up to the result
        };

        /** \brief `stats.polish`: the grid search's route before polishing, what polishing did and
            its time (present when polishing ran; `nominal` is then the polished route, or the grid
            route when nothing beat it). */
        struct Polish
        {
            double gridLength{0.0};   ///< `grid_length` [mm]
            double gridCost{0.0};     ///< `grid_cost`, Eq. 12
            int gridBends{0};         ///< `grid_bends`
            double time{0.0};         ///< `time` [s]
            bool improved{false};     ///< extra key `improved`: the polished route replaced the grid route
            int shortcuts{0};         ///< extra key
            int removedCorners{0};    ///< extra key `removed_corners`
            int radiusChanges{0};     ///< extra key `radius_changes`
            int optimizations{0};     ///< extra key: corner optimisations accepted
            int optimizerIterations{0};  ///< extra key `optimizer_iterations`: Ipopt iterations of all runs
        };

        SearchStrategy strategy{SearchStrategy::AStarSweep};
        bool sweep{true};
        std::uint64_t heapExtractions{0};      ///< N_E
        std::uint64_t heapSize{0};             ///< N_I at termination
        std::uint64_t roadmapNodes{0};
        std::uint64_t edgesChecked{0};
        std::uint64_t collidingExtractions{0}; ///< extra key
        std::uint64_t routeNodes{0};           ///< extra key
        double exclusionFactor{0.0};           ///< μ of the successful search (extra key)
        /** \brief `stats.proof` (docs/route.md, "Additions"): what a no_route answer rests on; written
            only when it is not None, optional when read. */
        NoRouteProof proof{NoRouteProof::None};
        Times time;
        std::optional<Polish> polish;          ///< `stats.polish`, when polishing ran
    };
}  // namespace flexroute

#endif
