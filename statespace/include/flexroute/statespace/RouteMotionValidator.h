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
    /** \brief OMPL motion validator for a RouteStateSpace: a motion is the steered route between two
        states, and it is valid when
        - both end states pass the space information's state validity checker,
        - the pair is connected by Steering,
        - the route satisfies the manufacturing rules of the space (Route::checkManufacturing), and
        - the pluggable collision test reports the route free.

        The collision test receives whole routes (the world model tests tubes along them); it must be
        monotone — every prefix of a free route is free — which any swept-volume test is, and it must
        be safe to call concurrently when the planner is multi-threaded. Without a collision test
        every route is free.

        Install it with si->setMotionValidator(std::make_shared<RouteMotionValidator>(si, test));
        OMPL's SpaceInformation would otherwise fall back to a DiscreteMotionValidator. */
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

        /** \brief Replaces the collision test (an empty function: every route is free). Not thread
            safe with respect to concurrent checkMotion() calls. */
        void setCollisionTest(CollisionTest isFree) { isFree_ = std::move(isFree); }

        /** \brief True when the motion from \e s1 to \e s2 is valid (see the class comment). */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /** \brief As checkMotion(s1, s2); on failure also reports the last valid state along the
            route (sampled validSegmentCount() times at equal arc-length steps) and its fraction t of
            the route length: the largest sample whose states up to it are all valid and whose route
            prefix is collision free. An unconnected pair, a rule-breaking route or an invalid \e s1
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

        bool routeIsValid(const SteeredPath &path, Route &route) const;
        bool isFree(const Route &route) const { return !isFree_ || isFree_(route); }

        const RouteStateSpace *space_;
        CollisionTest isFree_;
    };
}  // namespace flexroute

#endif
