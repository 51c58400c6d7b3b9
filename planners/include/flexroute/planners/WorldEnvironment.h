#ifndef FLEXROUTE_PLANNERS_WORLDENVIRONMENT_H
#define FLEXROUTE_PLANNERS_WORLDENVIRONMENT_H

#include <memory>

#include "flexroute/planners/RoutingEnvironment.h"
#include "flexroute/scenarios/Scenario.h"
#include "flexroute/scenarios/World.h"

namespace flexroute
{
    /** \brief The routing environment of a World for \e component: segments are tested with the tube
        radius + clearance, port legs with the bare radius (the spec exempts them from the extra
        clearance), φ is World::clearanceCost, the bounds are World::bounds(), distance is World::distance for worlds of primitives (cheap) and
        fieldDistance − fieldErrorBound (a lower bound) for worlds with meshes, with the thresholds of
        World::isSegmentFree's tolerance (free above r·(1 + kTubeTolerance), colliding below r), closestBelow is
        World::closestBelow (the polisher's exact distances and gradients). The functions hold
        \e world alive. \throws InvalidArgument if world is null. */
    RoutingEnvironment makeWorldEnvironment(std::shared_ptr<const World> world, const Component &component);
}  // namespace flexroute

#endif
