#ifndef FLEXROUTE_SCENARIOS_WORLDOPTIONS_H
#define FLEXROUTE_SCENARIOS_WORLDOPTIONS_H

#include <cstddef>
#include <functional>
#include <string>

namespace flexroute
{
    /** \brief Narrow phase of the swept-tube test against meshes.

        - Exact (default): the world's own AABB hierarchy (TriangleBvh) with exact segment–triangle
          distances; no FCL models are built.
        - FclAabb / FclObbrss: FCL BVHModel<AABB> / BVHModel<OBBRSS> sub-models with capsule
          collision queries. Measured on 1.2 M triangles (tools/bench/world.cpp): FCL's
          capsule–triangle narrow phase (libccd GJK) makes a free capsule running close to a
          surface cost about 2 ms, and the OBBRSS build alone exceeds the 2 s preparation target on
          two cores; the exact path answers the same question at a fraction of the cost. */
    enum class MeshBvhType
    {
        Exact,
        FclAabb,
        FclObbrss
    };

    /** \brief Reports preparation progress: \e stage ("load meshes", "distance hierarchy",
        "collision models", "distance field", "ports", "done") and the overall fraction in [0, 1]. Called
        from the thread that calls World::build, never concurrently. */
    using ProgressCallback = std::function<void(const std::string &stage, double fraction)>;

    /** \brief How World::build prepares the world. */
    struct WorldOptions
    {
        /** \brief Distance-field grid spacing h [mm]; 0 = automatic: min(routing.grid_spacing / 2,
            component radius), enlarged until the grid has at most maxFieldNodes nodes. The field's
            error bound is h·√3 (+ float rounding). */
        double fieldCellSize{0.0};
        /** \brief Largest number of field nodes (memory: 4 bytes each). */
        std::size_t maxFieldNodes{32'000'000};
        /** \brief Field clamp [mm]; 0 = automatic: 4·(radius + clearance) + 8·h. */
        double fieldCap{0.0};
        /** \brief Worker threads; 0 = std::thread::hardware_concurrency(). */
        int threads{0};
        /** \brief Narrow phase of the tube test against meshes (see MeshBvhType). */
        MeshBvhType meshBvh{MeshBvhType::Exact};
        /** \brief Largest FCL sub-model [triangles]; 0 = automatic: max(20000, total / (4 · threads)),
            so that a single huge mesh is still built on all threads. */
        std::size_t maxTrianglesPerModel{0};
        /** \brief Most triangles all mesh files together may hold (MeshLimits; the scenario's
            documented limit kMaxMeshTriangles by default). */
        std::size_t maxMeshTriangles{10'000'000};
    };
}  // namespace flexroute

#endif
