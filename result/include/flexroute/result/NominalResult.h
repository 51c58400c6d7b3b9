#ifndef FLEXROUTE_RESULT_NOMINALRESULT_H
#define FLEXROUTE_RESULT_NOMINALRESULT_H

#include <optional>
#include <vector>

#include "flexroute/common/Constants.h"
#include "flexroute/geometry/CurvePiece.h"
#include "flexroute/result/ConfigurationSample.h"

namespace flexroute
{
    /** \brief The `nominal` part of a component's result: the route the grid search found, at rest.

        Every real figure is +inf where route.json holds null. */
    struct NominalResult
    {
        /** \brief The route's arc view from the start port to the goal port (`segments`), as route.json
            holds it: start, end, length and, for arcs, center, normal, radius and angle. The tangents are
            derived from those (line: the chord's direction; arc: normal × (point − center), normalised);
            a line's radius is +inf, its angle 0, its center 0 and its normal +z. */
        std::vector<CurvePiece> segments;
        /** \brief `samples`: s, position, tangent, clearance; the curvature (not written) is that of the
            segment holding s (the earlier one at a joint). */
        std::vector<ConfigurationSample> samples;
        double length{0.0};                   ///< [mm]
        double cost{0.0};                     ///< Eq. 12 with the routing weights
        double minBendRadius{kInfinity};      ///< smallest arc radius [mm]; +inf without arcs
        double minStraightLength{kInfinity};  ///< spec convention (end runs doubled) [mm]; +inf without arcs
        double minClearance{kInfinity};       ///< minimum over the samples [mm]
        std::optional<int> bends;             ///< number of bends (an extra key of flexroute; absent when
                                              ///< a file from another tool does not hold it)
    };
}  // namespace flexroute

#endif
