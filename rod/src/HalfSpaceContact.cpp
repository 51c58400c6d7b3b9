#include "flexroute/rod/HalfSpaceContact.h"

#include "flexroute/geometry/Pose.h"

namespace flexroute
{
    HalfSpaceContact::HalfSpaceContact(const Eigen::Vector3d &pointOnPlane, const Eigen::Vector3d &outwardNormal)
      : point_(pointOnPlane), normal_(normalizedDirection(outwardNormal, "half-space normal"))
    {
        requireFinite(pointOnPlane, "half-space point");
    }

    ContactQuery HalfSpaceContact::query(const Eigen::Vector3d &point) const
    {
        ContactQuery result;
        result.distance = normal_.dot(point - point_);
        result.point = point - result.distance * normal_;
        result.normal = normal_;
        return result;
    }
}  // namespace flexroute
