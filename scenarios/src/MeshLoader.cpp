#include "flexroute/scenarios/MeshLoader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace flexroute
{
    namespace
    {
        /** The placed mesh must obey the reader's length limit, so that sums and squares of its
            coordinates stay finite downstream (the distance field indexes them). */
        void requireCoordinatesWithinLimit(const TriangleMesh &mesh, const std::string &path, const std::string &keyPath)
        {
            const Eigen::AlignedBox3d box = mesh.boundingBox();
            const double reach = std::max(box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff());
            if (!(reach <= kMaxMeshCoordinate))
                throw ScenarioError("", keyPath,
                                    "mesh file '" + path + "' placed by scale, rotation and translation reaches " +
                                        formatNumber(reach) + " mm; every coordinate must be at most " +
                                        formatNumber(kMaxMeshCoordinate) + " mm in magnitude");
        }

        /** The folder tree a mesh's referenced files must lie in: the scenario's, when the mesh
            file lies in it, else the mesh file's own folder. */
        std::string referenceRootFor(const std::filesystem::path &file, const std::string &scenarioFile)
        {
            namespace fs = std::filesystem;
            if (scenarioFile.empty())
                return "";
            std::error_code error;
            const fs::path scenarioDir = fs::weakly_canonical(fs::absolute(fs::path(scenarioFile), error).parent_path(), error);
            const fs::path mesh = fs::weakly_canonical(fs::absolute(file, error), error);
            if (error)
                return "";
            const fs::path inside = mesh.lexically_relative(scenarioDir);
            return !inside.empty() && *inside.begin() != ".." ? scenarioDir.string() : "";
        }
    }  // namespace

    TriangleMesh MeshLoader::load(const MeshSpec &spec, const std::string &keyPath, const std::string &scenarioFile,
                                  const MeshLimits &limits, std::size_t *trianglesRead)
    {
        if (!std::isfinite(spec.scale) || spec.scale <= 0.0)
            throw ScenarioError("", keyPath + ".scale", "must be a finite number > 0, got " + formatNumber(spec.scale));
        if (!spec.rotation.allFinite() || !spec.translation.allFinite())
            throw ScenarioError("", keyPath + ".rotation", "rotation and translation must be finite");
        std::filesystem::path file(spec.file);
        std::error_code error;
        if (file.is_relative() && !std::filesystem::exists(file, error) && !scenarioFile.empty())
            file = std::filesystem::path(scenarioFile).parent_path() / file;
        MeshLimits placed = limits;
        if (placed.referenceRoot.empty())
            placed.referenceRoot = referenceRootFor(file, scenarioFile);
        TriangleMesh mesh = MeshReader::readFile(file.string(), keyPath, placed, trianglesRead);
        if (spec.scale != 1.0 || spec.rotation != Eigen::Matrix3d::Identity() || !spec.translation.isZero(0.0))
            for (Eigen::Vector3d &v : mesh.vertices)
                v = spec.rotation * (spec.scale * v) + spec.translation;
        requireCoordinatesWithinLimit(mesh, file.string(), keyPath);
        return mesh;
    }
}  // namespace flexroute
