#ifndef FLEXROUTE_MESHES_MESHREADER_H
#define FLEXROUTE_MESHES_MESHREADER_H

#include <cstddef>
#include <cstdint>
#include <string>

#include "flexroute/common/InputError.h"
#include "flexroute/meshes/TriangleMesh.h"

namespace flexroute
{
    /** \brief Most bytes one mesh may read: its file and every file it references (glTF buffers)
        together (512 MiB: a binary STL of 10.7 M triangles). */
    inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{512} << 20;

    /** \brief Most triangles all meshes of a scenario may hold together (before zero-area triangles
        are dropped; glTF instances counted once per instance). */
    inline constexpr std::size_t kMaxMeshTriangles = 10'000'000;

    /** \brief Most vertices one mesh file may hold (three per triangle of the triangle limit). */
    inline constexpr std::size_t kMaxMeshVertices = 3 * kMaxMeshTriangles;

    /** \brief Most glTF nodes visited in one file's scene (each node of a glTF lies in one tree, so
        this is also the most mesh instances). */
    inline constexpr std::size_t kMaxGltfNodes = 1'000'000;

    /** \brief Deepest nesting of arrays and objects in a glTF's JSON. */
    inline constexpr int kMaxGltfJsonDepth = 64;

    /** \brief Most values in a glTF's JSON (nlohmann-json holds each in 16 bytes and more). */
    inline constexpr std::size_t kMaxGltfJsonValues = 16'000'000;

    /** \brief The caps a mesh file is read under (docs/hardening.md, "Limits"). */
    struct MeshLimits
    {
        /** \brief Bytes the mesh may read: its file and the files it references. */
        std::uintmax_t maxBytes{kMaxMeshFileBytes};
        /** \brief Triangles the file may still hold (less than triangleLimit when earlier meshes of
            the scenario used some). */
        std::size_t maxTriangles{kMaxMeshTriangles};
        /** \brief Vertices the file may hold. */
        std::size_t maxVertices{kMaxMeshVertices};
        /** \brief The scenario's triangle limit, named in the message when maxTriangles is exceeded. */
        std::size_t triangleLimit{kMaxMeshTriangles};
        /** \brief The folder tree that files a mesh references (glTF buffers) must lie in, after
            symbolic links are resolved; "" = the mesh file's own folder. */
        std::string referenceRoot;
    };

    /** \brief The error of a mesh that would take the scenario's meshes past MeshLimits::triangleLimit.
        Its message names the limit, never what was left of it, so that it does not depend on the
        order in which the World loads meshes. */
    class MeshTriangleLimitError : public InputError
    {
    public:
        MeshTriangleLimitError(const std::string &keyPath, const std::string &path, std::size_t limit)
          : InputError("", keyPath + ".file",
                       "mesh file '" + path + "' takes the scenario's meshes past " + std::to_string(limit) +
                           " triangles, the limit of all meshes together")
        {
        }
    };

    /** \brief Reads triangle surfaces from the formats of the scenario contract: STL (ASCII and
        binary), OBJ, PLY (ASCII and binary), OFF and glTF 2.0 (.gltf with embedded or external
        buffers, .glb), each with flexroute's own reader.

        The format is the file's extension (any case); a file whose content is recognisably another
        format (a COLLADA, zip, GLB or PLY file named .stl, say) is refused, and so is every other
        extension. No third-party importer is involved: assimp 5.2's importers crash, hang or
        exhaust memory on malformed or hostile files (tests/fuzz, docs/hardening.md). Every file is
        opened without blocking and must be a regular file; every reader checks counts against the
        bytes present before it allocates, and keeps to MeshLimits.

        Polygons become fans; points and lines are ignored; glTF node transforms are applied.
        Duplicate vertices are kept (harmless); zero-area triangles (|(b-a)×(c-a)| <= 1e-12 ·
        longest edge², which includes repeated corners) and triangles with a non-finite corner are
        dropped. OBJ material libraries are never opened (they carry no geometry). */
    class MeshReader
    {
    public:
        /** \brief The triangles of \e path in the file's own coordinates.
            \throws InputError with key path \e keyPath + ".file" (and no file name: the caller
            adds the scenario's) when the file is missing, not a regular file, of another format,
            malformed, beyond a limit of \e limits (MeshTriangleLimitError for the triangles), or
            holds no triangle of non-zero area. */
        static TriangleMesh readFile(const std::string &path, const std::string &keyPath, const MeshLimits &limits = {},
                                     std::size_t *trianglesRead = nullptr);

        /** \brief True when \e path holds a binary STL (its size is 84 + 50 · the count in its header). */
        static bool isBinaryStl(const std::string &path);

    private:
        static void dropDegenerateTriangles(TriangleMesh &mesh);
    };
}  // namespace flexroute

#endif
