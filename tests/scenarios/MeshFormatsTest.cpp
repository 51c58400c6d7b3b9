// The mesh formats flexroute reads with its own readers (ASCII STL, OBJ, glTF/GLB here; binary STL,
// OFF and PLY in their own tests): agreement with assimp on assimp's test models, the formats it
// refuses by extension and by content, what a glTF may reference, and the caps of MeshLimits.

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include "flexroute/scenarios/MeshLoader.h"
#include "flexroute/scenarios/ScenarioError.h"

#include "ScenarioTestFiles.h"

using namespace flexroute;
using Eigen::Vector3d;
namespace fs = std::filesystem;

namespace
{
    const scenariotest::MeshTestFiles kFiles{"mesh-formats", "obstacles[0].mesh"};

    /** Triangles and box of \e path as assimp reads it: node transforms applied, zero-area and
        non-finite triangles dropped by the loader's rule (|(b-a)×(c-a)| <= 1e-12 · longest edge²). */
    struct AssimpReference
    {
        bool loaded{false};
        std::size_t triangles{0};
        Eigen::AlignedBox3d box;

        explicit AssimpReference(const std::string &path)
        {
            Assimp::Importer importer;
            const aiScene *scene = importer.ReadFile(path, aiProcess_Triangulate);
            if (scene == nullptr || scene->mRootNode == nullptr)
                return;
            loaded = true;
            walk(*scene, *scene->mRootNode, aiMatrix4x4());
        }

        void walk(const aiScene &scene, const aiNode &node, const aiMatrix4x4 &parent)
        {
            const aiMatrix4x4 transform = parent * node.mTransformation;
            for (unsigned m = 0; m < node.mNumMeshes; ++m)
            {
                const aiMesh &mesh = *scene.mMeshes[node.mMeshes[m]];
                for (unsigned f = 0; f < mesh.mNumFaces; ++f)
                {
                    if (mesh.mFaces[f].mNumIndices != 3)
                        continue;
                    Vector3d c[3];
                    for (int k = 0; k < 3; ++k)
                    {
                        const aiVector3D p = transform * mesh.mVertices[mesh.mFaces[f].mIndices[k]];
                        c[k] = Vector3d(p.x, p.y, p.z);
                    }
                    const double longest = std::max({(c[1] - c[0]).squaredNorm(), (c[2] - c[1]).squaredNorm(),
                                                     (c[0] - c[2]).squaredNorm()});
                    if (!c[0].allFinite() || !c[1].allFinite() || !c[2].allFinite() || longest == 0.0 ||
                        (c[1] - c[0]).cross(c[2] - c[0]).norm() <= 1e-12 * longest)
                        continue;
                    ++triangles;
                    for (const Vector3d &x : c)
                        box.extend(x);
                }
            }
            for (unsigned c = 0; c < node.mNumChildren; ++c)
                walk(scene, *node.mChildren[c], transform);
        }
    };

    std::vector<std::string> modelsUnder(const std::string &folder, const std::vector<std::string> &extensions)
    {
        std::vector<std::string> paths;
        if (!fs::is_directory(folder))
            return paths;
        for (const auto &entry : fs::recursive_directory_iterator(folder))
        {
            std::string extension = entry.path().extension().string();
            std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
            if (entry.is_regular_file() && std::find(extensions.begin(), extensions.end(), extension) != extensions.end())
                paths.push_back(entry.path().string());
        }
        std::sort(paths.begin(), paths.end());
        return paths;
    }

    std::string errorOf(const std::string &path, const MeshLimits &limits = {})
    {
        try
        {
            MeshReader::readFile(path, "obstacles[0].mesh", limits);
        }
        catch (const ScenarioError &error)
        {
            EXPECT_EQ(error.keyPath(), "obstacles[0].mesh.file") << error.what();
            EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << "one line: " << error.what();
            return error.what();
        }
        return "";
    }

    std::string bytesOf(const std::vector<float> &floats, const std::vector<std::uint16_t> &shorts = {})
    {
        std::string bytes(floats.size() * 4 + shorts.size() * 2, '\0');
        if (!floats.empty())  // memcpy from an empty vector's null data() is undefined
            std::memcpy(bytes.data(), floats.data(), floats.size() * 4);
        if (!shorts.empty())
            std::memcpy(bytes.data() + floats.size() * 4, shorts.data(), shorts.size() * 2);
        return bytes;
    }

    std::string base64(const std::string &bytes)
    {
        static const char *digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string out;
        for (std::size_t i = 0; i < bytes.size(); i += 3)
        {
            unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
            if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
            if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
            out += digits[(v >> 18) & 63];
            out += digits[(v >> 12) & 63];
            out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
            out += i + 2 < bytes.size() ? digits[v & 63] : '=';
        }
        return out;
    }

    /** A glTF of the unit right triangle (0,0,0), (1,0,0), (0,1,0) placed by one node, its buffer at \e uri. */
    nlohmann::json triangleGltf(const std::string &uri)
    {
        using nlohmann::json;
        return json{{"asset", {{"version", "2.0"}}},
                    {"scenes", json::array({{{"nodes", {0}}}})},
                    {"nodes", json::array({{{"mesh", 0}}})},
                    {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}}})}}})},
                    {"buffers", json::array({{{"byteLength", 36}, {"uri", uri}}})},
                    {"bufferViews", json::array({{{"buffer", 0}, {"byteLength", 36}}})},
                    {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}}})}};
    }

    const std::string kTriangleBytes = bytesOf({0, 0, 0, 1, 0, 0, 0, 1, 0});

    std::string dataUri(const std::string &bytes) { return "data:application/octet-stream;base64," + base64(bytes); }

    std::string glb(const std::string &json, const std::string &binary)
    {
        std::string j = json, b = binary;
        j.append((4 - j.size() % 4) % 4, ' ');
        b.append((4 - b.size() % 4) % 4, '\0');
        auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char *>(&v), 4); };
        std::string out = "glTF" + u32(2) + u32(static_cast<std::uint32_t>(12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size())));
        out += u32(static_cast<std::uint32_t>(j.size())) + "JSON" + j;
        if (!b.empty())
            out += u32(static_cast<std::uint32_t>(b.size())) + std::string("BIN\0", 4) + b;
        return out;
    }
}  // namespace

TEST(MeshFormats, AssimpModelsReadAsAssimpReadsThem)
{
    const std::string models = scenariotest::kAssimpModels;
    const std::vector<std::string> paths = [&] {
        std::vector<std::string> all = modelsUnder(models + "/STL", {".stl"});
        for (const auto &more : {modelsUnder(models + "/OBJ", {".obj"}), modelsUnder(models + "/glTF2", {".gltf", ".glb"})})
            all.insert(all.end(), more.begin(), more.end());
        return all;
    }();
    if (paths.empty())
        GTEST_SKIP() << "assimp-testmodels not installed";
    // Where the two differ on purpose: flexroute refuses what assimp repairs or guesses.
    const std::map<std::string, std::string> refused = {
        {"draco/2CylinderEngine.gltf", "KHR_draco_mesh_compression"},
        {"IndexOutOfRange/IndexOutOfRange.gltf", "is out of range"},
        {"OBJ/box_UTF16BE.obj", "holds no triangles"},
        {"wrongTypes/badArray.gltf", "meshes[0].primitives: must be an array"}};
    int compared = 0;
    for (const std::string &path : paths)
    {
        const AssimpReference reference(path);
        const auto known = std::find_if(refused.begin(), refused.end(), [&](const auto &r) {
            return path.size() >= r.first.size() && path.compare(path.size() - r.first.size(), r.first.size(), r.first) == 0;
        });
        if (known != refused.end())
        {
            EXPECT_NE(errorOf(path).find(known->second), std::string::npos) << path << ": " << errorOf(path);
            continue;
        }
        // assimp refuses these for a material, name or texture-coordinate error; their boxes are fine.
        if (path.find("/wrongTypes/bad") != std::string::npos || path.find("/issue_3269/texcoord_crash") != std::string::npos)
        {
            EXPECT_EQ(MeshReader::readFile(path, "obstacles[0].mesh").triangleCount() % 2, 0u) << path;
            continue;
        }
        if (!reference.loaded || reference.triangles == 0)
        {
            EXPECT_NE(errorOf(path), "") << path << ": assimp finds no triangles, flexroute must refuse it";
            continue;
        }
        const TriangleMesh mesh = MeshReader::readFile(path, "obstacles[0].mesh");
        EXPECT_EQ(mesh.triangleCount(), reference.triangles) << path;
        const double tolerance = 1e-5 * std::max(1.0, reference.box.sizes().norm());
        EXPECT_LT((mesh.boundingBox().min() - reference.box.min()).cwiseAbs().maxCoeff(), tolerance) << path;
        EXPECT_LT((mesh.boundingBox().max() - reference.box.max()).cwiseAbs().maxCoeff(), tolerance) << path;
        ++compared;
    }
    EXPECT_GE(compared, 40);
}

TEST(MeshFormats, OtherFormatsAreRefusedByExtension)
{
    for (const char *name : {"part.dae", "part.3mf", "part.fbx", "part.3ds", "part.blend", "part.txt", "part.stl.gz"})
        EXPECT_NE(kFiles.error(name, "solid x\nendsolid x\n").find("is not supported; mesh files are .stl, .obj, .ply, .off, .gltf or .glb"),
                  std::string::npos)
            << name;
    EXPECT_NE(kFiles.error("no-extension", "solid x\n").find("has no extension"), std::string::npos);
}

TEST(MeshFormats, ContentOfAnotherFormatIsRefused)
{
    const struct
    {
        const char *name, *bytes, *holds;
    } cases[] = {
        {"collada.stl", "<?xml version=\"1.0\"?>\n<COLLADA><library_geometries/></COLLADA>\n", "named STL but holds XML"},
        {"collada.obj", "  <COLLADA>", "named OBJ but holds XML"},
        {"zip.obj", "PK\x03\x04rest of a 3MF", "holds a zip archive"},
        {"glb.stl", "glTF\x02\0\0\0", "named STL but holds glTF"},
        {"ply.off", "ply\nformat ascii 1.0\n", "named OFF but holds PLY"},
        {"off.ply", "OFF\n3 1 0\n", "named PLY but holds OFF"},
        {"json.obj", "{\"asset\": {\"version\": \"2.0\"}}", "named OBJ but holds glTF"},
        {"fbx.gltf", "Kaydara FBX Binary  \0", "named glTF but holds FBX"},
    };
    for (const auto &c : cases)
        EXPECT_NE(kFiles.error(c.name, c.bytes).find(c.holds), std::string::npos) << c.name << ": " << kFiles.error(c.name, c.bytes);
}

TEST(MeshFormats, AsciiStlSolidsLoopsAndErrors)
{
    const std::string facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex +0 1e0 0\nendloop\nendfacet\n";
    const TriangleMesh two = kFiles.read("two.stl", "solid a\n" + facet + "endsolid a\nsolid b\n" + facet + "endsolid b\n");
    EXPECT_EQ(two.triangleCount(), 2u);
    const TriangleMesh quad = kFiles.read("quad.stl", "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                                      "vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\n");  // no endsolid
    EXPECT_EQ(quad.triangleCount(), 2u);
    EXPECT_NE(kFiles.error("cut.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n").find("line 4: ends inside a facet"),
              std::string::npos);
    EXPECT_NE(kFiles.error("word.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 x 0\n").find("line 4: vertex coordinate 'x' is not a number"),
              std::string::npos);
    EXPECT_NE(kFiles.error("order.stl", "solid a\nouter loop\n").find("line 2: 'outer' out of place"), std::string::npos);
    EXPECT_NE(kFiles.error("binary-cut.stl", std::string(84, 'x') + "short").find("truncated?"), std::string::npos);
}

TEST(MeshFormats, ObjFacesIndicesAndMaterialsNeverOpened)
{
    // A FIFO as material library: the reader must never open it (that would block forever).
    const std::string fifo = scenariotest::tempPath("mesh-formats", "materials.mtl");
    std::remove(fifo.c_str());
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const TriangleMesh mesh = kFiles.read("forms.obj", "mtllib " + fifo + "\nusemtl red\n# a comment\nv 0 0 0\nv 1 0 0\n"
                                                       "v 1 1 0 0.5 0.5 0.5\nv 0 1 \\\n 0\nvt 0 0\nvn 0 0 1\n"
                                                       "f 1/1/1 2/1/1 3/1/1\nf -4//1 -2//1 -1//1\nf 1 3 4 2\nl 1 2\np 3\n");
    std::remove(fifo.c_str());
    ASSERT_EQ(mesh.vertices.size(), 4u);
    EXPECT_EQ(mesh.vertices[3], Vector3d(0, 1, 0));  // the continued line
    ASSERT_EQ(mesh.triangleCount(), 4u);             // 1 + 1 + the quad's 2
    EXPECT_EQ(mesh.triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
    EXPECT_NE(kFiles.error("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n").find("line 4: vertex index 0 is out of range"),
              std::string::npos);
    EXPECT_NE(kFiles.error("back.obj", "v 0 0 0\nf -1 -2 -3\n").find("line 2: vertex index -2 is out of range (1 vertices so far)"),
              std::string::npos);
    EXPECT_NE(kFiles.error("ahead.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n").find("vertex index 9 is out of range (2 vertices)"),
              std::string::npos);
    EXPECT_NE(kFiles.error("nan-word.obj", "v 0 zero 0\n").find("line 1: vertex coordinate 'zero' is not a number"),
              std::string::npos);
}

TEST(MeshFormats, GltfNodeTransformsModesAndBuffers)
{
    // Node 0 translates by (10, 0, 0) and holds node 1, which scales by 2 and rotates 90° about z;
    // the mesh is drawn as triangles, as a strip and as a fan (each one triangle of 3 corners).
    nlohmann::json gltf = triangleGltf(dataUri(kTriangleBytes));
    gltf["nodes"] = {{{"children", {1}}, {"translation", {10, 0, 0}}},
                     {{"mesh", 0}, {"scale", {2, 2, 2}}, {"rotation", {0, 0, std::sqrt(0.5), std::sqrt(0.5)}}}};
    gltf["meshes"][0]["primitives"] = {{{"attributes", {{"POSITION", 0}}}},
                                       {{"attributes", {{"POSITION", 0}}}, {"mode", 5}},
                                       {{"attributes", {{"POSITION", 0}}}, {"mode", 6}},
                                       {{"attributes", {{"POSITION", 0}}}, {"mode", 1}}};  // lines: no surface
    const TriangleMesh mesh = kFiles.read("placed.gltf", gltf.dump());
    ASSERT_EQ(mesh.triangleCount(), 3u);
    // (1,0,0) -> scaled (2,0,0) -> rotated (0,2,0) -> translated (10,2,0); (0,1,0) -> (-2,0,0) -> (8,0,0).
    EXPECT_LT((mesh.vertices[mesh.triangles[0][1]] - Vector3d(10, 2, 0)).norm(), 1e-6);
    EXPECT_LT((mesh.vertices[mesh.triangles[0][2]] - Vector3d(8, 0, 0)).norm(), 1e-6);
    // A column-major matrix gives the same placement; a GLB carries the buffer in its binary chunk.
    nlohmann::json matrix = triangleGltf(dataUri(kTriangleBytes));
    matrix["nodes"] = {{{"mesh", 0}, {"matrix", {0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 10, 0, 0, 1}}}};
    const TriangleMesh byMatrix = kFiles.read("matrix.gltf", matrix.dump());
    EXPECT_LT((byMatrix.vertices[byMatrix.triangles[0][1]] - Vector3d(10, 2, 0)).norm(), 1e-9);
    nlohmann::json binary = triangleGltf("");
    binary["buffers"][0].erase("uri");
    EXPECT_EQ(kFiles.read("binary.glb", glb(binary.dump(), kTriangleBytes)).triangleCount(), 1u);
    // An external buffer beside the glTF, with a percent-encoded name.
    scenariotest::writeTestFile("mesh-formats", "tri angle.bin", kTriangleBytes);
    EXPECT_EQ(kFiles.read("external.gltf", triangleGltf("tri%20angle.bin").dump()).triangleCount(), 1u);
}

TEST(MeshFormats, GltfReferencesStayInsideTheFolderAndAreRegularFiles)
{
    const fs::path folder = fs::path(FLEXROUTE_BINARY_DIR) / "test-output" / "mesh-formats-refs";
    fs::remove_all(folder);
    fs::create_directories(folder / "scene" / "parts");
    std::ofstream(folder / "outside.bin", std::ios::binary) << kTriangleBytes;
    std::ofstream(folder / "scene" / "shared.bin", std::ios::binary) << kTriangleBytes;
    const fs::path fifo = folder / "scene" / "parts" / "pipe.bin";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    fs::create_symlink(folder / "outside.bin", folder / "scene" / "parts" / "link.bin");
    auto errorFor = [&](const std::string &uri, const std::string &root) {
        const fs::path file = folder / "scene" / "parts" / "part.gltf";
        std::ofstream(file) << triangleGltf(uri).dump();
        MeshLimits limits;
        limits.referenceRoot = root;
        return errorOf(file.string(), limits);
    };
    const std::string parts = (folder / "scene" / "parts").string(), scene = (folder / "scene").string();
    EXPECT_NE(errorFor("pipe.bin", "").find("is a FIFO"), std::string::npos);
    EXPECT_NE(errorFor("../../outside.bin", "").find("lies outside the folder"), std::string::npos);
    EXPECT_NE(errorFor("../shared.bin", parts).find("lies outside the folder"), std::string::npos);
    EXPECT_EQ(errorFor("../shared.bin", scene), "") << "inside the scenario's folder tree";
    EXPECT_NE(errorFor("link.bin", scene).find("lies outside the folder"), std::string::npos) << "links are followed";
    EXPECT_NE(errorFor("../../../../../../../../etc/passwd", scene).find("lies outside the folder"), std::string::npos);
    EXPECT_NE(errorFor("/etc/passwd", scene).find("absolute paths and URI schemes other than data: are refused"), std::string::npos);
    EXPECT_NE(errorFor("file:///etc/passwd", scene).find("URI schemes other than data:"), std::string::npos);
    EXPECT_NE(errorFor("missing.bin", scene).find("does not exist"), std::string::npos);
    // MeshLoader::load takes the scenario's folder tree as the root when the mesh lies in it.
    MeshSpec spec;
    spec.file = "parts/part.gltf";
    std::ofstream(folder / "scene" / "parts" / "part.gltf") << triangleGltf("../shared.bin").dump();
    EXPECT_EQ(MeshLoader::load(spec, "obstacles[0].mesh", (folder / "scene" / "s.yaml").string()).triangleCount(), 1u);
    EXPECT_THROW(MeshLoader::load(spec, "obstacles[0].mesh", (folder / "scene" / "parts" / "s.yaml").string()), ScenarioError);
    fs::remove_all(folder);
}

TEST(MeshFormats, GltfHierarchiesAreTreesAndTheJsonIsBounded)
{
    nlohmann::json dag = triangleGltf(dataUri(kTriangleBytes));
    dag["nodes"] = {{{"children", {1, 2}}}, {{"children", {2}}}, {{"mesh", 0}}};  // node 2 has two parents
    EXPECT_NE(kFiles.error("dag.gltf", dag.dump()).find("nodes[1].children: node 2 has a second parent"), std::string::npos);
    nlohmann::json cycle = triangleGltf(dataUri(kTriangleBytes));
    cycle["nodes"] = {{{"children", {1}}, {"mesh", 0}}, {{"children", {0}}}};
    EXPECT_NE(kFiles.error("cycle.gltf", cycle.dump()).find("scenes[0].nodes: node 0 is a root but has a parent"), std::string::npos);
    nlohmann::json twice = triangleGltf(dataUri(kTriangleBytes));
    twice["scenes"][0]["nodes"] = {0, 0};
    EXPECT_NE(kFiles.error("twice.gltf", twice.dump()).find("lists node 0 twice"), std::string::npos);
    // A chain 20,000 nodes deep is read without recursion.
    nlohmann::json chain = triangleGltf(dataUri(kTriangleBytes));
    chain["nodes"] = nlohmann::json::array();
    for (int n = 0; n < 20000; ++n)
        chain["nodes"].push_back(n + 1 < 20000 ? nlohmann::json{{"children", {n + 1}}} : nlohmann::json{{"mesh", 0}});
    EXPECT_EQ(kFiles.read("chain.gltf", chain.dump()).triangleCount(), 1u);
    const std::string deep = std::string(200000, '[') + std::string(200000, ']');
    EXPECT_NE(kFiles.error("deep.gltf", deep).find("nests arrays and objects deeper than 64 levels"), std::string::npos);
    EXPECT_NE(kFiles.error("bad.gltf", "{\"asset\": ").find("is not valid JSON"), std::string::npos);
    EXPECT_NE(kFiles.error("old.gltf", "{\"asset\": {\"version\": \"1.0\"}}").find("only glTF 2.x is supported"), std::string::npos);
}

TEST(MeshFormats, GltfCountsAndOffsetsMustFitTheirBuffers)
{
    nlohmann::json glbJson = triangleGltf("");
    glbJson["buffers"][0].erase("uri");
    std::string huge = glb(glbJson.dump(), kTriangleBytes);
    const std::uint32_t length = 0xFFFFFFF0u;
    std::memcpy(huge.data() + 12, &length, 4);
    EXPECT_NE(kFiles.error("huge-chunk.glb", huge).find("JSON chunk length 4294967280 reaches beyond"), std::string::npos);
    nlohmann::json count = triangleGltf(dataUri(kTriangleBytes));
    count["accessors"][0]["count"] = 4000000000u;
    EXPECT_NE(kFiles.error("count.gltf", count.dump()).find("reach beyond its buffer view of 36 bytes"), std::string::npos);
    nlohmann::json view = triangleGltf(dataUri(kTriangleBytes));
    view["bufferViews"][0]["byteOffset"] = 8;
    EXPECT_NE(kFiles.error("view.gltf", view.dump()).find("bufferViews[0]: reaches beyond its buffer of 36 bytes"), std::string::npos);
    nlohmann::json length36 = triangleGltf(dataUri(kTriangleBytes));
    length36["buffers"][0]["byteLength"] = 1u << 30;
    EXPECT_NE(kFiles.error("length.gltf", length36.dump()).find("byteLength 1073741824 exceeds the 36 bytes of its data"),
              std::string::npos);
    nlohmann::json draco = triangleGltf(dataUri(kTriangleBytes));
    draco["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    EXPECT_NE(kFiles.error("draco.gltf", draco.dump()).find("is not supported (it may change the geometry)"), std::string::npos);
}

TEST(MeshFormats, LimitsAreCheckedBeforeTheMemoryIsTaken)
{
    // A sparse file larger than the byte cap: refused from its size, nothing read.
    const std::string sparse = scenariotest::tempPath("mesh-formats", "sparse.stl");
    {
        std::ofstream(sparse, std::ios::binary) << "solid x\n";
    }
    fs::resize_file(sparse, kMaxMeshFileBytes + 1);
    EXPECT_NE(errorOf(sparse).find("is 536870913 bytes (512 MiB), more than the 536870912 bytes (512 MiB) a mesh may read"),
              std::string::npos);
    std::remove(sparse.c_str());
    // Triangles and vertices: with a cap of 4 triangles, five are too many (every format counts
    // before it allocates); instances of a glTF mesh count once each.
    MeshLimits four;
    four.maxTriangles = four.triangleLimit = 4;
    four.maxVertices = 100;
    std::string stl;
    for (int t = 0; t < 5; ++t)
        stl += "facet normal 0 0 1\nouter loop\nvertex 0 0 " + std::to_string(t) + "\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
    const std::string ascii = scenariotest::writeTestFile("mesh-formats", "five.stl", "solid five\n" + stl + "endsolid five\n");
    EXPECT_NE(errorOf(ascii, four).find("takes the scenario's meshes past 4 triangles"), std::string::npos);
    nlohmann::json five = triangleGltf(dataUri(kTriangleBytes));
    five["nodes"] = nlohmann::json::array();
    five["scenes"][0]["nodes"] = nlohmann::json::array();
    for (int n = 0; n < 5; ++n)
    {
        five["nodes"].push_back({{"mesh", 0}, {"translation", {0, 0, n}}});
        five["scenes"][0]["nodes"].push_back(n);
    }
    const std::string instances = scenariotest::writeTestFile("mesh-formats", "five.gltf", five.dump());
    EXPECT_NE(errorOf(instances, four).find("past 4 triangles"), std::string::npos);
    EXPECT_THROW(MeshReader::readFile(instances, "obstacles[0].mesh", four), MeshTriangleLimitError);
    four.maxTriangles = 100;
    four.maxVertices = 12;
    EXPECT_NE(errorOf(instances, four).find("holds more than 12 vertices"), std::string::npos);
    EXPECT_NE(errorOf(ascii, four).find("holds more than 12 vertices"), std::string::npos);
    EXPECT_EQ(MeshReader::readFile(instances, "obstacles[0].mesh").triangleCount(), 5u);
}
