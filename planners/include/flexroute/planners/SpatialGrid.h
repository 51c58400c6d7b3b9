#ifndef FLEXROUTE_PLANNERS_SPATIALGRID_H
#define FLEXROUTE_PLANNERS_SPATIALGRID_H

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "flexroute/scenarios/Scenario.h"

namespace flexroute
{
    /** \brief The spatial grid V_p of the paper's §3.4: a uniform rectangular grid of step \e spacing
        anchored at the lower corner of the routing bounds, p(i, j, k) = bounds.min + h·(i, j, k) with
        0 <= i < nx etc., nx = floor((max_x - min_x)/h) + 1. Every grid point lies inside the bounds.

        Points are addressed by integer coordinates (Eigen::Vector3i) or by a linear index
        i + nx·(j + ny·k). */
    class SpatialGrid
    {
    public:
        /** \brief \throws InvalidArgument if spacing <= 0 or not finite, the bounds are not finite or
            empty (max < min on an axis), or the grid would have more than 2^40 points. */
        SpatialGrid(const Bounds &bounds, double spacing);

        /** \brief The routing bounds the grid spans. */
        const Bounds &bounds() const { return bounds_; }
        /** \brief h [mm]. */
        double spacing() const { return spacing_; }
        /** \brief (nx, ny, nz). */
        const Eigen::Vector3i &counts() const { return counts_; }
        /** \brief nx·ny·nz. */
        std::int64_t pointCount() const { return pointCount_; }

        /** \brief True when \e c is a grid point (0 <= c < counts). */
        bool contains(const Eigen::Vector3i &c) const
        {
            return c.x() >= 0 && c.y() >= 0 && c.z() >= 0 && c.x() < counts_.x() && c.y() < counts_.y() &&
                   c.z() < counts_.z();
        }

        /** \brief Linear index of the grid point \e c (precondition: contains(c)). */
        std::int64_t index(const Eigen::Vector3i &c) const
        {
            return c.x() + static_cast<std::int64_t>(counts_.x()) * (c.y() + static_cast<std::int64_t>(counts_.y()) * c.z());
        }

        /** \brief Integer coordinates of the linear index \e i (precondition: 0 <= i < pointCount()). */
        Eigen::Vector3i coordinates(std::int64_t i) const;

        /** \brief Position of the grid point \e c [mm]. */
        Eigen::Vector3d position(const Eigen::Vector3i &c) const
        {
            return bounds_.min + spacing_ * c.cast<double>();
        }

        /** \brief The grid point nearest to \e p, clamped into the grid. */
        Eigen::Vector3i nearest(const Eigen::Vector3d &p) const;

        /** \brief The grid point at \e p when p is within \e tolerance of one, otherwise nullopt. */
        std::optional<Eigen::Vector3i> gridPointAt(const Eigen::Vector3d &p, double tolerance = 1e-9) const;

        /** \brief True when \e p lies inside the bounds expanded by \e tolerance. */
        bool inBounds(const Eigen::Vector3d &p, double tolerance = 1e-9) const;

    private:
        Bounds bounds_;
        double spacing_;
        Eigen::Vector3i counts_;
        std::int64_t pointCount_;
    };
}  // namespace flexroute

#endif
