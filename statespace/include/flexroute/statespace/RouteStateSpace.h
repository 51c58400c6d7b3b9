#ifndef FLEXROUTE_STATESPACE_ROUTESTATESPACE_H
#define FLEXROUTE_STATESPACE_ROUTESTATESPACE_H

#include <cstdint>

#include "flexroute/geometry/ManufacturingRules.h"
#include "flexroute/geometry/Pose.h"
#include "flexroute/statespace/PoseStateSpace.h"
#include "flexroute/geometry/Route.h"
#include "flexroute/geometry/Steering.h"

namespace flexroute
{
    /** \brief R³×S² with construction-segment motions, in the spirit of OMPL's DubinsStateSpace.

        Note that the distance (the steered route's length) is \b not a proper distance metric: it is
        asymmetric and breaks the triangle inequality, so nearest-neighbour structures that rely on a
        metric (ompl::NearestNeighborsGNAT) may miss true neighbours; OMPL's planners pick a
        non-metric structure since isMetricSpace() is false. The space checks nothing about
        obstacles or rules: a state is any pose within the bounds. Motions are checked by
        RouteMotionValidator — install it, or OMPL falls back to a DiscreteMotionValidator that only
        tests interpolated states.

        States are PoseStateSpace states (position, unit tangent). A motion from a to b is the route
        that Steering builds under the manufacturing rules given at construction:
        - distance(a, b) is the length of the steered route, and +inf when Steering finds no
          connection within its family. OMPL planners cope with +inf: the nearest-neighbour
          structure for a non-metric space (NearestNeighborsSqrtApprox) only compares distances,
          a connection attempt whose range/distance ratio is 0 interpolates to the start state
          itself (RRTConnect then reports TRAPPED, RRT adds no progress), and RouteMotionValidator
          rejects every unconnected motion.
        - interpolate(from, to, t) is a point of the steered route of length L, with the route's
          tangent as direction: at arc length t·L (InterpolationMode::Exact), or at the first
          steerable arc length >= t·L (InterpolationMode::ForwardToSteerable, the default; see
          below); t <= 0 and t >= 1 give exact copies of the end states; an unconnected pair gives
          \e from for every t < 1.
        - validSegmentCount() grows with the route length: factor · ceil(L / longest valid segment).

        Progress and OMPL's extend loops. The family is not closed under taking a tail: from a state
        in the middle of an arc (or less than l_min/2 before one) the steered route to the goal
        must start with a straight leg of l_min/2, so it is in general longer than the rest of the
        route, sometimes not even connected (measured: 8.8 % of range-limited steps between random
        pairs make no progress, 0.05 % end unconnected). A planner that repeatedly extends "by range
        towards the same target" and only stops on arrival — RRTConnect's connect loop does so
        without checking the termination condition — then adds the same state forever (observed).
        InterpolationMode::ForwardToSteerable (the default) therefore makes interpolate() move
        forward to the first arc length >= t·L from which the rest of the route is itself a member
        of the family (a straight run with at least l_min/2 of straight behind and ahead of the
        point, verified by steering from it; else the next such point, else the end), so
        distance(interpolated, to) <= (1 - t)·distance(from, to) and every extension makes progress.
        InterpolationMode::Exact puts the state exactly at arc length t·L, as DubinsStateSpace does;
        use it only with planners that do not extend repeatedly towards one target.

        The distance is neither symmetric nor a metric (isMetricSpace() is false) and interpolation
        is not geodesic: the tail of a steered route is in general not the steered route from an
        intermediate state. sanityChecks() therefore drops the interpolation, triangle-inequality,
        symmetry and distance-bound checks (as DubinsStateSpace does); those properties are covered by
        the project's own tests. getMaximumExtent() is that of the compound R³×S² (|bounds diagonal|
        + w·π), which OMPL uses for the default planner range and the validity resolution.

        Thread safety: all const members may be called concurrently. The plain interpolate() keeps a
        one-entry thread_local cache of the last steered pair (per space instance), so repeated calls
        for the same pair — as a motion validator or PathGeometric::interpolate make — steer once. */
    class RouteStateSpace : public PoseStateSpace
    {
    public:
        /** \brief Where interpolate() puts the state for 0 < t < 1 (see the class comment). */
        enum class InterpolationMode
        {
            Exact,              ///< at arc length t·L
            ForwardToSteerable  ///< at the first arc length >= t·L whose route tail is steerable
        };

        /** \brief A route space steering under \e rules; \e directionWeight is only used by the
            inherited compound extent. \throws InvalidArgument as PoseStateSpace. */
        explicit RouteStateSpace(const ManufacturingRules &rules, double directionWeight = 1.0);
        ~RouteStateSpace() override = default;

        const Steering &steering() const { return steering_; }

        /** \brief Selects how interpolate() places states (default ForwardToSteerable). Not thread safe with
            respect to concurrent interpolate() calls: set it before planning. */
        void setInterpolationMode(InterpolationMode mode) { mode_ = mode; }
        InterpolationMode getInterpolationMode() const { return mode_; }

        /** \brief The arc length interpolate() uses for \e t on \e path, the steered path to the pose
            \e to: t·L for Exact; for ForwardToSteerable the first candidate >= t·L (the point l_min/2
            after an arc, or the end L) from which the steered route to \e to is no longer than the
            rest of the path — so progress towards \e to is guaranteed even where Steering's optimum
            misses the tail. 0 for unconnected or identical pairs. */
        double interpolationArcLength(const SteeredPath &path, const Pose &to, double t) const;
        const ManufacturingRules &rules() const { return steering_.rules(); }

        bool isMetricSpace() const override { return false; }
        bool hasSymmetricDistance() const override { return false; }
        bool hasSymmetricInterpolate() const override { return false; }

        /** \brief Length of the steered route from \e state1 to \e state2; +inf when not connected.
            \throws InvalidArgument if a state holds a non-finite value or a zero direction. */
        double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;

        /** \brief Moves along the steered route from \e from to \e to by arc length t·L, or further
            forward under InterpolationMode::ForwardToSteerable (see the class comment). \e state may
            alias \e from or \e to. \throws InvalidArgument as distance(). */
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override;

        /** \brief As interpolate(), with the steered path cached by the caller (as in OMPL's
            DubinsStateSpace): when \e firstTime is true the pair is steered into \e path and
            \e firstTime set to false; later calls reuse \e path. \e state may alias \e from or \e to
            within a call; once an aliased input has been overwritten it is of course no longer the
            original end state, so keep separate end states when continuing along a cached path. */
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t, bool &firstTime,
                         SteeredPath &path, ompl::base::State *state) const;

        /** \brief The state at arc length t·path.length along \e path, the steered path from \e from
            to \e to, whatever the interpolation mode (t clamped to [0, 1]; the ends are exact copies
            of \e from and \e to). */
        void interpolateAlong(const ompl::base::State *from, const ompl::base::State *to, const SteeredPath &path,
                              double t, ompl::base::State *state) const;

        /** \brief longestValidSegmentCountFactor_ · ceil(L / getLongestValidSegmentLength()) for the
            steered length L; 0 for identical poses, the factor alone for an unconnected pair.
            \throws InvalidArgument if setup() has not been run (no positive longest valid segment). */
        unsigned int validSegmentCount(const ompl::base::State *state1, const ompl::base::State *state2) const override;
        /** \brief validSegmentCount() of a steered route of \e length [mm] (+inf: the factor alone).
            \throws InvalidArgument as validSegmentCount(). */
        unsigned int validSegmentCountOfLength(double length) const;

        /** \brief StateSpace::sanityChecks() without STATESPACE_INTERPOLATION,
            STATESPACE_TRIANGLE_INEQUALITY, STATESPACE_DISTANCE_BOUND and STATESPACE_DISTANCE_SYMMETRIC.
            \throws ompl::Exception when a remaining check fails. */
        void sanityChecks() const override;

        /** \brief The steered path (up to three construction segments) from \e state1 to \e state2.
            \throws InvalidArgument as distance(). */
        SteeredPath steer(const ompl::base::State *state1, const ompl::base::State *state2) const;

        /** \brief The steered route from \e state1 to \e state2; empty when the poses coincide or
            cannot be connected (tell them apart with steer().connected()).
            \throws InvalidArgument as distance(). */
        Route steeredRoute(const ompl::base::State *state1, const ompl::base::State *state2) const;

        /** \brief The pose of \e state as handed to Steering: the direction re-normalised only if it is
            off unit length by more than 1e-12. \throws InvalidArgument naming the value if a
            coordinate is not finite or the direction is (near) zero. */
        static Pose steeringPose(const ompl::base::State *state);

    private:
        const SteeredPath &cachedPath(const ompl::base::State *from, const ompl::base::State *to) const;

        void interpolateWithMode(const ompl::base::State *from, const ompl::base::State *to, const SteeredPath &path,
                                 double t, ompl::base::State *state) const;

        Steering steering_;
        std::uint64_t instanceId_;
        InterpolationMode mode_{InterpolationMode::ForwardToSteerable};
    };
}  // namespace flexroute

#endif
