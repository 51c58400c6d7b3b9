#ifndef FLEXROUTE_SCENES_AXISALIGNEDBOX_H
#define FLEXROUTE_SCENES_AXISALIGNEDBOX_H

#include <Eigen/Core>

#include <limits>

namespace flexroute::scenes
{
    /** \brief An axis-aligned box [min, max] in millimetres. A default-constructed box is empty
        (min = +inf, max = -inf) and grows with extend(). */
    struct AxisAlignedBox
    {
        /** \brief The lower corner. */
        Eigen::Vector3d min{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity())};
        /** \brief The upper corner. */
        Eigen::Vector3d max{Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};

        /** \brief Grows the box to contain \e point. */
        void extend(const Eigen::Vector3d &point)
        {
            min = min.cwiseMin(point);
            max = max.cwiseMax(point);
        }

        /** \brief True when \e point lies inside the box or on its surface. */
        bool contains(const Eigen::Vector3d &point) const
        {
            return (point.array() >= min.array()).all() && (point.array() <= max.array()).all();
        }

        /** \brief Euclidean distance from \e point to the box (0 inside). */
        double distanceTo(const Eigen::Vector3d &point) const
        {
            const Eigen::Vector3d below = (min - point).cwiseMax(0.0);
            const Eigen::Vector3d above = (point - max).cwiseMax(0.0);
            return (below + above).norm();
        }
    };
}  // namespace flexroute::scenes

#endif
