#ifndef FLEXROUTE_PLANNERS_WORLDVALIDITYCHECKER_H
#define FLEXROUTE_PLANNERS_WORLDVALIDITYCHECKER_H

#include <functional>
#include <memory>

#include <Eigen/Core>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "flexroute/scenarios/World.h"

namespace flexroute
{
    /** \brief OMPL state validity checker over a World for R³×S² states (PoseStateSpace,
        RouteStateSpace or any space given a position extractor).

        A state is valid when its position lies inside World::bounds() and World::distance(position)
        >= radius + requiredClearance. Pass requiredClearance = 0 (the default) for routing: the
        ports must stay valid although the spec exempts them from the clearance, and the clearance
        along the route is enforced by the route collision test (makeRouteCollisionTest).
        clearance() returns distance − radius − requiredClearance (>= 0 exactly when the distance
        condition holds). Thread safe. */
    class WorldValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /** \brief Extracts the position [mm] of a state. */
        using PositionExtractor = std::function<Eigen::Vector3d(const ompl::base::State *)>;

        /** \brief A checker for states of \e si. An empty \e position uses PoseStateSpace::getPose
            (valid for PoseStateSpace and RouteStateSpace states).
            \throws InvalidArgument if \e world is null, radius is not finite and > 0 or the
            clearance is negative or not finite. */
        WorldValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const World> world, double radius,
                             double requiredClearance = 0.0, PositionExtractor position = {});

        bool isValid(const ompl::base::State *state) const override;
        double clearance(const ompl::base::State *state) const override;

    private:
        std::shared_ptr<const World> world_;
        double radius_;
        double requiredClearance_;
        PositionExtractor position_;
    };
}  // namespace flexroute

#endif
