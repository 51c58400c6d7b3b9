#ifndef FLEXROUTE_ROD_SRC_ROTATIONMATH_H
#define FLEXROUTE_ROD_SRC_ROTATIONMATH_H

// Small rotation helpers of the rod (internal).

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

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
                return Eigen::Quaterniond(Eigen::AngleAxisd(3.14159265358979323846, perpendicular));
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
