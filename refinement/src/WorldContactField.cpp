#include "flexroute/refinement/WorldContactField.h"

#include "flexroute/scenarios/World.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    WorldContactField::WorldContactField(std::shared_ptr<const World> world) : world_(std::move(world))
    {
        if (!world_)
            throw InvalidArgument("WorldContactField needs a world (got null)");
    }

    ContactQuery WorldContactField::query(const Eigen::Vector3d &point) const
    {
        const DistanceResult closest = world_->closest(point);
        ContactQuery result;
        result.distance = closest.distance;
        result.point = closest.point;
        result.normal = closest.normal;
        return result;
    }
}  // namespace flexroute
