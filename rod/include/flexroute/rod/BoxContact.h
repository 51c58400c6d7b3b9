#ifndef FLEXROUTE_ROD_BOXCONTACT_H
#define FLEXROUTE_ROD_BOXCONTACT_H

#include "flexroute/rod/ContactField.h"

namespace flexroute
{
    /** \brief A solid axis-aligned box given by its minimum and maximum corners [mm]: exact signed
        distance, closest surface point and outward normal (an analytic obstacle for tests). */
    class BoxContact : public ContactField
    {
    public:
        /** \brief \throws InvalidArgument if a corner is not finite or min >= max in some axis. */
        BoxContact(const Eigen::Vector3d &min, const Eigen::Vector3d &max);

        /** \brief Outside: distance to the closest surface point; inside: minus the distance to the
            nearest face, whose outward normal is returned. */
        ContactQuery query(const Eigen::Vector3d &point) const override;

    private:
        Eigen::Vector3d min_;
        Eigen::Vector3d max_;
    };
}  // namespace flexroute

#endif
