#include "flexroute/scenarios/TorusObstacle.h"

#include <algorithm>
#include <cmath>

#include "PrimitiveChecks.h"

namespace flexroute
{
    TorusObstacle::TorusObstacle(const TorusSpec &spec, std::string keyPath)
      : Obstacle(std::move(keyPath)), spec_(spec)
    {
        detail::requireFiniteVector(spec.center, this->keyPath(), "center");
        spec_.axis = detail::requireUnitAxis(spec.axis, this->keyPath(), "axis");
        detail::requirePositive(spec.majorRadius, this->keyPath(), "major_radius");
        detail::requirePositive(spec.minorRadius, this->keyPath(), "minor_radius");
        if (spec.minorRadius >= spec.majorRadius)
            throw ScenarioError("", this->keyPath() + ".minor_radius",
                                "must be < major_radius (" + formatNumber(spec.majorRadius) + "), got " +
                                    formatNumber(spec.minorRadius));
    }

    double TorusObstacle::signedDistance(const Eigen::Vector3d &p) const
    {
        const Eigen::Vector3d offset = p - spec_.center;
        const double z = offset.dot(spec_.axis);
        const double rho = (offset - z * spec_.axis).norm();
        return std::hypot(rho - spec_.majorRadius, z) - spec_.minorRadius;
    }

    // The nearest point of the core circle (radius R about the axis) is the projection of p's radial
    // direction onto it; the torus surface point lies on the ray from there towards p.
    DistanceResult TorusObstacle::closest(const Eigen::Vector3d &p) const
    {
        const Eigen::Vector3d offset = p - spec_.center;
        const double z = offset.dot(spec_.axis);
        const Eigen::Vector3d radial = offset - z * spec_.axis;
        const double rho = radial.norm();
        const Eigen::Vector3d radialUnit = rho > 0.0 ? Eigen::Vector3d(radial / rho) : detail::anyPerpendicular(spec_.axis);
        const Eigen::Vector3d core = spec_.center + spec_.majorRadius * radialUnit;
        const Eigen::Vector3d fromCore = p - core;
        const double n = fromCore.norm();
        DistanceResult result;
        result.normal = n > 0.0 ? Eigen::Vector3d(fromCore / n) : radialUnit;
        result.point = core + spec_.minorRadius * result.normal;
        result.distance = n - spec_.minorRadius;
        return result;
    }

    Eigen::AlignedBox3d TorusObstacle::boundingBox() const
    {
        const Eigen::Vector3d a = spec_.axis;
        Eigen::Vector3d extent;
        for (int i = 0; i < 3; ++i)
            extent[i] = spec_.majorRadius * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i])) + spec_.minorRadius;
        return {spec_.center - extent, spec_.center + extent};
    }
}  // namespace flexroute
