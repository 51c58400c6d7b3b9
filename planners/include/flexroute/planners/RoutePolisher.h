#ifndef FLEXROUTE_PLANNERS_ROUTEPOLISHER_H
#define FLEXROUTE_PLANNERS_ROUTEPOLISHER_H

#include <optional>

#include "flexroute/common/StopToken.h"
#include "flexroute/geometry/Route.h"
#include "flexroute/geometry/Steering.h"
#include "flexroute/planners/CornerPath.h"
#include "flexroute/planners/RouteRequest.h"
#include "flexroute/planners/RouterResult.h"
#include "flexroute/planners/RoutingCost.h"
#include "flexroute/planners/RoutingEnvironment.h"

namespace flexroute
{
    /** \brief Polishing of the grid search's route (the paper's outlook: "a smoothing of the nominal
        configuration in a post-processing step"): off-grid corners, fewer bends, a locally optimal
        route of Eq. 12.

        The variables are the route's bend table (CornerPath: the corner points and each corner's
        radius among the allowed radii); the ports' positions and directions stay fixed. The moves,
        each deterministic and each accepted only when the whole candidate passes the checks below
        and costs less than the current route:
        1. shortcuts: a run of corners between two poses on straight runs of the route is replaced
           by the exact steering (Steering) between them, farthest pairs first;
        2. continuous corner optimisation: Eq. 12 (RoutingCost's weights, ∫φ ds by Simpson on fixed
           nodes per piece so that it is smooth) minimised by BarrierMinimizer (optimizers/; a primal
           log-barrier method, feasible at every iterate) over the corner positions (the
           first and last corners slide on their port rays) subject to the straight-run rules (each
           leg >= its two tangent lengths + l_min, + l_min / 2 at the ports) and to the tube's
           clearance d >= freeDistance along the route (RoutingEnvironment::closestBelow: exact
           distances and their gradients at points spaced at most a quarter of the tube radius,
           with a margin for the sag between them), in a box of one grid spacing around the
           corners, re-centred while corners reach its faces;
        3. removal of corners whose turning angle went to (nearly) zero;
        4. the choice of die per corner: each allowed radius is tried at each corner.
        Shortcuts run first, then rounds of 2–4 while they change the route, then shortcuts again.

        The checks (the router's own): Route::checkManufacturing holds, the centre-line stays inside
        the bounds, the tube is free by the environment's tests — isPortSegmentFree along the first
        and last l_min / 2 of arc length (the spec's port legs), isSegmentFree elsewhere — and the
        route begins and ends exactly at the ports. The result never costs more than the grid route:
        when no candidate beats it, the grid route stands unchanged.

        Without closestBelow or with an infinite freeDistance the continuous optimisation is
        skipped. Thread-safe (const). Ipopt was tried first: on these problems (a dozen variables, a
        few hundred constraints) its per-iteration overhead (MUMPS, setup) was 5–10 ms, over the
        polishing budget; the barrier method takes 0.1–0.3 ms per iteration. */
    class RoutePolisher
    {
    public:
        /** \brief The outcome: the route (the grid route when nothing beat it), its cost and what was done. */
        struct Result
        {
            Route route;
            double cost{0.0};
            PolishStats stats;
        };

        /** \brief A polisher for routes of \e request in \e environment, priced by \e cost, with the
            optimiser's box of \e gridSpacing [mm] around the corners.
            \throws InvalidArgument if isSegmentFree is missing or gridSpacing is not finite and > 0. */
        RoutePolisher(RoutingEnvironment environment, RouteRequest request, RoutingCost cost, double gridSpacing);

        /** \brief Polishes \e grid, whose Eq. 12 is \e gridCost. \e stop ends the polishing early
            (the best route so far is kept). */
        Result polish(const Route &grid, double gridCost, const StopToken &stop = {}) const;

        /** \brief The checks every accepted route passes (see the class comment): the rules, the
            bounds and the tube. */
        bool isAcceptable(const Route &route) const;

        /** \brief Eq. 12 of \e route, as the router sums it (RoutingCost::routeCost). */
        double cost(const Route &route) const { return cost_.routeCost(route); }

    private:
        struct Candidate;
        class Run;

        bool insideBounds(const Route &route) const;
        bool isTubeFree(const Route &route) const;
        bool isPieceFree(const ConstructionSegment &segment, bool portLeg) const;

        RoutingEnvironment environment_;
        RouteRequest request_;
        RoutingCost cost_;
        double gridSpacing_;
        Steering steering_;
    };
}  // namespace flexroute

#endif
