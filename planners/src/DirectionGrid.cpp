#include "flexroute/planners/DirectionGrid.h"

#include <cstdlib>
#include <numeric>
#include <string>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    int componentGcd(const Eigen::Vector3i &v)
    {
        return std::gcd(std::gcd(std::abs(v.x()), std::abs(v.y())), std::abs(v.z()));
    }

    DirectionGrid::DirectionGrid(int resolution) : resolution_(resolution)
    {
        if (resolution < 1 || resolution > 16)
            throw InvalidArgument("direction resolution N_D = " + std::to_string(resolution) +
                                  " must be in [1, 16]");
        const int n = resolution;
        const int side = 2 * n + 1;
        lookup_.assign(static_cast<std::size_t>(side) * side * side, -1);
        for (int x = -n; x <= n; ++x)
            for (int y = -n; y <= n; ++y)
                for (int z = -n; z <= n; ++z)
                {
                    const Eigen::Vector3i v(x, y, z);
                    if (componentGcd(v) != 1)
                        continue;
                    lookup_[static_cast<std::size_t>((x + n) * side * side + (y + n) * side + (z + n))] = size();
                    integer_.push_back(v);
                    unit_.push_back(v.cast<double>().normalized());
                }
        opposite_.resize(integer_.size());
        for (int i = 0; i < size(); ++i)
            opposite_[i] = lookupIndex(-integer_[i]);
    }

    int DirectionGrid::lookupIndex(const Eigen::Vector3i &primitive) const
    {
        const int n = resolution_;
        if (primitive.cwiseAbs().maxCoeff() > n)
            return -1;
        const int side = 2 * n + 1;
        return lookup_[static_cast<std::size_t>((primitive.x() + n) * side * side + (primitive.y() + n) * side +
                                                (primitive.z() + n))];
    }

    int DirectionGrid::indexOf(const Eigen::Vector3i &v) const
    {
        const int g = componentGcd(v);
        if (g == 0)
            return -1;
        return lookupIndex(v / g);
    }

    int DirectionGrid::nearest(const Eigen::Vector3d &direction) const
    {
        const Eigen::Vector3d u = direction.normalized();
        int best = 0;
        double bestDot = -2.0;
        for (int i = 0; i < size(); ++i)
        {
            const double dot = unit_[i].dot(u);
            if (dot > bestDot)
            {
                bestDot = dot;
                best = i;
            }
        }
        return best;
    }

    int DirectionGrid::find(const Eigen::Vector3d &direction, double tolerance) const
    {
        const int candidate = nearest(direction);
        return (unit_[candidate] - direction).cwiseAbs().maxCoeff() <= tolerance ? candidate : -1;
    }
}  // namespace flexroute
