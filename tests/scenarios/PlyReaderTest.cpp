// The direct PLY reader behind MeshLoader: assimp's own PLY test models read by assimp itself as the
// reference (ASCII and binary), hand-written files in every encoding, and malformed files that must
// fail with a message naming the problem — quickly and without allocating for counts the file
// cannot hold.

#include <cstring>
#include <string>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include "flexroute/meshes/MeshReader.h"

#include "ScenarioTestFiles.h"

using flexroute::MeshReader;
using flexroute::TriangleMesh;

namespace
{
    const std::string kPlyModels = flexroute::scenariotest::kAssimpModels + "/PLY";

    const flexroute::scenariotest::MeshTestFiles kPly{"ply", "obstacles[1].mesh"};

    /** Triangle count and box of \e path as assimp reads it (triangulated, degenerate faces kept). */
    std::pair<std::size_t, Eigen::AlignedBox3d> assimpReference(const std::string &path)
    {
        Assimp::Importer importer;
        const aiScene *scene = importer.ReadFile(path, aiProcess_Triangulate);
        EXPECT_NE(scene, nullptr) << importer.GetErrorString();
        std::size_t triangles = 0;
        Eigen::AlignedBox3d box;
        for (unsigned m = 0; scene != nullptr && m < scene->mNumMeshes; ++m)
        {
            const aiMesh &mesh = *scene->mMeshes[m];
            for (unsigned f = 0; f < mesh.mNumFaces; ++f)
            {
                if (mesh.mFaces[f].mNumIndices != 3)
                    continue;
                ++triangles;
                for (unsigned k = 0; k < 3; ++k)
                {
                    const aiVector3D &p = mesh.mVertices[mesh.mFaces[f].mIndices[k]];
                    box.extend(Eigen::Vector3d(p.x, p.y, p.z));
                }
            }
        }
        return {triangles, box};
    }

    const char *kTetrahedronHeader = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                     "element face 4\nproperty list uchar int vertex_indices\nend_header\n";

    template <typename T>
    void append(std::string &bytes, T value, bool bigEndian)
    {
        char raw[sizeof(T)];
        std::memcpy(raw, &value, sizeof raw);
        if (bigEndian)
            std::reverse(raw, raw + sizeof raw);
        bytes.append(raw, sizeof raw);
    }

    std::string binaryTetrahedron(bool bigEndian)
    {
        std::string bytes = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                            " 1.0\n" + kTetrahedronHeader;
        const float vertices[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (const auto &v : vertices)
            for (float c : v)
                append(bytes, c, bigEndian);
        const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
        for (const auto &f : faces)
        {
            bytes.push_back(3);
            for (int i : f)
                append(bytes, i, bigEndian);
        }
        return bytes;
    }

    void expectTetrahedron(const TriangleMesh &mesh)
    {
        ASSERT_EQ(mesh.vertices.size(), 4u);
        ASSERT_EQ(mesh.triangleCount(), 4u);
        EXPECT_EQ(mesh.vertices[3], Eigen::Vector3d(0, 0, 1));
        EXPECT_EQ(mesh.triangles[1], (std::array<std::uint32_t, 3>{0, 1, 3}));
    }
}  // namespace

TEST(PlyReader, AssimpModelsMatchAssimpItself)
{
    // (pond.0.ply is left out: a point cloud, 69 bytes shorter than its header declares.)
    for (const char *name : {"Wuson.ply", "cube.ply", "cube_binary.ply", "cube_uv.ply", "float-color.ply"})
    {
        const std::string path = kPlyModels + "/" + name;
        const TriangleMesh mesh = MeshReader::readFile(path, "obstacles[0].mesh");
        const auto [triangles, box] = assimpReference(path);
        EXPECT_EQ(mesh.triangleCount(), triangles) << name;  // the models hold no degenerate triangles
        EXPECT_LT((mesh.boundingBox().min() - box.min()).cwiseAbs().maxCoeff(), 1e-6) << name;
        EXPECT_LT((mesh.boundingBox().max() - box.max()).cwiseAbs().maxCoeff(), 1e-6) << name;
    }
}

TEST(PlyReader, AssimpsMalformedIssue623ModelIsRejected)
{
    // Its vertex element declares a vertex_indices list that the vertex lines do not carry.
    const std::string message = flexroute::scenariotest::meshErrorOf(kPlyModels + "/issue623.ply", "obstacles[0].mesh");
    EXPECT_NE(message.find("vertex 0 vertex_indices length"), std::string::npos) << "issue623.ply: " << message;
}

TEST(PlyReader, AsciiAndBothBinaryEncodingsGiveTheSameTetrahedron)
{
    expectTetrahedron(kPly.read("tet-ascii.ply", std::string("ply\nformat ascii 1.0\ncomment hand-written\n") +
                                                     kTetrahedronHeader +
                                                     "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
    expectTetrahedron(kPly.read("tet-le.ply", binaryTetrahedron(false)));
    expectTetrahedron(kPly.read("tet-be.ply", binaryTetrahedron(true)));
}

TEST(PlyReader, ExtraPropertiesAndElementsAreSkippedAndPolygonsFanned)
{
    const TriangleMesh mesh = kPly.read(
        "quad.ply",
        "PLY\nformat ascii 1.0\nelement vertex 4\nproperty double nx\nproperty float x\nproperty float y\n"
        "property list uchar float weights\nproperty float z\nelement edge 1\nproperty int a\nproperty int b\n"
        "element face 1\nproperty uchar flags\nproperty list uchar uint vertex_index\nend_header\n"
        "9 0 0 2 1 1 0\n9 2 0 0 0\n9 2 3 1 5 0\n9 0 3 0 0\n0 1\n7 4 0 1 2 3\n");
    ASSERT_EQ(mesh.triangleCount(), 2u);
    EXPECT_EQ(mesh.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(mesh.triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
    EXPECT_EQ(mesh.vertices[2], Eigen::Vector3d(2, 3, 0));
}

TEST(PlyReader, MalformedFilesNameTheProblem)
{
    const std::string header = "ply\nformat ascii 1.0\n";
    struct Case
    {
        std::string name, bytes, expected;
    };
    const Case cases[] = {
        {"no-end-header.ply", header + "element vertex 1\nproperty float x\n", "has no end_header line"},
        {"header-at-eof.ply", header + std::string(kTetrahedronHeader, std::strlen(kTetrahedronHeader) - 1),
         "declares 4 vertex elements, more than its remaining 0 bytes can hold"},
        {"no-format.ply", "ply\nelement vertex 0\nend_header\n", "has no format line"},
        {"bad-format.ply", "ply\nformat utf16 1.0\nend_header\n", "line 2: unknown format 'utf16'"},
        {"bad-type.ply", header + "element vertex 1\nproperty quad x\nend_header\n", "unknown property type 'quad'"},
        {"float-count.ply", header + "element face 1\nproperty list float int vertex_indices\nend_header\n",
         "a list's count type must be an integer type"},
        {"property-first.ply", header + "property float x\nend_header\n", "a property before any element"},
        {"bad-count.ply", header + "element vertex _edron\nend_header\n", "element count '_edron'"},
        {"no-vertex.ply", header + "element face 0\nproperty list uchar int vertex_indices\nend_header\n",
         "has no vertex element"},
        {"no-z.ply", header + "element vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
         "without x, y and z properties"},
        {"huge-count.ply", header + "element vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n",
         "declares 4000000000 vertex elements, more than its remaining 6 bytes can hold"},
        {"huge-list.ply", header + kTetrahedronHeader + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n200 1 2 3\n",
         "face 0 vertex_indices length 200 is more than the remaining"},
        {"truncated.ply", header + kTetrahedronHeader + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2\n",
         "ends early, at face 3 vertex index"},
        {"word.ply", header + kTetrahedronHeader + "0 0 0\n1 zero 0\n", "vertex 1 y 'zero' is not a number"},
        {"negative-index.ply", header + kTetrahedronHeader + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 -2 1\n",
         "face 0 vertex index must be an integer in [0, 4294967295], got -2"},
        {"index-range.ply", header + kTetrahedronHeader + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 9\n",
         "vertex index 9, out of range (4 vertices)"},
        {"truncated-binary.ply", binaryTetrahedron(false).substr(0, binaryTetrahedron(false).size() - 3),
         "face 3 vertex_indices length 3 is more than the remaining 9 bytes can hold"},
    };
    for (const Case &c : cases)
    {
        const std::string message = kPly.error(c.name, c.bytes);
        EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
        EXPECT_NE(message.find(c.name), std::string::npos) << "the message names the file: " << message;
    }
}
