#ifndef FLEXROUTE_PLANNERS_NOMINALROUTER_H
#define FLEXROUTE_PLANNERS_NOMINALROUTER_H

#include <atomic>
#include <memory>

#include "flexroute/planners/Roadmap.h"
#include "flexroute/planners/RouterResult.h"
#include "flexroute/planners/RouteRequest.h"
#include "flexroute/planners/RoutingEnvironment.h"
#include "flexroute/planners/Sweep.h"
#include "flexroute/scenarios/RoutingSettings.h"

namespace flexroute
{
    /** \brief The NominalRouter of Hermansson et al. (2016), Algorithm 1: a resolution-complete search
        of the routing roadmap over R³×S² for the cheapest route (Eq. 12) between two ports.

        solve() runs these steps (each a function of its own in NominalRouter.cpp):
        1. Preparation: the spatial and directional grids, the stencil E_0 and the exact port
           connections (Roadmap).
        2. The R³ sweep (Sweep) when the exclusion is on or the strategy's heuristic needs π_S / π_G.
        3. With the exclusion, the μ loop of Algorithm 1: searches on V_μ (Eq. 13) for
           μ = exclusionStart, +exclusionStep, ... until a route is found or a search excluded no
           node with finite π_SG. Without it: one search on the whole roadmap. With
           exclusionRefinement, a route dearer than the budget (1 + μ)·π* triggers one more search
           with the budget 1.1·(its cost) (the exclusion refinement).
        4. If that found nothing and completenessPass is on, the completeness pass: one
           bidirectional Dijkstra on the whole roadmap, which stops when either side is exhausted;
           "no route" is then definite for this roadmap (its reachable part from one port holds no
           connection to the other). A sealed goal answers fast because the goal side runs dry
           after a few nodes.
        5. With RoutingSettings::polish (the default), the route found is polished (RoutePolisher):
           never dearer than the grid route, never breaking a rule; RouterStats::polish keeps the
           grid route's figures. Off: the grid route, bit for bit.

        The router never prints; progress goes to the callback. The roadmap (and its validity cache)
        is kept after solve for inspection (GridRouter's planner data); each solve builds a fresh one. */
    class NominalRouter
    {
    public:
        /** \brief A router for \e request in \e environment, searching as \e settings say.
            \throws InvalidArgument on invalid settings (RoutingSettingError) or request (the goal the
            start port included: isSamePort), or a missing environment function. */
        NominalRouter(RoutingEnvironment environment, RouteRequest request, RoutingSettings settings);

        /** \brief Routes. \e cancel (may be null) is polled in every loop; raising it ends the solve
            with status Cancelled. \throws whatever the environment's functions throw. */
        RouterResult solve(const std::atomic<bool> *cancel = nullptr, const RouterProgressCallback &progress = {});

        /** \brief The validated settings. */
        const RoutingSettings &settings() const { return settings_; }

        /** \brief The request (ports, rules, tube radius). */
        const RouteRequest &request() const { return request_; }

        /** \brief The roadmap of the last solve (null before the first). */
        const Roadmap *roadmap() const { return roadmap_.get(); }

        /** \brief The sweep of the last solve (null when it did not run). */
        const SweepResult *sweep() const { return sweep_.get(); }

    private:
        RoutingEnvironment environment_;
        RouteRequest request_;
        RoutingSettings settings_;
        std::unique_ptr<Roadmap> roadmap_;
        std::unique_ptr<SweepResult> sweep_;
    };
}  // namespace flexroute

#endif
