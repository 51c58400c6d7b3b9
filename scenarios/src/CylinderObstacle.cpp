#include "flexroute/scenarios/CylinderObstacle.h"

#include <algorithm>
#include <cmath>

#include "PrimitiveChecks.h"

namespace flexroute
{
    CylinderObstacle::CylinderObstacle(const CylinderSpec &spec, std::string keyPath)
      : Obstacle(std::move(keyPath)), spec_(spec)
    {
        detail::requireFiniteVector(spec.center, this->keyPath(), "center");
        spec_.axis = detail::requireUnitAxis(spec.axis, this->keyPath(), "axis");
        detail::requirePositive(spec.radius, this->keyPath(), "radius");
        detail::requirePositive(spec.length, this->keyPath(), "length");
    }

    double CylinderObstacle::signedDistance(const Eigen::Vector3d &p) const
    {
        return closest(p).distance;
    }

    // Works in the half plane through the axis and p: radial coordinate rho >= 0, axial coordinate z.
    DistanceResult CylinderObstacle::closest(const Eigen::Vector3d &p) const
    {
        const Eigen::Vector3d offset = p - spec_.center;
        const double z = offset.dot(spec_.axis);
        const Eigen::Vector3d radial = offset - z * spec_.axis;
        const double rho = radial.norm();
        const Eigen::Vector3d radialUnit = rho > 0.0 ? Eigen::Vector3d(radial / rho) : detail::anyPerpendicular(spec_.axis);
        const double halfLength = 0.5 * spec_.length;
        const double radialGap = rho - spec_.radius;      // > 0 outside the mantle
        const double axialGap = std::abs(z) - halfLength;  // > 0 beyond a cap
        const double capSide = z < 0.0 ? -1.0 : 1.0;

        DistanceResult result;
        if (radialGap > 0.0 || axialGap > 0.0)
        {
            const double zc = std::clamp(z, -halfLength, halfLength);
            const double rc = std::min(rho, spec_.radius);
            result.point = spec_.center + zc * spec_.axis + rc * radialUnit;
            const Eigen::Vector3d away = p - result.point;
            result.distance = away.norm();
            result.normal = away / result.distance;
            return result;
        }
        if (radialGap > axialGap)
        {
            result.distance = radialGap;
            result.point = spec_.center + z * spec_.axis + spec_.radius * radialUnit;
            result.normal = radialUnit;
        }
        else
        {
            result.distance = axialGap;
            result.point = p + (capSide * halfLength - z) * spec_.axis;
            result.normal = capSide * spec_.axis;
        }
        return result;
    }

    Eigen::AlignedBox3d CylinderObstacle::boundingBox() const
    {
        // Per axis: half length along the axis plus the disc's extent sqrt(1 - a_i^2) * r.
        const Eigen::Vector3d a = spec_.axis;
        Eigen::Vector3d extent;
        for (int i = 0; i < 3; ++i)
            extent[i] = 0.5 * spec_.length * std::abs(a[i]) + spec_.radius * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
        return {spec_.center - extent, spec_.center + extent};
    }
}  // namespace flexroute
