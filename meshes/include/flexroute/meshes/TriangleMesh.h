#ifndef FLEXROUTE_MESHES_TRIANGLEMESH_H
#define FLEXROUTE_MESHES_TRIANGLEMESH_H

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flexroute
{
    /** \brief An indexed triangle surface (vertices [mm], triangles as vertex index triples).

        Duplicate vertices are allowed (a binary STL is a triangle soup); zero-area triangles are
        removed by MeshLoader. */
    struct TriangleMesh
    {
        std::vector<Eigen::Vector3d> vertices;
        std::vector<std::array<std::uint32_t, 3>> triangles;

        /** \brief Number of triangles. */
        std::size_t triangleCount() const { return triangles.size(); }

        /** \brief The box spanned by the vertices that triangles use (empty box if none). */
        Eigen::AlignedBox3d boundingBox() const
        {
            Eigen::AlignedBox3d box;
            for (const auto &t : triangles)
                for (std::uint32_t v : t)
                    box.extend(vertices[v]);
            return box;
        }
    };
}  // namespace flexroute

#endif
