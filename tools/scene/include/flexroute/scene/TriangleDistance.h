#ifndef FLEXROUTE_SCENE_TRIANGLE_DISTANCE_H
#define FLEXROUTE_SCENE_TRIANGLE_DISTANCE_H

#include "flexroute/scene/TriangleSoup.h"

#include <Eigen/Core>

namespace flexroute::scene
{
    /** \brief The point of triangle (a, b, c) closest to \e p (Ericson, Real-Time Collision Detection
        5.1.5); works for degenerate triangles too. */
    Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d &p, const Eigen::Vector3d &a,
                                           const Eigen::Vector3d &b, const Eigen::Vector3d &c);

    /** \brief The distance between the segments [p1, q1] and [p2, q2] (either may be a point). */
    double segmentSegmentDistance(const Eigen::Vector3d &p1, const Eigen::Vector3d &q1, const Eigen::Vector3d &p2,
                                  const Eigen::Vector3d &q2);

    /** \brief The exact distance between the segment [p, q] and the triangle (a, b, c): zero when the
        segment pierces it, else the smallest of the end-point-to-triangle and segment-to-edge
        distances. */
    double segmentTriangleDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &q, const Eigen::Vector3d &a,
                                   const Eigen::Vector3d &b, const Eigen::Vector3d &c);

    /** \brief min(cutoff, distance from the segment [p, q] to the nearest triangle of \e soup), by
        brute force over all triangles, skipping those whose bounding box is farther than \e cutoff.
        Exact whenever the result is below \e cutoff. A point is the segment with p = q. */
    double segmentSoupDistance(const TriangleSoup &soup, const Eigen::Vector3d &p, const Eigen::Vector3d &q,
                               double cutoff);
}  // namespace flexroute::scene

#endif
