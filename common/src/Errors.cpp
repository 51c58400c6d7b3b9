#include "flexroute/common/Errors.h"

#include <cstdio>

namespace flexroute
{
    std::string formatNumber(double value)
    {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.10g", value);
        return buffer;
    }
}  // namespace flexroute
