#include "flexroute/scenes/MeshBuilder.h"

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace flexroute::scenes
{
    namespace
    {
        int cellCount(double extent, double cellSize)
        {
            return std::clamp(static_cast<int>(std::ceil(extent / cellSize - 1e-9)), 1, 1024);
        }

        void requirePositive(double value, const char *what)
        {
            if (!(value > 0.0) || !std::isfinite(value))
                throw InvalidArgument(std::string(what) + " must be positive and finite, got " + formatNumber(value));
        }

        /** Cosines and sines of \e segments equal steps starting at \e startAngle, one extra closing entry
            equal to the first so rings close exactly. */
        void unitCircle(int segments, double startAngle, std::vector<double> &cosines, std::vector<double> &sines)
        {
            cosines.resize(static_cast<std::size_t>(segments) + 1);
            sines.resize(cosines.size());
            for (int k = 0; k < segments; ++k)
            {
                const double angle = startAngle + 2.0 * kPi * k / segments;
                cosines[static_cast<std::size_t>(k)] = std::cos(angle);
                sines[static_cast<std::size_t>(k)] = std::sin(angle);
            }
            cosines.back() = cosines.front();
            sines.back() = sines.front();
        }
    }  // namespace

    Eigen::Vector3d MeshBuilder::perpendicular(const Eigen::Vector3d &axis)
    {
        const Eigen::Vector3d helper =
            std::abs(axis.x()) < 0.6 * axis.norm() ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        return axis.cross(helper).normalized();
    }

    void MeshBuilder::box(const Eigen::Vector3d &center, const Eigen::Vector3d &halfSize, const Eigen::Matrix3d &axes,
                          double cellSize)
    {
        requirePositive(cellSize, "box cell size");
        for (int i = 0; i < 3; ++i)
            requirePositive(halfSize[i], "box half size");
        for (int normalAxis = 0; normalAxis < 3; ++normalAxis)
        {
            const int uAxis = (normalAxis + 1) % 3, vAxis = (normalAxis + 2) % 3;
            const int nu = cellCount(2.0 * halfSize[uAxis], cellSize);
            const int nv = cellCount(2.0 * halfSize[vAxis], cellSize);
            for (const double side : {-1.0, 1.0})
            {
                const Eigen::Vector3d faceCenter = center + side * halfSize[normalAxis] * axes.col(normalAxis);
                const Eigen::Vector3d u = 2.0 * halfSize[uAxis] * axes.col(uAxis);
                // Negating v on the negative side keeps every face counter-clockwise seen from outside.
                const Eigen::Vector3d v = side * 2.0 * halfSize[vAxis] * axes.col(vAxis);
                const Eigen::Vector3d corner = faceCenter - 0.5 * u - 0.5 * v;
                surface([&](double s, double t) { return Eigen::Vector3d(corner + s * u + t * v); }, nu, nv);
            }
        }
    }

    void MeshBuilder::alignedBox(const Eigen::Vector3d &low, const Eigen::Vector3d &high, double cellSize)
    {
        box(0.5 * (low + high), 0.5 * (high - low), Eigen::Matrix3d::Identity(), cellSize);
    }

    void MeshBuilder::revolve(const Eigen::Vector3d &base, const Eigen::Vector3d &axis,
                              const std::vector<Eigen::Vector2d> &profile, int segments, double startAngle)
    {
        if (!(axis.norm() > 0.0))
            throw InvalidArgument("revolve axis must be non-zero");
        if (segments < 3)
            throw InvalidArgument("revolve needs at least 3 segments, got " + std::to_string(segments));
        if (profile.size() < 2)
            throw InvalidArgument("revolve profile needs at least 2 points, got " + std::to_string(profile.size()));
        for (const Eigen::Vector2d &point : profile)
            if (!(point.x() >= 0.0))
                throw InvalidArgument("revolve profile radius must be >= 0, got " + formatNumber(point.x()));

        const Eigen::Vector3d w = axis.normalized();
        const Eigen::Vector3d u = perpendicular(w);
        const Eigen::Vector3d v = w.cross(u);
        std::vector<double> cosines, sines;
        unitCircle(segments, startAngle, cosines, sines);
        auto ring = [&](const Eigen::Vector2d &point, std::vector<Eigen::Vector3d> &out) {
            out.resize(cosines.size());
            for (std::size_t k = 0; k < cosines.size(); ++k)
                out[k] = base + point.y() * w + point.x() * (cosines[k] * u + sines[k] * v);
        };

        std::vector<Eigen::Vector3d> lower, upper;
        ring(profile.front(), lower);
        for (std::size_t i = 1; i < profile.size(); ++i)
        {
            ring(profile[i], upper);
            const bool lowerOnAxis = profile[i - 1].x() == 0.0, upperOnAxis = profile[i].x() == 0.0;
            if (!(lowerOnAxis && upperOnAxis))
                for (std::size_t k = 0; k < static_cast<std::size_t>(segments); ++k)
                {
                    if (lowerOnAxis)
                        soup_.addTriangle(lower[k], upper[k], upper[k + 1]);
                    else if (upperOnAxis)
                        soup_.addTriangle(lower[k], upper[k], lower[k + 1]);
                    else
                        soup_.addQuad(lower[k], upper[k], upper[k + 1], lower[k + 1]);
                }
            lower.swap(upper);
        }
    }

    void MeshBuilder::cylinder(const Eigen::Vector3d &base, const Eigen::Vector3d &axis, double radius, double length,
                               int segments)
    {
        requirePositive(radius, "cylinder radius");
        requirePositive(length, "cylinder length");
        revolve(base, axis, {{0.0, 0.0}, {radius, 0.0}, {radius, length}, {0.0, length}}, segments);
    }

    void MeshBuilder::tube(const std::vector<Eigen::Vector3d> &centerLine, double radius, int sides, bool capped)
    {
        requirePositive(radius, "tube radius");
        if (sides < 3)
            throw InvalidArgument("tube needs at least 3 sides, got " + std::to_string(sides));
        if (centerLine.size() < 2)
            throw InvalidArgument("tube centre-line needs at least 2 points, got " + std::to_string(centerLine.size()));
        const std::size_t n = centerLine.size();
        for (std::size_t i = 1; i < n; ++i)
            if (!((centerLine[i] - centerLine[i - 1]).norm() > 1e-9))
                throw InvalidArgument("tube centre-line points " + std::to_string(i - 1) + " and " +
                                      std::to_string(i) + " coincide");

        std::vector<Eigen::Vector3d> tangents(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const Eigen::Vector3d &before = centerLine[i == 0 ? 0 : i - 1];
            const Eigen::Vector3d &after = centerLine[i + 1 == n ? n - 1 : i + 1];
            tangents[i] = (after - before).normalized();
        }

        std::vector<double> cosines, sines;
        unitCircle(sides, 0.0, cosines, sines);
        auto ring = [&](std::size_t i, const Eigen::Vector3d &normal, std::vector<Eigen::Vector3d> &out) {
            const Eigen::Vector3d binormal = tangents[i].cross(normal);
            out.resize(cosines.size());
            for (std::size_t k = 0; k < cosines.size(); ++k)
                out[k] = centerLine[i] + radius * (cosines[k] * normal + sines[k] * binormal);
        };

        // Double-reflection rotation-minimising frames (Wang, Juettler, Zheng, Liu 2008).
        Eigen::Vector3d normal = perpendicular(tangents[0]);
        std::vector<Eigen::Vector3d> previous, current;
        ring(0, normal, previous);
        if (capped)
            for (std::size_t k = 0; k < static_cast<std::size_t>(sides); ++k)
                soup_.addTriangle(centerLine[0], previous[k + 1], previous[k]);
        for (std::size_t i = 1; i < n; ++i)
        {
            const Eigen::Vector3d v1 = centerLine[i] - centerLine[i - 1];
            const double c1 = v1.squaredNorm();
            const Eigen::Vector3d reflectedNormal = normal - (2.0 / c1) * v1.dot(normal) * v1;
            const Eigen::Vector3d reflectedTangent = tangents[i - 1] - (2.0 / c1) * v1.dot(tangents[i - 1]) * v1;
            const Eigen::Vector3d v2 = tangents[i] - reflectedTangent;
            const double c2 = v2.squaredNorm();
            normal = c2 > 1e-18 ? Eigen::Vector3d(reflectedNormal - (2.0 / c2) * v2.dot(reflectedNormal) * v2)
                                : reflectedNormal;
            normal = (normal - normal.dot(tangents[i]) * tangents[i]).normalized();
            ring(i, normal, current);
            for (std::size_t k = 0; k < static_cast<std::size_t>(sides); ++k)
                soup_.addQuad(previous[k], previous[k + 1], current[k + 1], current[k]);
            previous.swap(current);
        }
        if (capped)
            for (std::size_t k = 0; k < static_cast<std::size_t>(sides); ++k)
                soup_.addTriangle(centerLine[n - 1], previous[k], previous[k + 1]);
    }

    void MeshBuilder::zigzagStrip(const Eigen::Vector3d &origin, const Eigen::Vector3d &along,
                                  const Eigen::Vector3d &up, const Eigen::Vector3d &across, double length,
                                  double height, double width, double pitch)
    {
        requirePositive(length, "fin strip length");
        requirePositive(pitch, "fin pitch");
        requirePositive(width, "fin strip width");
        const int halfWaves = std::max(1, static_cast<int>(std::floor(2.0 * length / pitch)));
        const double step = length / halfWaves;
        const Eigen::Vector3d side = width * across;
        for (int j = 0; j < halfWaves; ++j)
        {
            const Eigen::Vector3d a = origin + (j * step) * along + ((j % 2) * height) * up;
            const Eigen::Vector3d b = origin + ((j + 1) * step) * along + (((j + 1) % 2) * height) * up;
            soup_.addQuad(a, b, b + side, a + side);
        }
    }
}  // namespace flexroute::scenes
