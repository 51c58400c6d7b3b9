#ifndef FLEXROUTE_ROD_HALFSPACECONTACT_H
#define FLEXROUTE_ROD_HALFSPACECONTACT_H

#include "flexroute/rod/ContactField.h"

namespace flexroute
{
    /** \brief A solid half-space {x : n·(x − p) <= 0} bounded by the plane through \e p with
        outward unit normal \e n (an analytic floor for tests and simple set-ups). */
    class HalfSpaceContact : public ContactField
    {
    public:
        /** \brief \throws InvalidArgument if \e pointOnPlane is not finite or \e outwardNormal is zero or
            not finite (it is normalised). */
        HalfSpaceContact(const Eigen::Vector3d &pointOnPlane, const Eigen::Vector3d &outwardNormal);

        /** \brief Signed distance to the plane, its foot point and the outward normal. */
        ContactQuery query(const Eigen::Vector3d &point) const override;

    private:
        Eigen::Vector3d point_;
        Eigen::Vector3d normal_;
    };
}  // namespace flexroute

#endif
