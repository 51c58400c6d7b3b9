#ifndef FLEXROUTE_RESULT_SAMPLEDCONFIGURATION_H
#define FLEXROUTE_RESULT_SAMPLEDCONFIGURATION_H

#include <string>
#include <vector>

#include "flexroute/result/ConfigurationSample.h"

namespace flexroute
{
    /** \brief A named, sampled configuration of the component — "nominal" (the route at rest) or
        "refined" (in equilibrium) — as the engineer outputs draw it. */
    struct SampledConfiguration
    {
        std::string name;
        std::vector<ConfigurationSample> samples;  ///< from s = 0 to the configuration's length
    };
}  // namespace flexroute

#endif
