#ifndef FLEXROUTE_RESULT_CONFIGURATIONSAMPLE_H
#define FLEXROUTE_RESULT_CONFIGURATIONSAMPLE_H

#include <Eigen/Core>

namespace flexroute
{
    /** \brief One sample of a component's centre-line in one configuration (a `samples` entry of
        route.json). */
    struct ConfigurationSample
    {
        double s{0.0};                                        ///< arc length from the start port [mm]
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};    ///< [mm]
        Eigen::Vector3d tangent{Eigen::Vector3d::UnitX()};    ///< unit tangent
        double curvature{0.0};                                ///< [1/mm]
        double clearance{0.0};  ///< surface-to-obstacle distance [mm]; +inf without obstacles (null in route.json)
    };
}  // namespace flexroute

#endif
