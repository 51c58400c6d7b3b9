#ifndef FLEXROUTE_SCENARIOS_BOUNDS_H
#define FLEXROUTE_SCENARIOS_BOUNDS_H

#include <Eigen/Core>

namespace flexroute
{
    /** \brief An axis-aligned box [mm]. */
    struct Bounds
    {
        Eigen::Vector3d min{Eigen::Vector3d::Zero()};
        Eigen::Vector3d max{Eigen::Vector3d::Zero()};
        bool contains(const Eigen::Vector3d &p) const
        {
            return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
        }
    };
}  // namespace flexroute

#endif
