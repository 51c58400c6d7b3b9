#ifndef FLEXROUTE_ROD_CONTACTFIELD_H
#define FLEXROUTE_ROD_CONTACTFIELD_H

#include <vector>

#include <Eigen/Core>

namespace flexroute
{
    /** \brief The answer of a closest-obstacle query at a centre-line point (world units, mm).

        \e distance is the signed distance from the point to the nearest obstacle surface (negative
        inside a solid), \e point the closest surface point and \e normal the unit outward normal there
        (the direction in which the distance grows). An empty field answers distance = +inf. */
    struct ContactQuery
    {
        double distance{0.0};
        Eigen::Vector3d point{Eigen::Vector3d::Zero()};
        Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
    };

    /** \brief What the rod needs to know of its surroundings: the distance to the nearest obstacle.

        The rod computes the Hertz penetration d = max(0, radius − distance) from it and uses
        \e normal as the gradient of the distance (its Hessian treats the normal as locally constant).
        Implementations must be thread-compatible const objects and return finite values (or +inf
        distance when there is nothing to touch). */
    class ContactField
    {
    public:
        virtual ~ContactField() = default;

        /** \brief Closest obstacle to \e point [mm]. */
        virtual ContactQuery query(const Eigen::Vector3d &point) const = 0;

        /** \brief The closest obstacle first (as query()), then every other obstacle whose surface is
            nearer than \e reach [mm], each once. The rod adds the Hertz penalty of each: a node that
            touches two obstacles at once feels both (with the nearest one alone the energy has a kink
            where the two are equally near, and the equilibrium there is no smooth stationary point).
            The default answers query() alone: right for a field of one convex obstacle. */
        virtual void queryAll(const Eigen::Vector3d &point, double reach, std::vector<ContactQuery> &contacts) const
        {
            (void)reach;
            contacts.assign(1, query(point));
        }
    };
}  // namespace flexroute

#endif
