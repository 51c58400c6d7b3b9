#ifndef FLEXROUTE_RESULT_ROUTESTATS_H
#define FLEXROUTE_RESULT_ROUTESTATS_H

#include <cstdint>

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
    };
}  // namespace flexroute

#endif
