#ifndef FLEXROUTE_STATESPACE_ROUTEMOTIONVALIDATOR_H
#define FLEXROUTE_STATESPACE_ROUTEMOTIONVALIDATOR_H

#include <functional>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include "flexroute/geometry/Route.h"
#include "flexroute/statespace/RouteStateSpace.h"

namespace flexroute
{
    /** \brief OMPL motion validator for a RouteStateSpace, in the spirit of OMPL's DubinsMotionValidator:
        a motion is the steered route between two states (RouteStateSpace::steer), and it is valid when
        - both end states pass the space information's state validity checker,
        - the pair is connected by Steering,
        - the route satisfies the manufacturing rules of the space (Route::checkManufacturing), and
        - the route is collision free:
          - with a collision test (the constructor's \e isFree, e.g. makeRouteCollisionTest of a World):
            the test decides on the whole route (a swept-tube test);
          - without one (the default): as OMPL's DiscreteMotionValidator and DubinsMotionValidator
            decide, the states at arc lengths j·L/n, j = 1 … n−1, along the route of length L, with
            n = RouteStateSpace::validSegmentCount (so at most the SpaceInformation's longest valid
            segment length / its count factor apart), each with its position and the route's
            tangent, must pass the state validity checker. Every point of the centre-line is then
            within half that spacing (in arc length) of a checked state: a checker that inflates
            its obstacles by that much misses nothing; an obstacle thinner than the spacing can be
            missed, as with any discrete validator — set a finer resolution
            (SpaceInformation::setStateValidityCheckingResolution) or give a collision test.

        A collision test receives whole routes (the world model tests tubes along them); it must be
        monotone — every prefix of a free route is free — which any swept-volume test is, and it must
        be safe to call concurrently when the planner is multi-threaded (as must the state validity
        checker).

        Install it with si->setMotionValidator(std::make_shared<RouteMotionValidator>(si[, test]));
        OMPL's SpaceInformation would otherwise fall back to a DiscreteMotionValidator, which checks
        interpolated states only (RouteStateSpace's interpolation moves forward to steerable states,
        so consecutive samples can lie far apart along the route). */
    class RouteMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** \brief true when the route is collision free. */
        using CollisionTest = std::function<bool(const Route &)>;

        /** \brief A validator for \e si, whose state space must be a RouteStateSpace.
            \throws InvalidArgument naming the space if it is not. */
        RouteMotionValidator(ompl::base::SpaceInformation *si, CollisionTest isFree = {});
        /** \brief As above. */
        RouteMotionValidator(const ompl::base::SpaceInformationPtr &si, CollisionTest isFree = {});
        ~RouteMotionValidator() override = default;

        /** \brief Replaces the collision test (an empty function: the route's states are sampled at
            the validity resolution and checked with the state validity checker). Not thread safe
            with respect to concurrent checkMotion() calls. */
        void setCollisionTest(CollisionTest isFree) { isFree_ = std::move(isFree); }
        /** \brief True when a collision test decides on routes; false when routes are sampled. */
        bool hasCollisionTest() const { return static_cast<bool>(isFree_); }

        /** \brief True when the motion from \e s1 to \e s2 is valid (see the class comment). */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /** \brief As checkMotion(s1, s2); on failure also reports the last valid state along the
            route (sampled validSegmentCount() times at equal arc-length steps) and its fraction t of
            the route length: the largest sample whose states up to it are all valid and, with a
            collision test, whose route prefix is collision free. An unconnected pair, a rule-breaking route or an invalid \e s1
            gives t = 0 and a copy of \e s1. \e lastValid.first may be nullptr. lastValid is left
            untouched when the motion is valid. */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** \brief The first \e length of \e route (clamped to [0, route.length()]), exact: a bend cut
            inside its arc becomes a bend with a smaller turning angle and no out-leg. */
        static Route prefix(const Route &route, double length);

    private:
        /** True when s2 is valid and the steered route s1 -> s2 is connected, within the rules and free. */
        bool isSteeredMotionValid(const ompl::base::State *s1, const ompl::base::State *s2) const;

        /** True when the connected, non-empty \e path within the rules is collision free: the test, or
            every interior sample valid. */
        bool isPathFree(const ompl::base::State *s1, const ompl::base::State *s2, const SteeredPath &path,
                        const Route &route) const;
        /** The first of the samples j = 1 … n−1 (n = sampleCount(path)) that fails the validity checker;
            n when all pass. */
        unsigned int firstInvalidSample(const ompl::base::State *s1, const ompl::base::State *s2,
                                        const SteeredPath &path, unsigned int n) const;
        unsigned int sampleCount(const SteeredPath &path) const;

        const RouteStateSpace *space_;
        CollisionTest isFree_;
    };
}  // namespace flexroute

#endif
