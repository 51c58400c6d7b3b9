#include "flexroute/loop/LoopOptions.h"

#include <cmath>
#include <string>

#include "flexroute/statespace/Errors.h"

namespace flexroute
{
    namespace
    {
        void require(bool ok, const char *field, double value)
        {
            if (!ok)
                throw InvalidArgument(std::string("LoopOptions::") + field + " out of range: " + std::to_string(value));
        }
    }  // namespace

    void LoopOptions::validate() const
    {
        require(std::isfinite(bendWeight) && bendWeight >= 0.0, "bendWeight", bendWeight);
        require(std::isfinite(weightLimit) && weightLimit > 0.0, "weightLimit", weightLimit);
        require(std::isfinite(bendRadiusSlack) && bendRadiusSlack >= 0.0 && bendRadiusSlack < 1.0, "bendRadiusSlack",
                bendRadiusSlack);
        require(std::isfinite(sampleSpacing) && sampleSpacing > 0.0, "sampleSpacing", sampleSpacing);
        nelderMead.validate();
        ipopt.validate();
    }
}  // namespace flexroute
