#include "flexroute/geometry/ManufacturingRules.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "flexroute/common/Errors.h"
#include "flexroute/geometry/Tolerance.h"

namespace flexroute
{
    ManufacturingRules::ManufacturingRules(double minBendRadius, double minStraightLength,
                                           std::vector<double> bendRadii)
      : minBendRadius_(minBendRadius), minStraightLength_(minStraightLength), bendRadii_(std::move(bendRadii))
    {
        if (!std::isfinite(minBendRadius) || minBendRadius <= 0.0)
            throw InvalidArgument("minimum bend radius r_min = " + formatNumber(minBendRadius) +
                                  " must be finite and > 0");
        if (!std::isfinite(minStraightLength) || minStraightLength < 0.0)
            throw InvalidArgument("minimum straight length l_min = " + formatNumber(minStraightLength) +
                                  " must be finite and >= 0");
        if (bendRadii_.empty())
            bendRadii_.push_back(minBendRadius);
        for (double r : bendRadii_)
        {
            if (!std::isfinite(r) || r <= 0.0)
                throw InvalidArgument("bend radius " + formatNumber(r) + " must be finite and > 0");
            if (r < minBendRadius)
                throw InvalidArgument("bend radius " + formatNumber(r) + " is below r_min = " +
                                      formatNumber(minBendRadius));
        }
        std::sort(bendRadii_.begin(), bendRadii_.end());
        bendRadii_.erase(std::unique(bendRadii_.begin(), bendRadii_.end()), bendRadii_.end());
    }

    bool ManufacturingRules::isAllowedRadius(double radius) const
    {
        return std::any_of(bendRadii_.begin(), bendRadii_.end(), [radius](double allowed) {
            return std::abs(radius - allowed) <= kRuleTolerance * allowed;
        });
    }
}  // namespace flexroute
