#include "flexroute/scenarios/SphereObstacle.h"

#include "PrimitiveChecks.h"

namespace flexroute
{
    SphereObstacle::SphereObstacle(const SphereSpec &spec, std::string keyPath)
      : Obstacle(std::move(keyPath)), spec_(spec)
    {
        detail::requireFiniteVector(spec.center, this->keyPath(), "center");
        detail::requirePositive(spec.radius, this->keyPath(), "radius");
    }

    double SphereObstacle::signedDistance(const Eigen::Vector3d &p) const
    {
        return (p - spec_.center).norm() - spec_.radius;
    }

    DistanceResult SphereObstacle::closest(const Eigen::Vector3d &p) const
    {
        const Eigen::Vector3d offset = p - spec_.center;
        const double n = offset.norm();
        DistanceResult result;
        result.normal = n > 0.0 ? Eigen::Vector3d(offset / n) : Eigen::Vector3d::UnitZ();
        result.point = spec_.center + spec_.radius * result.normal;
        result.distance = n - spec_.radius;
        return result;
    }

    Eigen::AlignedBox3d SphereObstacle::boundingBox() const
    {
        const Eigen::Vector3d r = Eigen::Vector3d::Constant(spec_.radius);
        return {spec_.center - r, spec_.center + r};
    }
}  // namespace flexroute
