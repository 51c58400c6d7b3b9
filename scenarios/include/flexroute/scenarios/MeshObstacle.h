#ifndef FLEXROUTE_SCENARIOS_MESHOBSTACLE_H
#define FLEXROUTE_SCENARIOS_MESHOBSTACLE_H

#include "flexroute/scenarios/Obstacle.h"
#include "flexroute/scenarios/TriangleBvh.h"
#include "flexroute/meshes/TriangleMesh.h"

namespace flexroute
{
    /** \brief `mesh:` — a triangle surface (already placed in world coordinates). Its distance is
        the unsigned distance to the nearest triangle (a mesh is a surface, not a solid); the normal
        points from the surface towards the query point (the triangle's face normal when the point
        lies on the surface). */
    class MeshObstacle : public Obstacle
    {
    public:
        /** \brief Builds the exact-distance hierarchy over \e mesh with up to \e threads threads.
            \throws ScenarioError naming \e keyPath + ".file" if the mesh has no triangle. */
        MeshObstacle(const TriangleMesh &mesh, std::string keyPath, int threads = 1);

        double signedDistance(const Eigen::Vector3d &p) const override;
        DistanceResult closest(const Eigen::Vector3d &p) const override;
        /** \brief closest() when the surface comes closer than \e limit; otherwise distance \e limit,
            a zero normal and obstacle -1 (subtrees beyond the limit are never opened). */
        DistanceResult closestBelow(const Eigen::Vector3d &p, double limit) const;
        Eigen::AlignedBox3d boundingBox() const override { return bvh_.boundingBox(); }
        bool isSolid() const override { return false; }

        /** \brief The hierarchy (triangles in spatially coherent order). */
        const TriangleBvh &bvh() const { return bvh_; }

    private:
        DistanceResult resultOf(const Eigen::Vector3d &p, const TriangleHit &hit) const;

        TriangleBvh bvh_;
    };
}  // namespace flexroute

#endif
