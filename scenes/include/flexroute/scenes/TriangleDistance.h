#ifndef FLEXROUTE_SCENES_TRIANGLEDISTANCE_H
#define FLEXROUTE_SCENES_TRIANGLEDISTANCE_H

#include "flexroute/scenes/TriangleSoup.h"
#include "flexroute/scenarios/TriangleBvh.h"

#include <Eigen/Core>

namespace flexroute::scenes
{
    /** \brief Point–triangle and segment–triangle distances are the world model's own
        (flexroute/scenarios/TriangleBvh.h), so the generator's clearance checks measure exactly
        what routing will. */
    using flexroute::closestPointOnTriangle;
    using flexroute::segmentTriangleDistance;

    /** \brief min(cutoff, distance from the segment [p, q] to the nearest triangle of \e soup), by
        brute force over all triangles, skipping those whose bounding box is farther than \e cutoff.
        Exact whenever the result is below \e cutoff. A point is the segment with p = q. */
    double segmentSoupDistance(const TriangleSoup &soup, const Eigen::Vector3d &p, const Eigen::Vector3d &q,
                               double cutoff);
}  // namespace flexroute::scenes

#endif
