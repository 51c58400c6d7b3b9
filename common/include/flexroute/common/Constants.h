#ifndef FLEXROUTE_COMMON_CONSTANTS_H
#define FLEXROUTE_COMMON_CONSTANTS_H

#include <limits>

#include <boost/math/constants/constants.hpp>

namespace flexroute
{
    /** \brief π in double precision. */
    inline constexpr double kPi = boost::math::double_constants::pi;

    /** \brief Positive infinity: the cost of what cannot be reached, the clearance of empty space. */
    inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace flexroute

#endif
