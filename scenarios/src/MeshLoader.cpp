#include "flexroute/scenarios/MeshLoader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "flexroute/scenarios/ScenarioError.h"

#include "OffReader.h"
#include "PlyReader.h"

namespace flexroute
{
    namespace
    {
        ScenarioError fileError(const std::string &keyPath, const std::string &problem)
        {
            return ScenarioError("", keyPath + ".file", problem);
        }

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

        ScenarioError indexOutOfRange(const std::string &path, const std::string &keyPath)
        {
            return fileError(keyPath, "mesh file '" + path + "' has a face index out of range");
        }

        /** Appends the triangles of \e node and its children; \e path and \e keyPath name the file in errors. */
        void appendNode(const aiScene &scene, const aiNode &node, const aiMatrix4x4 &parent, TriangleMesh &out,
                        const std::string &path, const std::string &keyPath)
        {
            const aiMatrix4x4 transform = parent * node.mTransformation;
            for (unsigned m = 0; m < node.mNumMeshes; ++m)
            {
                const aiMesh &mesh = *scene.mMeshes[node.mMeshes[m]];
                const auto base = static_cast<std::uint32_t>(out.vertices.size());
                for (unsigned v = 0; v < mesh.mNumVertices; ++v)
                {
                    const aiVector3D p = transform * mesh.mVertices[v];
                    out.vertices.emplace_back(p.x, p.y, p.z);
                }
                for (unsigned f = 0; f < mesh.mNumFaces; ++f)
                {
                    // Polygons are fanned here rather than by aiProcess_Triangulate: Debian's assimp 5.2
                    // is built with its internal asserts, and its triangulation aborts the process on a
                    // PLY/OFF file with one malformed face (found by tests/fuzz/mesh_loader_fuzzer).
                    const aiFace &face = mesh.mFaces[f];
                    if (face.mNumIndices < 3)
                        continue;  // points and lines carry no surface
                    for (unsigned k = 0; k < face.mNumIndices; ++k)
                        if (face.mIndices[k] >= mesh.mNumVertices)
                            throw indexOutOfRange(path, keyPath);
                    for (unsigned k = 1; k + 1 < face.mNumIndices; ++k)
                        out.triangles.push_back(
                            {base + face.mIndices[0], base + face.mIndices[k], base + face.mIndices[k + 1]});
                }
            }
            for (unsigned c = 0; c < node.mNumChildren; ++c)
                appendNode(scene, *node.mChildren[c], transform, out, path, keyPath);
        }
    }  // namespace

    bool MeshLoader::isBinaryStl(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            return false;
        char header[84];
        if (!in.read(header, sizeof header))
            return false;
        std::uint32_t count = 0;
        std::memcpy(&count, header + 80, 4);
        std::error_code error;
        const auto size = std::filesystem::file_size(path, error);
        return !error && size == 84 + 50 * static_cast<std::uintmax_t>(count) && count > 0;
    }

    TriangleMesh MeshLoader::readBinaryStl(const std::string &path, const std::string &keyPath)
    {
        std::ifstream in(path, std::ios::binary);
        char header[84];
        if (!in.read(header, sizeof header))
            throw fileError(keyPath, "cannot read mesh file '" + path + "'");
        std::uint32_t count = 0;
        std::memcpy(&count, header + 80, 4);
        TriangleMesh mesh;
        mesh.vertices.reserve(3 * static_cast<std::size_t>(count));
        mesh.triangles.reserve(count);
        // Read in blocks: a whole-file buffer would cost as much again in fresh pages.
        constexpr std::uint32_t kBlock = 1 << 14;
        std::vector<char> block(50 * static_cast<std::size_t>(kBlock));
        for (std::uint32_t done = 0; done < count;)
        {
            const std::uint32_t n = std::min(kBlock, count - done);
            if (!in.read(block.data(), 50 * static_cast<std::streamsize>(n)))
                throw fileError(keyPath, "cannot read mesh file '" + path + "' (truncated)");
            const char *record = block.data();
            for (std::uint32_t t = 0; t < n; ++t, record += 50)
            {
                float corners[9];
                std::memcpy(corners, record + 12, sizeof corners);  // skip the stored normal
                const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
                for (int k = 0; k < 3; ++k)
                    mesh.vertices.emplace_back(corners[3 * k], corners[3 * k + 1], corners[3 * k + 2]);
                mesh.triangles.push_back({base, base + 1, base + 2});
            }
            done += n;
        }
        return mesh;
    }

    TriangleMesh MeshLoader::readWithAssimp(const std::string &path, const std::string &keyPath)
    {
        Assimp::Importer importer;
        const aiScene *scene = importer.ReadFile(path, 0);
        if (scene == nullptr || scene->mRootNode == nullptr)
            throw fileError(keyPath, "cannot load mesh file '" + path + "': " + importer.GetErrorString());
        TriangleMesh mesh;
        appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), mesh, path, keyPath);
        return mesh;
    }

    void MeshLoader::dropDegenerateTriangles(TriangleMesh &mesh)
    {
        std::size_t kept = 0;
        for (const auto &t : mesh.triangles)
        {
            const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
            if (!a.allFinite() || !b.allFinite() || !c.allFinite())
                continue;
            const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
            if ((b - a).cross(c - a).norm() <= 1e-12 * longest || longest == 0.0)
                continue;
            mesh.triangles[kept++] = t;
        }
        mesh.triangles.resize(kept);
    }

    TriangleMesh MeshLoader::readFile(const std::string &path, const std::string &keyPath)
    {
        std::error_code error;
        if (!std::filesystem::is_regular_file(path, error))
            throw fileError(keyPath, "mesh file '" + path + "' does not exist or is not a regular file");
        TriangleMesh mesh = isBinaryStl(path)       ? readBinaryStl(path, keyPath)
                            : OffReader::isOff(path) ? OffReader::read(path, keyPath)
                            : PlyReader::isPly(path) ? PlyReader::read(path, keyPath)
                                                     : readWithAssimp(path, keyPath);
        dropDegenerateTriangles(mesh);
        if (mesh.triangles.empty())
            throw fileError(keyPath, "mesh file '" + path + "' holds no triangles");
        return mesh;
    }

    TriangleMesh MeshLoader::load(const MeshSpec &spec, const std::string &keyPath, const std::string &scenarioFile)
    {
        if (!std::isfinite(spec.scale) || spec.scale <= 0.0)
            throw ScenarioError("", keyPath + ".scale", "must be a finite number > 0, got " + formatNumber(spec.scale));
        if (!spec.rotation.allFinite() || !spec.translation.allFinite())
            throw ScenarioError("", keyPath + ".rotation", "rotation and translation must be finite");
        std::filesystem::path file(spec.file);
        std::error_code error;
        if (file.is_relative() && !std::filesystem::exists(file, error) && !scenarioFile.empty())
            file = std::filesystem::path(scenarioFile).parent_path() / file;
        TriangleMesh mesh = readFile(file.string(), keyPath);
        if (spec.scale != 1.0 || spec.rotation != Eigen::Matrix3d::Identity() || !spec.translation.isZero(0.0))
            for (Eigen::Vector3d &v : mesh.vertices)
                v = spec.rotation * (spec.scale * v) + spec.translation;
        requireCoordinatesWithinLimit(mesh, file.string(), keyPath);
        return mesh;
    }
}  // namespace flexroute
