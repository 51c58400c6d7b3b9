#ifndef FLEXROUTE_RESULT_CENTRELINE_H
#define FLEXROUTE_RESULT_CENTRELINE_H

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "flexroute/geometry/CurvePiece.h"

namespace flexroute
{
    /** \brief One sample of a component centre-line as the writers consume it. */
    struct CentrelineSample
    {
        double s{0.0};                                        ///< arc length from the start port [mm]
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};    ///< [mm]
        Eigen::Vector3d tangent{Eigen::Vector3d::UnitX()};    ///< unit tangent
        double curvature{0.0};                                ///< [1/mm]
        double clearance{0.0};  ///< surface-to-obstacle distance [mm]; +inf without obstacles
    };

    /** \brief A named configuration of the component: "nominal" or "refined". */
    struct Configuration
    {
        std::string name;
        std::vector<CentrelineSample> samples;
    };

    /** \brief Reads `nominal.segments` of a route.json object (docs/route.md) into curve pieces,
        exactly as written (no repair, no merging). Arcs keep the JSON's start, center, normal,
        radius and angle; their end tangent is derived from them.
        \throws InvalidArgument naming the key (e.g. `nominal.segments[3].radius`) when a key is
        missing, not a number / 3-vector, not finite, or `type` is not "line" or "arc". */
    std::vector<CurvePiece> piecesFromRouteJson(const nlohmann::json &route);

    /** \brief The sampled configurations of a route.json object: "nominal" (curvature taken from
        the segment that holds each s) and, when present, "refined". A null clearance reads as +inf.
        \throws InvalidArgument naming the key when a sample is malformed or `nominal` is missing. */
    std::vector<Configuration> configurationsFromRouteJson(const nlohmann::json &route);
}  // namespace flexroute

#endif
