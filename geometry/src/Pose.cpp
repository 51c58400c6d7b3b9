#include "flexroute/geometry/Pose.h"

#include <cmath>
#include <string>

#include "flexroute/common/Errors.h"
#include "flexroute/geometry/Tolerance.h"

namespace flexroute
{
    namespace
    {
        std::string formatVector(const Eigen::Vector3d &v)
        {
            return "(" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) + ")";
        }
    }  // namespace

    void requireFinite(const Eigen::Vector3d &p, const char *what)
    {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
            throw InvalidArgument(std::string(what) + " " + formatVector(p) + " is not finite");
    }

    Eigen::Vector3d normalizedDirection(const Eigen::Vector3d &v, const char *what)
    {
        requireFinite(v, what);
        const double norm = v.norm();
        if (!(norm > 1e-12))
            throw InvalidArgument(std::string(what) + " " + formatVector(v) + " has (near) zero length " +
                                  formatNumber(norm));
        return v / norm;
    }

    Pose Pose::make(const Eigen::Vector3d &position, const Eigen::Vector3d &direction)
    {
        requireFinite(position, "position");
        return {position, normalizedDirection(direction, "direction")};
    }

    bool isSamePort(const Pose &a, const Pose &b)
    {
        return (a.position - b.position).norm() <= kGeometryTolerance &&
               (a.direction.normalized() - b.direction.normalized()).norm() <= kGeometryTolerance;
    }
}  // namespace flexroute
