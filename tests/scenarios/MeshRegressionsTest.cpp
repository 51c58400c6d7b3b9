// Inputs that once crashed or hung the mesh loader (found by tests/fuzz/mesh_loader_fuzzer) must now
// load or fail with a ScenarioError — never abort.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "flexroute/meshes/MeshReader.h"
#include "flexroute/scenarios/ScenarioError.h"

#include "fuzz/MeshFuzzInput.h"

namespace fs = std::filesystem;

namespace
{
    /** The fuzzer's input layout (fuzz/MeshFuzzInput.h): byte 0 picks the extension, the rest is the file. */
    fs::path materialise(const fs::path &input, const fs::path &directory)
    {
        std::ifstream in(input, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const fs::path path = directory / (input.filename().string() +
                                           flexroute::fuzzinput::meshExtension(static_cast<unsigned char>(bytes.at(0))));
        std::ofstream(path, std::ios::binary) << bytes.substr(1);
        return path;
    }
}  // namespace

TEST(MeshLoaderRegression, FuzzFoundInputsNeverAbort)
{
    const fs::path directory = fs::path(FLEXROUTE_BINARY_DIR) / "test-output" / "mesh-regressions";
    fs::create_directories(directory);
    int inputs = 0;
    for (const auto &entry : fs::directory_iterator(fs::path(FLEXROUTE_SOURCE_DIR) / "tests/fuzz/known-crashes"))
    {
        ++inputs;
        const fs::path path = materialise(entry.path(), directory);
        try
        {
            const flexroute::TriangleMesh mesh = flexroute::MeshReader::readFile(path.string(), "obstacles[0].mesh");
            for (const auto &triangle : mesh.triangles)
                for (auto index : triangle)
                    EXPECT_LT(index, mesh.vertices.size()) << path;
        }
        catch (const flexroute::ScenarioError &error)
        {
            EXPECT_NE(std::string(error.what()).find("obstacles[0].mesh"), std::string::npos) << error.what();
        }
    }
    EXPECT_GE(inputs, 2);
}
