#include "flexroute/planners/WorldValidityChecker.h"

#include <cmath>

#include "flexroute/common/Errors.h"
#include "flexroute/statespace/PoseStateSpace.h"

namespace flexroute
{
    WorldValidityChecker::WorldValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const World> world,
                                               double radius, double requiredClearance, PositionExtractor position)
      : ompl::base::StateValidityChecker(si)
      , world_(std::move(world))
      , radius_(radius)
      , requiredClearance_(requiredClearance)
      , position_(std::move(position))
    {
        if (!world_)
            throw InvalidArgument("WorldValidityChecker: the world is null");
        if (!std::isfinite(radius) || radius <= 0.0)
            throw InvalidArgument("WorldValidityChecker: radius must be finite and > 0, got " + formatNumber(radius));
        if (!std::isfinite(requiredClearance) || requiredClearance < 0.0)
            throw InvalidArgument("WorldValidityChecker: clearance must be finite and >= 0, got " +
                                  formatNumber(requiredClearance));
        if (!position_)
            position_ = [](const ompl::base::State *state) { return PoseStateSpace::getPose(state).position; };
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    bool WorldValidityChecker::isValid(const ompl::base::State *state) const
    {
        const Eigen::Vector3d p = position_(state);
        return p.allFinite() && world_->bounds().contains(p) && world_->distance(p) >= radius_ + requiredClearance_;
    }

    double WorldValidityChecker::clearance(const ompl::base::State *state) const
    {
        return world_->distance(position_(state)) - radius_ - requiredClearance_;
    }
}  // namespace flexroute
