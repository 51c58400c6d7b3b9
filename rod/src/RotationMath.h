#ifndef FLEXROUTE_ROD_SRC_ROTATIONMATH_H
#define FLEXROUTE_ROD_SRC_ROTATIONMATH_H

// Small rotation helpers of the rod (internal).

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flexroute/common/Constants.h"

namespace flexroute
{
    namespace rotation
    {
        /** \brief [v]×, the cross-product matrix. */
        inline Eigen::Matrix3d skew(const Eigen::Vector3d &v)
        {
            Eigen::Matrix3d m;
            m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
            return m;
        }

        /** \brief exp(θ/2) as a unit quaternion: the rotation by |θ| about θ/|θ|. */
        inline Eigen::Quaterniond exp(const Eigen::Vector3d &theta)
        {
            const double angle = theta.norm();
            const double half = 0.5 * angle;
            // sin(half)/angle, by its series below 1e-4 rad (relative error < 1e-17).
            const double factor = angle < 1e-4 ? 0.5 - angle * angle / 48.0 : std::sin(half) / angle;
            return Eigen::Quaterniond(std::cos(half), factor * theta.x(), factor * theta.y(), factor * theta.z());
        }

        /** \brief The minimal rotation taking unit \e from to unit \e to (parallel transport). */
        inline Eigen::Quaterniond transport(const Eigen::Vector3d &from, const Eigen::Vector3d &to)
        {
            const Eigen::Vector3d axis = from.cross(to);
            const double sine = axis.norm();
            const double cosine = from.dot(to);
            if (sine < 1e-15)
            {
                if (cosine > 0.0)
                    return Eigen::Quaterniond::Identity();
                // Antiparallel: any half turn about a perpendicular axis.
                Eigen::Vector3d perpendicular = from.unitOrthogonal();
                return Eigen::Quaterniond(Eigen::AngleAxisd(kPi, perpendicular));
            }
            return Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(sine, cosine), axis / sine));
        }

        /** \brief A frame [d1 d2 d3] with d3 = unit \e tangent and d1 the projection of the world axis
            least aligned with the tangent (deterministic, lowest axis on ties). */
        inline Eigen::Quaterniond frameFromTangent(const Eigen::Vector3d &tangent)
        {
            int axis = 0;
            for (int k = 1; k < 3; ++k)
                if (std::abs(tangent[k]) < std::abs(tangent[axis]))
                    axis = k;
            const Eigen::Vector3d unit = Eigen::Vector3d::Unit(axis);
            const Eigen::Vector3d d1 = (unit - unit.dot(tangent) * tangent).normalized();
            Eigen::Matrix3d frame;
            frame.col(0) = d1;
            frame.col(1) = tangent.cross(d1);
            frame.col(2) = tangent;
            return Eigen::Quaterniond(frame).normalized();
        }

        /** \brief The rotation vector ψ of unit \e q (|ψ| <= π), q taken with non-negative real part. */
        inline Eigen::Vector3d log(Eigen::Quaterniond q)
        {
            if (q.w() < 0.0)
                q.coeffs() = -q.coeffs();
            const double s = q.vec().norm();
            // 2 atan2(s, w) / s, by its series below 1e-6 (relative error < 1e-12).
            const double factor = s < 1e-6 ? 2.0 / q.w() * (1.0 - s * s / (3.0 * q.w() * q.w())) : 2.0 * std::atan2(s, q.w()) / s;
            return factor * q.vec();
        }

        /** \brief J_l(ψ)⁻¹ of SO(3): log(exp(ω) exp(ψ)) = ψ + J_l(ψ)⁻¹ ω + O(ω²). */
        inline Eigen::Matrix3d leftJacobianInverse(const Eigen::Vector3d &psi)
        {
            const double angle = psi.norm();
            const Eigen::Matrix3d k = skew(psi);
            // 1/θ² − (1 + cos θ) / (2 θ sin θ), by its series 1/12 + θ²/720 below 1e-3.
            const double c = angle < 1e-3 ? 1.0 / 12.0 + angle * angle / 720.0
                                          : 1.0 / (angle * angle) - (1.0 + std::cos(angle)) / (2.0 * angle * std::sin(angle));
            return Eigen::Matrix3d::Identity() - 0.5 * k + c * k * k;
        }

        /** \brief The angle [rad] of the twist of \e q about the body axis e3 (swing-twist split), in (−π, π]. */
        inline double twistAngle(const Eigen::Quaterniond &q)
        {
            if (q.z() == 0.0 && q.w() == 0.0)
                return kPi;
            double angle = 2.0 * std::atan2(q.z(), q.w());
            if (angle > kPi)
                angle -= 2.0 * kPi;
            if (angle <= -kPi)
                angle += 2.0 * kPi;
            return angle;
        }

        /** \brief p̄_a p_b taken in the hemisphere of non-negative real part. */
        inline Eigen::Quaterniond relative(const Eigen::Quaterniond &a, const Eigen::Quaterniond &b)
        {
            Eigen::Quaterniond q = a.conjugate() * b;
            if (q.w() < 0.0)
                q.coeffs() = -q.coeffs();
            return q;
        }
    }  // namespace rotation
}  // namespace flexroute

#endif
