#include "flexroute/planners/RouteRequest.h"

#include <cmath>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    RouteRequest RouteRequest::fromScenario(const Scenario &scenario)
    {
        RouteRequest request;
        request.start = scenario.start;
        request.goal = scenario.goal;
        request.rules = scenario.component.rules();
        request.tubeRadius = scenario.component.radius;
        return request;
    }

    void RouteRequest::validate() const
    {
        if (!std::isfinite(tubeRadius) || tubeRadius <= 0.0)
            throw InvalidArgument("route request: tube radius = " + formatNumber(tubeRadius) +
                                  " must be finite and > 0");

    }
}  // namespace flexroute
