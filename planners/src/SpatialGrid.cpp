#include "flexroute/planners/SpatialGrid.h"

#include <algorithm>
#include <cmath>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    SpatialGrid::SpatialGrid(const Bounds &bounds, double spacing) : bounds_(bounds), spacing_(spacing)
    {
        if (!std::isfinite(spacing) || spacing <= 0.0)
            throw InvalidArgument("grid spacing " + formatNumber(spacing) + " must be finite and > 0");
        if (!bounds.min.allFinite() || !bounds.max.allFinite())
            throw InvalidArgument("routing bounds must be finite");
        pointCount_ = 1;
        for (int axis = 0; axis < 3; ++axis)
        {
            const double extent = bounds.max[axis] - bounds.min[axis];
            if (extent < 0.0)
                throw InvalidArgument("routing bounds are empty on axis " + std::to_string(axis) + ": max " +
                                      formatNumber(bounds.max[axis]) + " < min " + formatNumber(bounds.min[axis]));
            const double steps = std::floor(extent / spacing + 1e-9);
            if (steps + 1.0 > 1e7)
                throw InvalidArgument("grid spacing " + formatNumber(spacing) + " gives " + formatNumber(steps + 1.0) +
                                      " points on axis " + std::to_string(axis) + " (at most 1e7)");
            counts_[axis] = static_cast<int>(steps) + 1;
            pointCount_ *= counts_[axis];
        }
        if (pointCount_ > (std::int64_t(1) << 40))
            throw InvalidArgument("grid spacing " + formatNumber(spacing) + " gives " +
                                  std::to_string(pointCount_) + " grid points (at most 2^40)");
    }

    Eigen::Vector3i SpatialGrid::coordinates(std::int64_t i) const
    {
        const std::int64_t nx = counts_.x();
        const std::int64_t ny = counts_.y();
        return {static_cast<int>(i % nx), static_cast<int>((i / nx) % ny), static_cast<int>(i / (nx * ny))};
    }

    Eigen::Vector3i SpatialGrid::nearest(const Eigen::Vector3d &p) const
    {
        Eigen::Vector3i c;
        for (int axis = 0; axis < 3; ++axis)
        {
            const double t = std::round((p[axis] - bounds_.min[axis]) / spacing_);
            c[axis] = static_cast<int>(std::clamp(t, 0.0, static_cast<double>(counts_[axis] - 1)));
        }
        return c;
    }

    std::optional<Eigen::Vector3i> SpatialGrid::gridPointAt(const Eigen::Vector3d &p, double tolerance) const
    {
        const Eigen::Vector3i c = nearest(p);
        if ((position(c) - p).cwiseAbs().maxCoeff() <= tolerance)
            return c;
        return std::nullopt;
    }

    bool SpatialGrid::inBounds(const Eigen::Vector3d &p, double tolerance) const
    {
        return (p.array() >= bounds_.min.array() - tolerance).all() && (p.array() <= bounds_.max.array() + tolerance).all();
    }
}  // namespace flexroute
