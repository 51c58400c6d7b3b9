#ifndef FLEXROUTE_PLANNERS_POSEBOUND_H
#define FLEXROUTE_PLANNERS_POSEBOUND_H

#include <Eigen/Core>

#include "flexroute/scenarios/RoutingSettings.h"

namespace flexroute
{
    /** \brief A lower bound of Eq. 12 between two poses that knows the directions and the bend
        radius but no obstacles: the "non-holonomic without obstacles" half of the Hybrid A*
        heuristic (Dolgov, Thrun, Montemerlo, Diebel 2010), in closed form.

        It bounds every C¹ curve of curvature <= 1/r_min from pose (p, d) to pose (q, e) — every
        route the router can return (stencil edges, port connections and the direct steering are
        lines and arcs of allowed radii >= r_min), so it is admissible for the roadmap and beyond:

        - \b Length. With D = |q − p|, u = (q − p)/D, θ0 = ∠(d, u), θ1 = ∠(e, u) and the tangent t(s):
          ∫ t ds = q − p gives L − D = ∫ (1 − t·u) ds = ∫ (1 − cos θ(s)) ds, where θ(s) = ∠(t(s), u)
          changes at most at the rate 1/r_min, so θ(s) >= θ0 − s/r_min and θ(s) >= θ1 − (L − s)/r_min.
          Hence L − D >= F(L) = ∫ (1 − cos max(θ0 − s/r, θ1 − (L − s)/r, 0)) ds. When the two ramps do
          not overlap (L >= r(θ0 + θ1)), F = r(θ0 − sin θ0) + r(θ1 − sin θ1): the cost of turning
          towards the target at the start plus that of turning into the arrival direction at the
          end. When they overlap, F is that minus 2r(θm − sin θm), θm = (θ0 + θ1 − L/r)/2, and the
          least L with L − D >= F(L) is found by regula falsi from below (every iterate is a valid
          bound: G(L) = L − D − F(L) is convex there). Also L >= r·|θ0 − θ1| and L >= r·∠(d, e).
        - \b Bends. No bend only when d = e and q lies ahead of p along d; at most one bend only when
          q − p = a·d + b·e with a, b >= 0 (one line–arc–line segment lies in the plane of d and e,
          its corner at p + a·d); otherwise at least two. The tests use a tolerance of 1e-6 in the
          bound's favour (a near-miss counts as possible).

        cost(p, d, q, e) = w_L·L + w_N·N is a lower bound of the Eq. 12 cost of any such route (the
        clearance term is >= 0). It is not consistent in general (the length part is not a
        distance), so an exact A* with it must reopen closed nodes (RoadmapSearch does for
        SearchStrategy::AStarPose). Thread-safe; no allocation. */
    class PoseBound
    {
    public:
        /** \brief The bound for curves of curvature <= 1 / \e minBendRadius with \e weights. */
        PoseBound(double minBendRadius, const RoutingWeights &weights);

        /** \brief A lower bound of the length of every admissible curve from (p, d) to (q, e); d and e unit. */
        double length(const Eigen::Vector3d &p, const Eigen::Vector3d &d, const Eigen::Vector3d &q,
                      const Eigen::Vector3d &e) const;

        /** \brief A lower bound (0, 1 or 2) of the number of bends of every such curve. */
        static int bends(const Eigen::Vector3d &p, const Eigen::Vector3d &d, const Eigen::Vector3d &q,
                         const Eigen::Vector3d &e);

        /** \brief w_L·length + w_N·bends. */
        double cost(const Eigen::Vector3d &p, const Eigen::Vector3d &d, const Eigen::Vector3d &q,
                    const Eigen::Vector3d &e) const;

        double minBendRadius() const { return radius_; }

    private:
        double radius_;
        RoutingWeights weights_;
    };
}  // namespace flexroute

#endif
