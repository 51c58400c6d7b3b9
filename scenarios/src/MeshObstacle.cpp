#include "flexroute/scenarios/MeshObstacle.h"

#include "flexroute/scenarios/ScenarioError.h"

namespace flexroute
{
    namespace
    {
        const TriangleMesh &requireTriangles(const TriangleMesh &mesh, const std::string &keyPath)
        {
            if (mesh.triangles.empty())
                throw ScenarioError("", keyPath + ".file", "the mesh holds no triangles");
            return mesh;
        }
    }  // namespace

    MeshObstacle::MeshObstacle(const TriangleMesh &mesh, std::string keyPath, int threads)
      : Obstacle(std::move(keyPath)), bvh_(requireTriangles(mesh, this->keyPath()), threads)
    {
    }

    double MeshObstacle::signedDistance(const Eigen::Vector3d &p) const
    {
        return bvh_.closest(p).distance;
    }

    DistanceResult MeshObstacle::closest(const Eigen::Vector3d &p) const
    {
        return resultOf(p, bvh_.closest(p));
    }

    DistanceResult MeshObstacle::closestBelow(const Eigen::Vector3d &p, double limit) const
    {
        const TriangleHit hit = bvh_.closestBelow(p, limit);
        if (hit.triangle >= 0)
            return resultOf(p, hit);
        DistanceResult none;
        none.distance = limit;
        none.normal = Eigen::Vector3d::Zero();
        return none;
    }

    DistanceResult MeshObstacle::resultOf(const Eigen::Vector3d &p, const TriangleHit &hit) const
    {
        DistanceResult result;
        result.distance = hit.distance;
        result.point = hit.point;
        const Eigen::Vector3d away = p - hit.point;
        const double n = away.norm();
        if (n > 1e-12)
            result.normal = away / n;
        else
        {
            const auto t = static_cast<std::size_t>(hit.triangle);
            const Eigen::Vector3d face = (bvh_.corner(t, 1) - bvh_.corner(t, 0)).cross(bvh_.corner(t, 2) - bvh_.corner(t, 0));
            result.normal = face.normalized();
        }
        return result;
    }
}  // namespace flexroute
