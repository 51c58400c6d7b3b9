#include "flexroute/rod/BoxContact.h"

#include <limits>

#include "flexroute/common/Errors.h"
#include "flexroute/geometry/Pose.h"

namespace flexroute
{
    BoxContact::BoxContact(const Eigen::Vector3d &min, const Eigen::Vector3d &max) : min_(min), max_(max)
    {
        requireFinite(min, "box min corner");
        requireFinite(max, "box max corner");
        for (int axis = 0; axis < 3; ++axis)
            if (!(min[axis] < max[axis]))
                throw InvalidArgument("box min corner " + formatNumber(min[axis]) + " must be < max corner " +
                                      formatNumber(max[axis]) + " in axis " + std::to_string(axis));
    }

    ContactQuery BoxContact::query(const Eigen::Vector3d &point) const
    {
        ContactQuery result;
        const Eigen::Vector3d clamped = point.cwiseMax(min_).cwiseMin(max_);
        const Eigen::Vector3d offset = point - clamped;
        const double outside = offset.norm();
        if (outside > 0.0)
        {
            result.distance = outside;
            result.point = clamped;
            result.normal = offset / outside;
            return result;
        }
        // Inside: the nearest face decides (ties go to the lowest axis, min face first).
        double best = std::numeric_limits<double>::infinity();
        for (int axis = 0; axis < 3; ++axis)
        {
            const double toMin = point[axis] - min_[axis];
            const double toMax = max_[axis] - point[axis];
            if (toMin < best)
            {
                best = toMin;
                result.normal = -Eigen::Vector3d::Unit(axis);
                result.point = point;
                result.point[axis] = min_[axis];
            }
            if (toMax < best)
            {
                best = toMax;
                result.normal = Eigen::Vector3d::Unit(axis);
                result.point = point;
                result.point[axis] = max_[axis];
            }
        }
        result.distance = -best;
        return result;
    }
}  // namespace flexroute
