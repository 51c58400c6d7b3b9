// libFuzzer target: arbitrary bytes as a mesh file. MeshReader only reads files, so each input is
// written to a private temporary file; the first byte picks the extension (the loader chooses its
// reader by extension: STL, OBJ, PLY, OFF, glTF, GLB; MeshFuzzInput.h), the rest is the file.
// MeshReader must return a mesh whose triangles index existing, finite vertices, or throw
// ScenarioError.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

#include "flexroute/meshes/MeshReader.h"
#include "flexroute/scenarios/ScenarioError.h"

#include "MeshFuzzInput.h"

namespace
{
    std::string scratchPath(const char *extension)
    {
        const char *dir = std::getenv("TMPDIR");
        return std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/flexroute-mesh-fuzz-" +
               std::to_string(static_cast<long>(getpid())) + extension;
    }

    void checkMesh(const flexroute::TriangleMesh &mesh)
    {
        if (mesh.triangles.empty())
            std::abort();
        for (const auto &triangle : mesh.triangles)
            for (std::uint32_t v : triangle)
                if (v >= mesh.vertices.size() || !mesh.vertices[v].allFinite())
                    std::abort();
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size == 0)
        return 0;
    const std::string path = scratchPath(flexroute::fuzzinput::meshExtension(data[0]));
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char *>(data + 1), static_cast<std::streamsize>(size - 1));
    }
    try
    {
        checkMesh(flexroute::MeshReader::readFile(path, "obstacles[0].mesh"));
    }
    catch (const flexroute::ScenarioError &)
    {
    }
    std::remove(path.c_str());
    return 0;
}
