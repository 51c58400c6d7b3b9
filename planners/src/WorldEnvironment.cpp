#include "flexroute/planners/WorldEnvironment.h"

#include "flexroute/common/Errors.h"

namespace flexroute
{
    RoutingEnvironment makeWorldEnvironment(std::shared_ptr<const World> world, const Component &component)
    {
        if (!world)
            throw InvalidArgument("makeWorldEnvironment: the world is null");
        RoutingEnvironment environment;
        environment.bounds = world->bounds();
        const double tube = component.radius + component.clearance;
        const double port = component.radius;
        environment.isSegmentFree = [world, tube](const ConstructionSegment &s) { return world->isSegmentFree(s, tube); };
        environment.isPortSegmentFree = [world, port](const ConstructionSegment &s) {
            return world->isSegmentFree(s, port);
        };
        environment.clearanceCost = [world](const Eigen::Vector3d &p) { return world->clearanceCost(p); };
        // World::isSegmentFree reports a tube free whenever min d >= r·(1 + kTubeTolerance) and never
        // when some centre-line point has d < r (for meshes: the capsule of radius >= r around a
        // segment whose end lies within r of a triangle hits it), so these thresholds agree with it
        // exactly. d is exact (World::distance); with meshes, where an exact query walks the
        // triangle hierarchy, the distance field minus its error bound is tried first and decides
        // the grid edges away from the surfaces, and the exact query stops at the sweep's limit.
        environment.freeDistance = tube * (1.0 + World::kTubeTolerance);
        environment.blockedDistance = tube;
        environment.routeDistanceFloor = port;
        environment.distance = [world](const Eigen::Vector3d &p) { return world->distance(p); };
        environment.closestBelow = [world](const Eigen::Vector3d &p, double limit) {
            return world->closestBelow(p, limit);
        };
        if (world->triangleCount() > 0)
        {
            environment.distanceBelow = [world](const Eigen::Vector3d &p, double limit) {
                return world->distanceBelow(p, limit);
            };
            const double error = world->fieldErrorBound();
            environment.coarseDistance = [world, error](const Eigen::Vector3d &p) {
                return world->fieldDistance(p) - error;
            };
        }
        return environment;
    }
}  // namespace flexroute
