#ifndef FLEXROUTE_ROD_CENTERLINE_H
#define FLEXROUTE_ROD_CENTERLINE_H

#include <vector>

#include <Eigen/Core>

namespace flexroute
{
    class Route;

    /** \brief A discretised centre-line [mm]: the nodes of a rod, their arc lengths and the port
        tangents. The input of CosseratRod; built from a Route or from explicit nodes. */
    struct CenterLine
    {
        std::vector<Eigen::Vector3d> nodes;   ///< N + 1 >= 3 node positions [mm]
        std::vector<double> arcLength;        ///< s_i [mm], strictly increasing from 0
        Eigen::Vector3d startTangent{Eigen::Vector3d::UnitX()};  ///< unit tangent at the start port
        Eigen::Vector3d endTangent{Eigen::Vector3d::UnitX()};    ///< unit tangent at the end port

        /** \brief \e elements equal arc-length cells of \e route; tangents from the route.
            \throws InvalidArgument if the route is empty or of zero length or elements < 2. */
        static CenterLine fromRoute(const Route &route, int elements);

        /** \brief Explicit nodes; arc length = cumulative chord length; tangents = first and last
            chord directions unless given. \throws InvalidArgument as validate(). */
        static CenterLine fromPolyline(const std::vector<Eigen::Vector3d> &nodes);

        /** \brief A smooth curve of arc length \e length [mm] from \e startPosition leaving along
            \e startTangent to \e endPosition arriving along \e endTangent: the cubic Hermite curve whose
            two tangent magnitudes (equal) make its length \e length, sampled at \e elements equal
            arc-length cells (arc lengths exact, nodes on the curve to 1e-9 of the length). The default
            start of a rod held at two poses (rod-only use: clamp frames, then a cold solve).
            \throws InvalidArgument unless the inputs are finite, the tangents non-zero, elements >= 2
            and \e length exceeds the distance of the two positions. */
        static CenterLine between(const Eigen::Vector3d &startPosition, const Eigen::Vector3d &startTangent,
                                  const Eigen::Vector3d &endPosition, const Eigen::Vector3d &endTangent, double length,
                                  int elements);

        /** \brief Total arc length [mm]. */
        double length() const { return arcLength.empty() ? 0.0 : arcLength.back(); }

        /** \brief \throws InvalidArgument unless there are >= 3 finite nodes, as many strictly increasing
            arc lengths starting at 0, no zero-length chord and unit (finite, non-zero) tangents. */
        void validate() const;
    };
}  // namespace flexroute

#endif
