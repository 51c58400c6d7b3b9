#ifndef FLEXROUTE_PLANNERS_CORNERPATH_H
#define FLEXROUTE_PLANNERS_CORNERPATH_H

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "flexroute/geometry/ManufacturingRules.h"
#include "flexroute/geometry/Pose.h"
#include "flexroute/geometry/Route.h"

namespace flexroute
{
    /** \brief One corner of a CornerPath: where the two legs' lines of a bend meet, and the bend's
        radius (its die). */
    struct Corner
    {
        Eigen::Vector3d point{Eigen::Vector3d::Zero()};
        double radius{0.0};
    };

    /** \brief A route as its bend table: the polyline from the start port through the corners to the
        goal port, with each corner's bend radius. With the port poses it determines the route: each
        bend is the arc of its radius tangent to both legs, and the straight runs are what the
        tangent lengths leave of the legs.

        Vertex 0 is the start port, vertices 1..n the corners, vertex n + 1 the goal port; leg k
        joins vertex k to vertex k + 1. The first leg runs along the start direction and the last
        along the goal direction, so the first corner lies on the start port's ray and the last on
        the goal port's: with two corners or more the constructor projects them onto their rays.
        Corner i turns by θ_i (the angle between legs i − 1 and i) with tangent length
        T_i = r_i·tan(θ_i / 2); the straight run of leg k is its length minus T_k and T_{k+1}
        (T_0 = T_{n+1} = 0). Eq. 7 asks every interior run to be >= l_min and the two port runs
        >= l_min / 2. */
    class CornerPath
    {
    public:
        /** \brief The polyline from \e start through \e corners to \e goal (see the class comment). */
        CornerPath(const Pose &start, const Pose &goal, std::vector<Corner> corners);

        /** \brief The bend table of \e route: one corner per arc (where its tangent lines meet, with its
            radius), collinear straight pieces merged. \throws InvalidArgument if the route is empty. */
        static CornerPath of(const Route &route);

        const Pose &start() const { return start_; }
        const Pose &goal() const { return goal_; }
        const std::vector<Corner> &corners() const { return corners_; }
        /** \brief n, the number of corners (= bends). */
        std::size_t cornerCount() const { return corners_.size(); }
        /** \brief n + 1, the number of legs. */
        std::size_t legCount() const { return corners_.size() + 1; }

        /** \brief Vertex \e k in [0, n + 1]: the start port, the corners, the goal port. */
        const Eigen::Vector3d &vertex(std::size_t k) const;
        /** \brief The unit direction of leg \e k in [0, n]: the start direction for leg 0, the goal
            direction for leg n, else from vertex k to vertex k + 1. */
        Eigen::Vector3d legDirection(std::size_t k) const;
        /** \brief |vertex(k + 1) − vertex(k)|. */
        double legLength(std::size_t k) const;
        /** \brief θ_i of corner \e i in [1, n] (0 for the ports), in [0, π]. */
        double turningAngle(std::size_t i) const;
        /** \brief T_i = r_i·tan(θ_i / 2) of vertex \e i in [0, n + 1] (0 for the ports). */
        double tangentLength(std::size_t i) const;
        /** \brief The straight run of leg \e k: its length minus the tangent lengths at both ends. */
        double straightLength(std::size_t k) const;
        /** \brief What Eq. 7 asks of leg \e k's straight run: l_min inside, l_min / 2 at a port, 0 for
            a route without corners. */
        double requiredStraight(std::size_t k, double minStraightLength) const;
        /** \brief min over legs of straightLength − requiredStraight: >= 0 when every straight-run
            rule holds (+inf without legs to check). */
        double straightSlack(double minStraightLength) const;

        /** \brief The route: one bend segment per corner (corner form), the interior straight runs
            split at their midpoints, the first segment starting exactly at the start port and the
            last ending exactly at the goal port. Empty when the polyline is no route: a corner with a
            turning angle outside (1e-9, π − 1e-9), tangent lengths that overlap on a leg, a corner
            off its port ray by more than 1e-6, or (without corners) a goal that is not straight ahead. */
        std::optional<Route> toRoute() const;

        /** \brief Arc length of the polished route's centre-line: Σ straight runs + Σ r_i·θ_i. */
        double length() const;

    private:
        Pose start_;
        Pose goal_;
        std::vector<Corner> corners_;
    };
}  // namespace flexroute

#endif
