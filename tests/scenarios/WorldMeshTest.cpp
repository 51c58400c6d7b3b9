// Mesh loading (assimp test models, direct binary STL reader), placement, errors, and the exact
// point-to-surface distance of MeshObstacle against brute force.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "flexroute/scenarios/MeshLoader.h"
#include "flexroute/scenarios/MeshObstacle.h"
#include "flexroute/scenarios/ScenarioError.h"

#include "WorldTestGeometry.h"

#include "ScenarioTestFiles.h"

using namespace flexroute;
using Eigen::Vector3d;

namespace
{
    using scenariotest::kAssimpModels;

    void expectSameBox(const Eigen::AlignedBox3d &a, const Eigen::AlignedBox3d &b, double tol)
    {
        EXPECT_LT((a.min() - b.min()).cwiseAbs().maxCoeff(), tol) << a.min().transpose() << " vs " << b.min().transpose();
        EXPECT_LT((a.max() - b.max()).cwiseAbs().maxCoeff(), tol) << a.max().transpose() << " vs " << b.max().transpose();
    }
}  // namespace

TEST(WorldMesh, SameMeshInStlObjPlyOffAgrees)
{
    if (!std::filesystem::exists(kAssimpModels + "/STL/Wuson.stl"))
        GTEST_SKIP() << "assimp-testmodels not installed";
    const TriangleMesh stl = MeshReader::readFile(kAssimpModels + "/STL/Wuson.stl", "obstacles[0].mesh");
    const TriangleMesh obj = MeshReader::readFile(kAssimpModels + "/OBJ/WusonOBJ.obj", "obstacles[1].mesh");
    const TriangleMesh ply = MeshReader::readFile(kAssimpModels + "/PLY/Wuson.ply", "obstacles[2].mesh");
    const TriangleMesh off = MeshReader::readFile(kAssimpModels + "/OFF/Wuson.off", "obstacles[3].mesh");
    EXPECT_GT(stl.triangleCount(), 1000u);
    EXPECT_EQ(obj.triangleCount(), stl.triangleCount());
    EXPECT_EQ(ply.triangleCount(), stl.triangleCount());
    EXPECT_EQ(off.triangleCount(), stl.triangleCount());
    const double tol = 1e-4 * stl.boundingBox().sizes().norm();
    expectSameBox(obj.boundingBox(), stl.boundingBox(), tol);
    expectSameBox(ply.boundingBox(), stl.boundingBox(), tol);
    expectSameBox(off.boundingBox(), stl.boundingBox(), tol);
}

TEST(WorldMesh, DirectBinaryStlMatchesAsciiStl)
{
    const std::string binary = kAssimpModels + "/STL/Spider_binary.stl", ascii = kAssimpModels + "/STL/Spider_ascii.stl";
    if (!std::filesystem::exists(binary))
        GTEST_SKIP() << "assimp-testmodels not installed";
    ASSERT_TRUE(MeshReader::isBinaryStl(binary));
    ASSERT_FALSE(MeshReader::isBinaryStl(ascii));
    const TriangleMesh b = MeshReader::readFile(binary, "obstacles[0].mesh");
    const TriangleMesh a = MeshReader::readFile(ascii, "obstacles[0].mesh");
    EXPECT_EQ(a.triangleCount(), b.triangleCount());
    expectSameBox(a.boundingBox(), b.boundingBox(), 1e-3);
}

TEST(WorldMesh, TwoCylinderEngineGlbLoads)
{
    const std::string glb = kAssimpModels + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    if (!std::filesystem::exists(glb))
        GTEST_SKIP() << "assimp-testmodels not installed";
    const TriangleMesh engine = MeshReader::readFile(glb, "obstacles[0].mesh");
    EXPECT_GT(engine.triangleCount(), 10000u);
    EXPECT_TRUE(engine.boundingBox().sizes().allFinite());
    EXPECT_GT(engine.boundingBox().sizes().minCoeff(), 0.0);
    const TriangleMesh gltf = MeshReader::readFile(kAssimpModels + "/glTF2/BoxTextured-glTF/BoxTextured.gltf", "obstacles[1].mesh");
    EXPECT_EQ(gltf.triangleCount(), 12u);  // a cube
}

TEST(WorldMesh, ErrorsNameKeyPathAndFile)
{
    auto expectError = [](const std::string &path, const std::string &needle) {
        try
        {
            MeshReader::readFile(path, "obstacles[4].mesh");
            ADD_FAILURE() << "no error for " << path;
        }
        catch (const ScenarioError &e)
        {
            EXPECT_EQ(e.keyPath(), "obstacles[4].mesh.file");
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectError(scenariotest::tempPath("world", "missing.stl"), "does not exist");
    // Only degenerate triangles (repeated corners, collinear corners): no triangles remain.
    const std::string degenerate = scenariotest::tempPath("world", "degenerate.stl");
    worldtest::writeBinaryStl(degenerate, {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
    expectError(degenerate, "no triangles");
    const std::string emptyAscii = scenariotest::tempPath("world", "empty.stl");
    std::ofstream(emptyAscii) << "solid empty\nendsolid empty\n";
    EXPECT_THROW(MeshReader::readFile(emptyAscii, "obstacles[4].mesh"), ScenarioError);
    const std::string garbage = scenariotest::tempPath("world", "garbage.obj");
    std::ofstream(garbage) << "this is not a mesh\n";
    EXPECT_THROW(MeshReader::readFile(garbage, "obstacles[4].mesh"), ScenarioError);
    if (std::filesystem::exists(kAssimpModels + "/invalid/empty.obj"))
    {
        EXPECT_THROW(MeshReader::readFile(kAssimpModels + "/invalid/empty.obj", "obstacles[4].mesh"), ScenarioError);
    }
    for (const auto &f : {degenerate, emptyAscii, garbage})
        std::remove(f.c_str());
}

TEST(WorldMesh, DegenerateTrianglesAreDroppedAndPlacementIsScaleRotateTranslate)
{
    const std::string path = scenariotest::tempPath("world", "placed.stl");
    // One good triangle, one zero-area triangle.
    worldtest::writeBinaryStl(path, {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}, {1, 1, 1}, {2, 2, 2}});
    MeshSpec spec;
    spec.file = path;
    spec.scale = 2.0;
    spec.rotation = Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix();
    spec.translation = {10, 20, 30};
    const TriangleMesh mesh = MeshLoader::load(spec, "obstacles[0].mesh");
    ASSERT_EQ(mesh.triangleCount(), 1u);
    // (1,0,0) -> scale (2,0,0) -> rotate (0,2,0) -> translate (10,22,30); (0,2,0) -> (0,4,0) -> (-4,0,0) -> (6,20,30).
    const auto &t = mesh.triangles[0];
    EXPECT_LT((mesh.vertices[t[0]] - Vector3d(10, 22, 30)).norm(), 1e-12);
    EXPECT_LT((mesh.vertices[t[1]] - Vector3d(6, 20, 30)).norm(), 1e-12);
    EXPECT_LT((mesh.vertices[t[2]] - Vector3d(10, 20, 36)).norm(), 1e-12);
    MeshSpec bad = spec;
    bad.scale = 0.0;
    EXPECT_THROW(MeshLoader::load(bad, "obstacles[0].mesh"), ScenarioError);
    std::remove(path.c_str());
}

TEST(WorldMesh, SurfaceDistanceMatchesBruteForce)
{
    const std::vector<Vector3d> corners = worldtest::torusTriangles(30.0, 8.0, 24, 12);
    TriangleMesh mesh;
    for (std::size_t k = 0; k < corners.size(); k += 3)
    {
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        mesh.vertices.insert(mesh.vertices.end(), {corners[k], corners[k + 1], corners[k + 2]});
        mesh.triangles.push_back({base, base + 1, base + 2});
    }
    for (int threads : {1, 2})
    {
        const MeshObstacle obstacle(mesh, "obstacles[0].mesh", threads);
        EXPECT_FALSE(obstacle.isSolid());
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> coord(-50.0, 50.0);
        for (int i = 0; i < 3000; ++i)
        {
            const Vector3d p(coord(rng), coord(rng), 0.4 * coord(rng));
            double reference = std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k < corners.size(); k += 3)
                reference = std::min(reference, worldtest::pointTriangleDistance(p, corners[k], corners[k + 1], corners[k + 2]));
            const DistanceResult r = obstacle.closest(p);
            ASSERT_NEAR(r.distance, reference, 1e-9) << p.transpose();
            EXPECT_NEAR((r.point - p).norm(), r.distance, 1e-9);
            if (r.distance > 1e-6)
            {
                EXPECT_LT((r.normal - (p - r.point).normalized()).norm(), 1e-9);
            }
        }
        // A vertex of the mesh is at distance 0.
        EXPECT_NEAR(obstacle.signedDistance(corners[5]), 0.0, 1e-12);
    }
}

TEST(WorldMesh, SegmentTriangleDistanceMatchesDenseSampling)
{
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 2000; ++i)
    {
        const Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
        Vector3d p(2 * u(rng), 2 * u(rng), 2 * u(rng)), q(2 * u(rng), 2 * u(rng), 2 * u(rng));
        if (i % 10 == 0)
            q = p;  // a degenerate segment (a point)
        if (i % 10 == 1)
            q = p + 0.5 * (b - a);  // parallel to an edge
        double sampled = std::numeric_limits<double>::infinity();
        const int n = 4000;
        for (int k = 0; k <= n; ++k)
            sampled = std::min(sampled, worldtest::pointTriangleDistance(p + (q - p) * (double(k) / n), a, b, c));
        const double exact = segmentTriangleDistance(p, q, a, b, c);
        // Sampling overestimates by at most half a sample step.
        ASSERT_LE(exact, sampled + 1e-12) << i;
        ASSERT_GE(exact, sampled - 0.5 * (q - p).norm() / n - 1e-12) << i;
    }
}
