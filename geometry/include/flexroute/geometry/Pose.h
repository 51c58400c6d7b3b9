#ifndef FLEXROUTE_GEOMETRY_POSE_H
#define FLEXROUTE_GEOMETRY_POSE_H

#include <Eigen/Core>

namespace flexroute
{
    /** \brief A point of R³×S²: a position [mm] and a unit tangent direction.

        Poses are the ports Q_S, Q_G of the paper with the (redundant) twist dropped (§3.3). */
    struct Pose
    {
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        Eigen::Vector3d direction{Eigen::Vector3d::UnitX()};

        /** \brief Builds a pose, normalising \e direction.
            \throws InvalidArgument if a coordinate is not finite or the direction is (near) zero. */
        static Pose make(const Eigen::Vector3d &position, const Eigen::Vector3d &direction);
    };

    /** \brief True when \e a and \e b are the same port: positions within kGeometryTolerance (1e-9 mm)
        and unit directions within kGeometryTolerance, the tolerance under which Steering joins two
        poses by the identity (no curve at all). A route must join two distinct ports: between
        the same port it would have zero length (docs/scenario.md). Ports at one position with
        different directions are distinct (the route is a loop). */
    bool isSamePort(const Pose &a, const Pose &b);

    /** \brief Returns \e v / |v|.
        \throws InvalidArgument naming \e what if v is not finite or |v| <= 1e-12. */
    Eigen::Vector3d normalizedDirection(const Eigen::Vector3d &v, const char *what = "direction");

    /** \brief Throws InvalidArgument naming \e what unless every coordinate of p is finite. */
    void requireFinite(const Eigen::Vector3d &p, const char *what = "position");
}  // namespace flexroute

#endif
