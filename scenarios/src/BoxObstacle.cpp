#include "flexroute/scenarios/BoxObstacle.h"

#include <cmath>

#include "PrimitiveChecks.h"

namespace flexroute
{
    BoxObstacle::BoxObstacle(const BoxSpec &spec, std::string keyPath) : Obstacle(std::move(keyPath)), spec_(spec)
    {
        detail::requireFiniteVector(spec.center, this->keyPath(), "center");
        for (int i = 0; i < 3; ++i)
            detail::requirePositive(spec.size[i], this->keyPath(), "size");
        if (!spec.rotation.allFinite() ||
            !(spec.rotation.transpose() * spec.rotation).isApprox(Eigen::Matrix3d::Identity(), 1e-9))
            throw ScenarioError("", this->keyPath() + ".rotation", "must be a finite rotation");
    }

    double BoxObstacle::signedDistance(const Eigen::Vector3d &p) const
    {
        return closest(p).distance;
    }

    DistanceResult BoxObstacle::closest(const Eigen::Vector3d &p) const
    {
        const Eigen::Vector3d half = 0.5 * spec_.size;
        const Eigen::Vector3d local = spec_.rotation.transpose() * (p - spec_.center);
        const Eigen::Vector3d clamped = local.cwiseMax(-half).cwiseMin(half);
        DistanceResult result;
        if (clamped != local)
        {
            const Eigen::Vector3d offset = local - clamped;
            result.distance = offset.norm();
            result.point = spec_.center + spec_.rotation * clamped;
            result.normal = spec_.rotation * (offset / result.distance);
            return result;
        }
        // Inside or on the surface: the nearest face is the one with the smallest gap.
        const Eigen::Vector3d gap = half - local.cwiseAbs();
        int axis = 0;
        gap.minCoeff(&axis);
        const double side = local[axis] < 0.0 ? -1.0 : 1.0;
        Eigen::Vector3d onFace = local;
        onFace[axis] = side * half[axis];
        result.distance = -gap[axis];
        result.point = spec_.center + spec_.rotation * onFace;
        result.normal = spec_.rotation.col(axis) * side;
        return result;
    }

    Eigen::AlignedBox3d BoxObstacle::boundingBox() const
    {
        const Eigen::Vector3d extent = 0.5 * (spec_.rotation.cwiseAbs() * spec_.size);
        return {spec_.center - extent, spec_.center + extent};
    }
}  // namespace flexroute
