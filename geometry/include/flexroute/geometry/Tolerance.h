#ifndef FLEXROUTE_GEOMETRY_TOLERANCE_H
#define FLEXROUTE_GEOMETRY_TOLERANCE_H

namespace flexroute
{
    /** \brief Absolute geometric tolerance [mm] for continuity, port matching and rule checks. */
    constexpr double kGeometryTolerance = 1e-9;

    /** \brief Relative tolerance used when comparing radii and lengths against rules
        (a radius r is "allowed" when |r - r_allowed| <= kRuleTolerance * r_allowed). */
    constexpr double kRuleTolerance = 1e-9;
}  // namespace flexroute

#endif
