#ifndef FLEXROUTE_SCENARIOS_ROUTECOLLISIONTEST_H
#define FLEXROUTE_SCENARIOS_ROUTECOLLISIONTEST_H

#include <functional>
#include <memory>

#include "flexroute/scenarios/World.h"
#include "flexroute/geometry/Route.h"

namespace flexroute
{
    /** \brief The pluggable collision test of RouteMotionValidator wired to \e world: a route is
        free when World::isRouteFree(route, radius + clearance, radius, lmin / 2) holds — the tube of
        radius + clearance, except along the first and last l_min / 2 of arc length (the port legs),
        where only the radius is demanded. Safe to call concurrently; keeps \e world alive.
        \throws InvalidArgument if \e world is null, radius is not finite and > 0, or clearance or
        lmin is negative or not finite. */
    std::function<bool(const Route &)> makeRouteCollisionTest(std::shared_ptr<const World> world, double radius,
                                                              double clearance, double lmin);
}  // namespace flexroute

#endif
