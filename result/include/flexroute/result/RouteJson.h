#ifndef FLEXROUTE_RESULT_ROUTEJSON_H
#define FLEXROUTE_RESULT_ROUTEJSON_H

#include <nlohmann/json.hpp>

#include "flexroute/scenarios/Scenario.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/geometry/Route.h"

namespace flexroute
{
    /** \brief Spacing of route.json samples [mm]; the format demands at most 1 mm. */
    constexpr double kSampleSpacing = 1.0;

    /** \brief The `nominal` object of route.json (docs/route.md) for \e route in \e world:
        segments (lines and arcs), samples with clearance, and the route's figures. */
    nlohmann::json nominalJson(const Route &route, double cost, const Component &component, const World &world);

    /** \brief A JSON array [x, y, z]. */
    nlohmann::json vectorJson(const Eigen::Vector3d &v);
}  // namespace flexroute

#endif
