#include "flexroute/planners/PoseBound.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        /** The tolerance in the bend count's favour (relative to |q − p|, or absolute for unit vectors). */
        constexpr double kBendTolerance = 1e-6;
        /** Regula falsi steps of the overlapping-ramps case (each gives a valid bound; 4 are within a
            fraction of a millimetre of the root in practice). */
        constexpr int kFalsiSteps = 4;

        double angleBetween(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
        {
            return std::atan2(a.cross(b).norm(), a.dot(b));
        }

        /** ∫_0^θ (1 − cos x) dx. */
        double turnExcess(double theta) { return theta - std::sin(theta); }
    }  // namespace

    PoseBound::PoseBound(double minBendRadius, const RoutingWeights &weights) : radius_(minBendRadius), weights_(weights)
    {
        if (!std::isfinite(minBendRadius) || minBendRadius <= 0.0)
            throw InvalidArgument("PoseBound: the minimum bend radius must be finite and > 0, got " +
                                  formatNumber(minBendRadius));
        weights.validate();
    }

    double PoseBound::length(const Eigen::Vector3d &p, const Eigen::Vector3d &d, const Eigen::Vector3d &q,
                             const Eigen::Vector3d &e) const
    {
        const double r = radius_;
        const double turning = r * angleBetween(d, e);  // the tangent must turn from d to e
        const Eigen::Vector3d w = q - p;
        const double distance = w.norm();
        if (!(distance > 0.0))
            return turning;
        const Eigen::Vector3d u = w / distance;
        const double theta0 = angleBetween(d, u);
        const double theta1 = angleBetween(e, u);
        const double lower = std::max({distance, r * std::abs(theta0 - theta1), turning});
        const double separate = r * (turnExcess(theta0) + turnExcess(theta1));  // F when the ramps do not overlap
        const double apart = r * (theta0 + theta1);  // the least L at which they do not
        // G(L) = L − D − F(L): convex on [lower, apart], linear beyond.
        const auto excess = [&](double L) {
            double f = separate;
            if (L < apart)
                f -= 2.0 * r * turnExcess(0.5 * (theta0 + theta1 - L / r));
            return L - distance - f;
        };
        const double gLower = excess(lower);
        if (gLower >= 0.0)
            return lower;
        if (distance + separate >= apart)
            return distance + separate;  // G <= 0 on [lower, apart] (convex, both ends <= 0)
        // A root in (lower, apart): regula falsi from the left; every chord root has G <= 0, so it is
        // a lower bound of the root.
        double left = lower;
        double gLeft = gLower;
        const double right = apart;
        const double gRight = excess(apart);
        for (int i = 0; i < kFalsiSteps; ++i)
        {
            const double next = left - gLeft * (right - left) / (gRight - gLeft);
            if (!(next > left))
                break;
            const double g = excess(next);
            left = next;
            gLeft = g;
            if (g >= 0.0)
                break;
        }
        return left;
    }

    int PoseBound::bends(const Eigen::Vector3d &p, const Eigen::Vector3d &d, const Eigen::Vector3d &q,
                         const Eigen::Vector3d &e)
    {
        const Eigen::Vector3d w = q - p;
        const double distance = w.norm();
        const bool sameDirection = (d - e).norm() <= kBendTolerance;
        if (sameDirection && (w - w.dot(d) * d).norm() <= kBendTolerance * distance && w.dot(d) >= 0.0)
            return 0;
        const Eigen::Vector3d normal = d.cross(e);
        const double sine = normal.norm();
        if (sine <= kBendTolerance)
        {
            // Parallel (q not ahead on the line, checked above: outside the wedge of one bend) needs
            // two; opposite may in principle take one bend of almost π.
            return d.dot(e) > 0.0 ? 2 : 1;
        }
        if (std::abs(w.dot(normal / sine)) > kBendTolerance * distance)
            return 2;  // q is off the plane of d and e
        // w = a·d + b·e in the plane: solve the 2×2 Gram system.
        const double de = d.dot(e);
        const double wd = w.dot(d);
        const double we = w.dot(e);
        const double det = 1.0 - de * de;
        const double a = (wd - de * we) / det;
        const double b = (we - de * wd) / det;
        const double slack = kBendTolerance * std::max(distance, 1.0) / det;
        return a >= -slack && b >= -slack ? 1 : 2;
    }

    double PoseBound::cost(const Eigen::Vector3d &p, const Eigen::Vector3d &d, const Eigen::Vector3d &q,
                           const Eigen::Vector3d &e) const
    {
        double c = weights_.length * length(p, d, q, e);
        if (weights_.segments > 0.0)
            c += weights_.segments * bends(p, d, q, e);
        return c;
    }
}  // namespace flexroute
