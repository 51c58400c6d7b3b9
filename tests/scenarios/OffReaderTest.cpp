// The direct OFF reader behind MeshLoader: hand-written files with known triangles, assimp's own OFF
// test models, and malformed files that must fail with a message naming the line and the problem.

#include <string>

#include <gtest/gtest.h>

#include "flexroute/meshes/MeshReader.h"

#include "ScenarioTestFiles.h"

using flexroute::MeshReader;
using flexroute::TriangleMesh;

namespace
{
    using flexroute::scenariotest::kAssimpModels;

    const flexroute::scenariotest::MeshTestFiles kOff{"off", "obstacles[2].mesh"};

    const std::string kTetrahedron = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}  // namespace

TEST(OffReader, TetrahedronWithHeaderCommentsAndCountsOnTheHeaderLine)
{
    const TriangleMesh a = kOff.read("tet-a.off", "OFF\n# a comment\n4 4 6\n" + kTetrahedron);
    const TriangleMesh b = kOff.read("tet-b.off", "OFF 4 4 6  # counts on the header line\n\n" + kTetrahedron);
    const TriangleMesh c = kOff.read("tet-c.off", "4 4 6\n" + kTetrahedron);  // the keyword is optional
    for (const TriangleMesh *mesh : {&a, &b, &c})
    {
        ASSERT_EQ(mesh->vertices.size(), 4u);
        ASSERT_EQ(mesh->triangleCount(), 4u);
        EXPECT_EQ(mesh->triangles[1], (std::array<std::uint32_t, 3>{0, 1, 3}));
        EXPECT_EQ(mesh->vertices[3], Eigen::Vector3d(0, 0, 1));
    }
}

TEST(OffReader, QuadsAreFannedAndExtraVertexAndFaceFieldsIgnored)
{
    // COFF: each vertex carries an RGBA colour; the face carries an RGB colour.
    const TriangleMesh mesh =
        kOff.read("quad.off", "COFF\n4 1 0\n0 0 0 1 0 0 1\n2 0 0 1 0 0 1\n2 3 0 1 0 0 1\n0 3 0 1 0 0 1\n4 0 1 2 3 255 0 0\n");
    ASSERT_EQ(mesh.triangleCount(), 2u);
    EXPECT_EQ(mesh.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(mesh.triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
    EXPECT_EQ(mesh.vertices[2], Eigen::Vector3d(2, 3, 0));
}

TEST(OffReader, AssimpCubeModelIsTwelveTrianglesOfTheUnitCube)
{
    const TriangleMesh cube = MeshReader::readFile(kAssimpModels + "/OFF/Cube.off", "obstacles[0].mesh");
    EXPECT_EQ(cube.triangleCount(), 12u);  // six quads
    const Eigen::AlignedBox3d box = cube.boundingBox();
    EXPECT_EQ(box.min(), Eigen::Vector3d::Constant(-0.5));
    EXPECT_EQ(box.max(), Eigen::Vector3d::Constant(0.5));
}

TEST(OffReader, AssimpInvalidModelsFailWithTheirProblem)
{
    const auto messageOf = [](const std::string &path) {
        return flexroute::scenariotest::meshErrorOf(path, "obstacles[0].mesh");
    };
    EXPECT_NE(messageOf(kAssimpModels + "/OFF/invalid.off").find("the counts promise 3 vertices and 4 faces but only 6 lines follow"), std::string::npos);
    EXPECT_NE(messageOf(kAssimpModels + "/invalid/OutOfMemory.off").find("too large"), std::string::npos);
    EXPECT_NE(messageOf(kAssimpModels + "/invalid/empty.off").find("empty"), std::string::npos);
}

TEST(OffReader, MalformedFilesNameTheLineAndTheProblem)
{
    struct Case
    {
        const char *name, *text, *expected;
    };
    const Case cases[] = {
        {"truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 2\n", "line 2: the counts promise 4 vertices and 2 faces but only 4 lines follow"},
        {"no-counts.off", "OFF\n", "the vertex and face counts are missing"},
        {"one-count.off", "OFF\n3\n", "line 2: the face count is missing"},
        {"negative-count.off", "OFF\n-3 1 0\n0 0 0\n", "vertex count must be a non-negative integer, got '-3'"},
        {"word-count.off", "OFF\nthree 1 0\n", "got 'three'"},
        {"short-vertex.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "line 4: a vertex needs three coordinates"},
        {"bad-number.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "line 4: vertex coordinate 'x' is not a number"},
        {"index-range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "line 6: vertex index 3 is out of range (3 vertices)"},
        {"negative-index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "vertex index must be a non-negative integer"},
        {"short-face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "a face of 4 corners lists fewer indices"},
        {"4off.off", "4OFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n", "4OFF and nOFF"},
        {"binary.off", "OFF BINARY\n", "binary OFF is not supported"},
        {"only-points.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n1 0\n2 0 1\n", "holds no triangles"},
    };
    for (const Case &c : cases)
    {
        const std::string message = kOff.error(c.name, c.text);
        EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
        EXPECT_NE(message.find(c.name), std::string::npos) << "the message names the file: " << message;
    }
}

TEST(OffReader, OffContentIsReadOnlyUnderItsOwnExtension)
{
    EXPECT_EQ(kOff.read("tet-upper.OFF", "OFF\n4 4 6\n" + kTetrahedron).triangleCount(), 4u);
    EXPECT_NE(kOff.error("tet-off.mesh", "OFF\n4 4 6\n" + kTetrahedron).find("the format '.mesh' is not supported"),
              std::string::npos);
    EXPECT_NE(kOff.error("tet-off.stl", "OFF\n4 4 6\n" + kTetrahedron).find("is named STL but holds OFF content"),
              std::string::npos);
}
