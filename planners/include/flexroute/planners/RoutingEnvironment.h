#ifndef FLEXROUTE_PLANNERS_ROUTINGENVIRONMENT_H
#define FLEXROUTE_PLANNERS_ROUTINGENVIRONMENT_H

#include <functional>
#include <limits>

#include <Eigen/Core>

#include "flexroute/scenarios/DistanceResult.h"
#include "flexroute/scenarios/Scenario.h"
#include "flexroute/geometry/ConstructionSegment.h"

namespace flexroute
{
    /** \brief What the router needs to know about the world, as plain functions so that the search
        can run on any collision model (the World of scenarios/, or a synthetic test scene).

        Both functions must be thread-safe (the R³ sweep calls them from two threads) and
        deterministic. The router itself keeps every centre-line inside \e bounds. */
    struct RoutingEnvironment
    {
        /** \brief The routing region; the centre-line of every returned route stays inside it. */
        Bounds bounds;

        /** \brief True when the component's tube along the segment is free of obstacles (the tube
            radius is the function's business). Required. */
        std::function<bool(const ConstructionSegment &)> isSegmentFree;

        /** \brief The clearance cost field φ(p) = 1/(1 + dist(p, W)²) of Eq. 9; only called when the
            clearance weight w_φ > 0 (then required). */
        std::function<double(const Eigen::Vector3d &)> clearanceCost;

        /** \brief Optional: the tube test of a port leg (the first and last construction segments of a
            route, where the scenario's extra clearance is not demanded). Defaults to isSegmentFree. */
        std::function<bool(const ConstructionSegment &)> isPortSegmentFree;

        /** \brief Optional fast path: a lower bound of the distance d(p) from a centre-line point to
            the nearest obstacle (d is 1-Lipschitz; exact is best). With it the R³ sweep decides a straight grid edge a–b of length L
            without calling isSegmentFree when (d(a) + d(b) - L)/2 >= freeDistance (free by the
            Lipschitz bound) or min(d(a), d(b)) < blockedDistance (an end point collides; only
            meaningful when distance is exact). Both thresholds must make the answer agree with
            isSegmentFree. */
        std::function<double(const Eigen::Vector3d &)> distance;
        /** \brief Optional cheaper lower bound of d(p) (e.g. a distance field minus its error
            bound), tried before \e distance: the sweep decides a grid edge free when
            (c(a) + c(b) - L)/2 >= freeDistance and computes \e distance only for the end points
            of edges this does not decide. Never used with blockedDistance. */
        std::function<double(const Eigen::Vector3d &)> coarseDistance;
        /** \brief Optional: min(d(p), limit), exact below \e limit (> blockedDistance). When set, the
            sweep calls it instead of \e distance with limit = freeDistance + half the longest grid
            edge (two end points at least that far decide any grid edge by the Lipschitz bound),
            which lets a mesh query stop early. */
        std::function<double(const Eigen::Vector3d &, double)> distanceBelow;
        /** \brief Optional: the exact distance and its gradient, for the route polisher's clearance
            constraints (RoutePolisher): d(p) with the closest obstacle point and the unit gradient of
            d (DistanceResult::normal) where d(p) < \e limit; elsewhere distance \e limit and a zero
            normal. Exact, like \e distance, so that a centre-line keeping d >= freeDistance passes
            isSegmentFree. Without it (or with an infinite freeDistance) the polisher makes only the
            moves that need no gradient (shortcuts, corner removal, die choice). */
        std::function<DistanceResult(const Eigen::Vector3d &, double)> closestBelow;
        /** \brief See distance: a tube whose centre-line keeps d >= freeDistance is free. */
        double freeDistance{std::numeric_limits<double>::infinity()};
        /** \brief See distance: a centre-line point with d < blockedDistance collides. */
        double blockedDistance{-std::numeric_limits<double>::infinity()};
        /** \brief Optional: every centre-line point of every segment that isSegmentFree or
            isPortSegmentFree reports free has d >= routeDistanceFloor, d as \e distance computes it
            (exact). With it (> 0) and \e distance the router can prove that no route exists at any
            resolution (FreeTubeProof); 0 = no proof. For a World it is the component's radius (the
            port legs are exempt from the extra clearance, nothing is exempt from the radius). */
        double routeDistanceFloor{0.0};
    };
}  // namespace flexroute

#endif
