#ifndef FLEXROUTE_RESULT_REFINEDJSON_H
#define FLEXROUTE_RESULT_REFINEDJSON_H

#include <nlohmann/json.hpp>

#include "flexroute/loop/RoutingLoopResult.h"

namespace flexroute
{
    /** \brief The `refined` object of route.json (docs/shared spec route.md) for a loop result in which
        refinement ran: design (length_scale, twist_start, twist_goal), length, min_bend_radius,
        min_clearance, contact_energy, feasible, feedback_iterations and samples (s, position,
        tangent, curvature [1/mm], clearance) of q*; extra keys: status, message, optimizer,
        objective, weights, before (q's figures) and iterations (one record per pass).
        Non-finite numbers (a straight rod's bend radius, clearance without obstacles) become null.
        \throws InvalidArgument if result.refined is false (route.json then has no `refined`). */
    nlohmann::json refinedJson(const RoutingLoopResult &result);
}  // namespace flexroute

#endif
