#include "flexroute/scenes/CatmullRomSpline.h"

#include "flexroute/common/Errors.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace flexroute::scenes
{
    CatmullRomSpline::CatmullRomSpline(std::vector<Eigen::Vector3d> points)
    {
        if (points.size() < 2)
            throw InvalidArgument("a spline needs at least 2 points, got " + std::to_string(points.size()));
        for (std::size_t i = 1; i < points.size(); ++i)
            if (!((points[i] - points[i - 1]).norm() > 1e-6))
                throw InvalidArgument("spline control points " + std::to_string(i - 1) + " and " + std::to_string(i) +
                                      " coincide");
        const std::size_t n = points.size();
        points_.reserve(n + 2);
        points_.push_back(2.0 * points[0] - points[1]);
        points_.insert(points_.end(), points.begin(), points.end());
        points_.push_back(2.0 * points[n - 1] - points[n - 2]);
    }

    Eigen::Vector3d CatmullRomSpline::evaluate(std::size_t span, double fraction) const
    {
        const Eigen::Vector3d &p0 = points_[span], &p1 = points_[span + 1], &p2 = points_[span + 2],
                              &p3 = points_[span + 3];
        const double t0 = 0.0;
        const double t1 = t0 + std::sqrt((p1 - p0).norm());
        const double t2 = t1 + std::sqrt((p2 - p1).norm());
        const double t3 = t2 + std::sqrt((p3 - p2).norm());
        const double t = t1 + fraction * (t2 - t1);
        const Eigen::Vector3d a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
        const Eigen::Vector3d a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
        const Eigen::Vector3d a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
        const Eigen::Vector3d b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
        const Eigen::Vector3d b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
        return ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
    }

    std::vector<Eigen::Vector3d> CatmullRomSpline::sample(double step) const
    {
        if (!(step > 0.0) || !std::isfinite(step))
            throw InvalidArgument("spline sample step must be positive and finite, got " + formatNumber(step));
        std::vector<Eigen::Vector3d> samples{points_[1]};
        for (std::size_t span = 0; span + 3 < points_.size(); ++span)
        {
            const double chord = (points_[span + 2] - points_[span + 1]).norm();
            const int pieces = std::clamp(static_cast<int>(std::ceil(chord / step)), 1, 100000);
            for (int k = 1; k < pieces; ++k)
                samples.push_back(evaluate(span, double(k) / pieces));
            samples.push_back(points_[span + 2]);
        }
        return samples;
    }
}  // namespace flexroute::scenes
