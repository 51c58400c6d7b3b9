#include "flexroute/refinement/WorldContactField.h"

#include "flexroute/scenarios/Obstacle.h"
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

    void WorldContactField::queryAll(const Eigen::Vector3d &point, double reach, std::vector<ContactQuery> &contacts) const
    {
        const DistanceResult nearest = world_->closest(point);
        contacts.assign(1, ContactQuery{nearest.distance, nearest.point, nearest.normal});
        if (!(nearest.distance < reach))
            return;  // nothing else can be nearer than the nearest
        for (std::size_t i = 0; i < world_->obstacleCount(); ++i)
        {
            if (static_cast<int>(i) == nearest.obstacle)
                continue;
            const Obstacle &obstacle = world_->obstacle(i);
            if (!(distanceToBox(obstacle.boundingBox(), point) < reach))
                continue;
            const DistanceResult other = obstacle.closest(point);
            if (other.distance < reach)
                contacts.push_back(ContactQuery{other.distance, other.point, other.normal});
        }
    }
}  // namespace flexroute
