#ifndef FLEXROUTE_PLANNERS_ROUTERRESULT_H
#define FLEXROUTE_PLANNERS_ROUTERRESULT_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "flexroute/geometry/Route.h"

namespace flexroute
{
    /** \brief How a routing attempt ended. */
    enum class RouterStatus
    {
        Solved,       ///< the cheapest route found on the (possibly μ-restricted) roadmap
        NoRoute,      ///< the roadmap at this resolution holds no route (the reachable part was exhausted)
        TimeLimit,    ///< the time limit ran out first
        MemoryLimit,  ///< the sweep, roadmap or search outgrew RoutingSettings::memoryLimit
        Cancelled     ///< the cancellation flag was raised
    };

    /** \brief "solved", "no_route", "time_limit", "memory_limit", "cancelled". */
    const char *toString(RouterStatus status);

    /** \brief What an answer without a route rests on (route.json's `stats.proof`). */
    enum class NoRouteProof
    {
        None,              ///< a route was found (or the solve was cancelled)
        NoFreeTube,        ///< proven: no collision-free tube of the component's radius joins the ports (FreeTubeProof)
        RoadmapExhausted,  ///< the roadmap at this resolution holds no route (its reachable part was exhausted)
        TimeLimit,         ///< the time limit ran out first
        MemoryLimit        ///< the memory cap was reached first
    };

    /** \brief "none", "no_free_tube", "roadmap_exhausted", "time_limit", "memory_limit". */
    const char *toString(NoRouteProof proof);
    /** \brief The proof of a spelling of toString (NoRouteProof), "none" included; nullopt otherwise. */
    std::optional<NoRouteProof> parseNoRouteProof(const std::string &text);

    /** \brief What polishing did (RoutePolisher): the grid search's route before it, the moves made
        and the time taken. */
    struct PolishStats
    {
        bool ran{false};          ///< polishing ran (routing.polish and a solved grid search)
        bool improved{false};     ///< the polished route replaced the grid route (else the grid route stands)
        double gridLength{0.0};   ///< [mm] the grid search's route
        double gridCost{0.0};     ///< its Eq. 12
        int gridBends{0};         ///< its bends
        int shortcuts{0};         ///< runs of corners replaced by exact steering
        int removedCorners{0};    ///< corners whose angle went to zero, removed
        int radiusChanges{0};     ///< corners given another die
        int optimizations{0};     ///< continuous corner optimisations accepted
        int optimizerIterations{0};  ///< optimiser iterations over all runs
        double time{0.0};         ///< [s]
    };

    /** \brief The statistics of the paper's Table 1 and the time of each phase. */
    struct RouterStats
    {
        std::uint64_t heapExtractions{0};  ///< N_E (extractions that close a node), all searches of the solve
        /** \brief Extractions whose step turned out to collide (lazy edge tests, and port
            connections): the node went back into the heap with its next best cost. Not in N_E. */
        std::uint64_t collidingExtractions{0};
        std::uint64_t heapSize{0};         ///< N_I: heap size(s) at the termination of the last search
        std::uint64_t nodesTouched{0};     ///< nodes given a cost (all searches)
        std::uint64_t edgesChecked{0};     ///< roadmap edge placements tested against the world
        std::uint64_t sweepEdgesChecked{0};///< straight grid edges tested by the R³ sweep
        std::uint64_t roadmapNodes{0};     ///< distinct roadmap nodes created
        std::uint64_t routeNodes{0};       ///< roadmap nodes on the returned route
        std::size_t roadmapBytes{0};       ///< memory held by the roadmap at the end
        int searches{0};                   ///< searches run (μ iterations + completeness pass)
        double exclusionFactor{0.0};       ///< μ of the successful search (0 when no exclusion)
        double sweepOptimum{0.0};          ///< π* of the sweep (+inf when p_G is unreachable on G_p)
        /** \brief The exclusion's lower bound of the route cost: max(π*, w_L·PoseBound length between
            the ports) with the direction-aware heuristic, else π*. */
        double costLowerBound{0.0};
        NoRouteProof proof{NoRouteProof::None};  ///< what a NoRoute / TimeLimit / MemoryLimit answer rests on
        std::uint64_t proofCells{0};       ///< cells the free-tube flood visited (0 when it did not run)
        double proofTime{0.0};             ///< [s] the free-tube flood (part of sweepTime)
        double prepareTime{0.0};           ///< [s] grids, stencil, port connections
        double sweepTime{0.0};             ///< [s] the free-tube flood and the R³ sweep
        double searchTime{0.0};            ///< [s] all roadmap searches
        double totalTime{0.0};             ///< [s]
        PolishStats polish;                ///< the polishing after the search (RoutingSettings::polish)
    };

    /** \brief The answer of NominalRouter::solve. */
    struct RouterResult
    {
        RouterStatus status{RouterStatus::NoRoute};
        std::string message;  ///< why, when not solved; notes otherwise
        Route route;          ///< from the start port to the goal port when solved
        double cost{0.0};     ///< Eq. 12 of the route when solved
        RouterStats stats;
        /** \brief status == Solved. */
        bool solved() const { return status == RouterStatus::Solved; }
    };

    /** \brief Progress reported during a solve (the router never prints). */
    struct RouterProgress
    {
        const char *phase{""};  ///< "prepare", "sweep", "search", "polish", "done"
        std::uint64_t heapExtractions{0};
        double exclusionFactor{0.0};
        double elapsed{0.0};    ///< [s] since solve started
    };

    /** \brief Receives progress; called from the solving thread. */
    using RouterProgressCallback = std::function<void(const RouterProgress &)>;
}  // namespace flexroute

#endif
