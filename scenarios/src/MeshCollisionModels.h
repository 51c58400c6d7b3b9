#ifndef FLEXROUTE_SCENARIOS_SRC_MESHCOLLISIONMODELS_H
#define FLEXROUTE_SCENARIOS_SRC_MESHCOLLISIONMODELS_H

// Internal (not installed): the FCL side of the world. FCL types stay behind this class.

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flexroute/scenarios/TriangleBvh.h"
#include "flexroute/scenarios/WorldOptions.h"

namespace flexroute::detail
{
    /** FCL BVH models of the world's surfaces: each mesh cut into spatially coherent sub-models (its
        triangles in TriangleBvh leaf order, in ranges of at most chunkTriangles), all built once, in
        parallel. Capsule queries are const and thread safe (per-query shapes, no shared transforms). */
    class MeshCollisionModels
    {
    public:
        MeshCollisionModels(const std::vector<const TriangleBvh *> &surfaces, MeshBvhType type, std::size_t chunkTriangles,
                            int threads);
        ~MeshCollisionModels();

        /** True when the capsule of \e radius around segment [a, b] touches a triangle. */
        bool capsuleHits(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const;

        std::size_t modelCount() const;
        std::size_t memoryBytes() const { return memoryBytes_; }

    private:
        struct Model;
        std::vector<std::unique_ptr<Model>> models_;
        std::size_t memoryBytes_{0};
    };
}  // namespace flexroute::detail

#endif
