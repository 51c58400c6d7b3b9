#include "flexroute/materials/CircularSection.h"

#include <cmath>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        constexpr double kMetresPerMillimetre = 1.0e-3;
    }  // namespace

    void CircularSection::validate() const
    {
        if (!std::isfinite(outerRadius) || outerRadius <= 0.0)
            throw InvalidArgument("section radius " + formatNumber(outerRadius) + " must be finite and > 0 [mm]");
        if (!std::isfinite(innerRadius) || innerRadius < 0.0 || innerRadius >= outerRadius)
            throw InvalidArgument("section inner_radius " + formatNumber(innerRadius) + " must be >= 0 and below the radius " +
                                  formatNumber(outerRadius) + " [mm]");
    }

    double CircularSection::area() const
    {
        const double ro = kMetresPerMillimetre * outerRadius;
        const double ri = kMetresPerMillimetre * innerRadius;
        return kPi * (ro * ro - ri * ri);
    }

    double CircularSection::secondMomentOfArea() const
    {
        const double ro = kMetresPerMillimetre * outerRadius;
        const double ri = kMetresPerMillimetre * innerRadius;
        return 0.25 * kPi * (ro * ro * ro * ro - ri * ri * ri * ri);
    }
}  // namespace flexroute
