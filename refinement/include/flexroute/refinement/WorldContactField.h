#ifndef FLEXROUTE_REFINEMENT_WORLDCONTACTFIELD_H
#define FLEXROUTE_REFINEMENT_WORLDCONTACTFIELD_H

#include <memory>

#include "flexroute/rod/ContactField.h"

namespace flexroute
{
    class World;

    /** \brief The rod's contact field backed by the world's exact closest-point queries
        (World::closest: signed distance for solids, unsigned for meshes, outward normal).
        Keeps the world alive. */
    class WorldContactField : public ContactField
    {
    public:
        /** \brief \throws InvalidArgument if \e world is null. */
        explicit WorldContactField(std::shared_ptr<const World> world);

        /** \brief World::closest(point) as a ContactQuery (+inf distance without obstacles). */
        ContactQuery query(const Eigen::Vector3d &point) const override;

        /** \brief The closest obstacle, then, when it is nearer than \e reach, every other obstacle
            nearer than \e reach (Obstacle::closest; bounding boxes skip the far ones). */
        void queryAll(const Eigen::Vector3d &point, double reach, std::vector<ContactQuery> &contacts) const override;

    private:
        std::shared_ptr<const World> world_;
    };
}  // namespace flexroute

#endif
