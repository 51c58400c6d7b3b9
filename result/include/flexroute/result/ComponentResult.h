#ifndef FLEXROUTE_RESULT_COMPONENTRESULT_H
#define FLEXROUTE_RESULT_COMPONENTRESULT_H

#include <optional>
#include <string>
#include <vector>

#include "flexroute/result/NominalResult.h"
#include "flexroute/result/RefinedResult.h"
#include "flexroute/result/ResultStatus.h"
#include "flexroute/result/RouteStats.h"
#include "flexroute/result/SampledConfiguration.h"

namespace flexroute
{
    /** \brief The result of routing one component: what `flexroute-route/1` holds at its top level
        besides `format` and `scenario`, and what one entry of `components` holds in
        `flexroute-route/2` (shared spec route.md). */
    struct ComponentResult
    {
        std::string name;  ///< the component's name (for /1: the scenario's)
        ResultStatus status{ResultStatus::NoRoute};
        std::string message;
        std::optional<NominalResult> nominal;  ///< present when solved
        std::optional<RefinedResult> refined;  ///< present when refinement ran
        RouteStats stats;

        /** \brief The sampled configurations the engineer outputs draw: "nominal" and, when present,
            "refined" (copies of their samples); empty without a nominal route. */
        std::vector<SampledConfiguration> configurations() const;
    };
}  // namespace flexroute

#endif
