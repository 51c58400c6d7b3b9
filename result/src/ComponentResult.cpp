#include "flexroute/result/ComponentResult.h"

namespace flexroute
{
    std::vector<SampledConfiguration> ComponentResult::configurations() const
    {
        std::vector<SampledConfiguration> out;
        if (!nominal)
            return out;
        out.push_back({"nominal", nominal->samples});
        if (refined)
            out.push_back({"refined", refined->samples});
        return out;
    }
}  // namespace flexroute
