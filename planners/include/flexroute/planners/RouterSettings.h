#ifndef FLEXROUTE_PLANNERS_ROUTERSETTINGS_H
#define FLEXROUTE_PLANNERS_ROUTERSETTINGS_H

#include <cstddef>

#include "flexroute/scenarios/Scenario.h"
#include "flexroute/geometry/ManufacturingRules.h"

namespace flexroute
{
    /** \brief Everything the NominalRouter needs besides the world and the ports. The first block
        mirrors the scenario's `routing:` map; the rest are the project's tuning knobs. */
    struct RouterSettings
    {
        double gridSpacing{10.0};       ///< h [mm] of the spatial grid V_p, > 0
        int directionResolution{2};     ///< N_D of the directional grid V_D, >= 1
        SearchStrategy strategy{SearchStrategy::AStarSweep};
        bool sweep{true};               ///< exclude nodes by Eq. 13 (the π fields are computed anyway
                                        ///< when the strategy's heuristic needs them)
        RoutingWeights weights;         ///< w_L, w_φ, w_N of Eq. 12
        double timeLimit{60.0};         ///< [s] for the whole solve, > 0

        double tubeRadius{1.0};         ///< component radius [mm]: A = π·radius² in the clearance term
        ManufacturingRules rules{1.0, 0.0};  ///< r_min, l_min and the allowed radii (the stencil's radii)

        double exclusionStart{0.1};     ///< first μ of Algorithm 1
        double exclusionStep{0.1};      ///< μ increment of Algorithm 1
        std::size_t memoryLimit{std::size_t(4) << 30};  ///< cap on roadmap + search memory [bytes]
        /** \brief Threads of the solve, >= 1. The R³ sweep is the router's only parallel part: with 2 or
            more it computes π_S and π_G concurrently, with 1 one after the other on the calling
            thread (it has two fields, so more than 2 threads change nothing). The result does not
            depend on it; only RouterStats::sweepEdgesChecked may (two threads can test an edge both). */
        int threads{2};

        /** \brief How far from a port roadmap nodes are tried as port connections [mm]; 0 = automatic
            (4·h + 2·largest radius + l_min). */
        double portReach{0.0};
        /** \brief Largest angle [rad] between a port direction and a connected node's direction. */
        double portAngle{0.61};
        /** \brief Step of the clearance-cost quadrature [mm]; 0 = automatic (h/4). */
        double clearanceStep{0.0};
        /** \brief After Algorithm 1 fails, run one bidirectional search without any exclusion so that
            "no route" is definite for the roadmap (stops as soon as either side is exhausted). */
        bool completenessPass{true};
        /** \brief When a search on V_μ finds a route dearer than the exclusion budget (1 + μ)·π*, the
            budget was binding: search once more on V_μ' with (1 + μ')·π* = 1.1·(the route's cost) and
            keep the cheaper route. Off = the paper's Algorithm 1 exactly (first route found). */
        bool exclusionRefinement{true};
        /** \brief Unidirectional searches test an edge against the world only when a node is
            extracted through it (see RoadmapSearch): the same closing costs, a fraction of the tube
            tests. Off = every edge is tested when it is relaxed, as in the paper. */
        bool lazyEdgeTests{true};

        /** \brief The settings of a scenario: its routing block, the component's radius and rules.
            \throws InvalidArgument as ManufacturingRules. */
        static RouterSettings fromScenario(const Scenario &scenario);

        /** \brief \throws InvalidArgument naming the first setting that is out of range. */
        void validate() const;
    };
}  // namespace flexroute

#endif
