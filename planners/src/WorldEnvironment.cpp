#include "flexroute/planners/WorldEnvironment.h"

#include "flexroute/statespace/Errors.h"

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
        // when some centre-line point has d < r, so these thresholds agree with it exactly. Exact
        // distances are cheap for primitives; with meshes the distance field minus its error bound
        // is the (still valid) lower bound, and the collision shortcut is left to the tube test.
        environment.freeDistance = tube * (1.0 + World::kTubeTolerance);
        if (world->triangleCount() == 0)
        {
            environment.distance = [world](const Eigen::Vector3d &p) { return world->distance(p); };
            environment.blockedDistance = tube;
        }
        else
        {
            const double error = world->fieldErrorBound();
            environment.distance = [world, error](const Eigen::Vector3d &p) { return world->fieldDistance(p) - error; };
        }
        return environment;
    }
}  // namespace flexroute
