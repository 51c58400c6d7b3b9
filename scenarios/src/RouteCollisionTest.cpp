#include "flexroute/scenarios/RouteCollisionTest.h"

#include <cmath>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    std::function<bool(const Route &)> makeRouteCollisionTest(std::shared_ptr<const World> world, double radius,
                                                              double clearance, double lmin)
    {
        if (!world)
            throw InvalidArgument("makeRouteCollisionTest: the world is null");
        if (!std::isfinite(radius) || radius <= 0.0)
            throw InvalidArgument("makeRouteCollisionTest: radius must be finite and > 0, got " + formatNumber(radius));
        if (!std::isfinite(clearance) || clearance < 0.0)
            throw InvalidArgument("makeRouteCollisionTest: clearance must be finite and >= 0, got " + formatNumber(clearance));
        if (!std::isfinite(lmin) || lmin < 0.0)
            throw InvalidArgument("makeRouteCollisionTest: lmin must be finite and >= 0, got " + formatNumber(lmin));
        return [world = std::move(world), radius, clearance, lmin](const Route &route) {
            return world->isRouteFree(route, radius + clearance, radius, 0.5 * lmin);
        };
    }
}  // namespace flexroute
