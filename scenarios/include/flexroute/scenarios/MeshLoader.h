#ifndef FLEXROUTE_SCENARIOS_MESHLOADER_H
#define FLEXROUTE_SCENARIOS_MESHLOADER_H

#include <string>

#include "flexroute/scenarios/Scenario.h"
#include "flexroute/scenarios/TriangleMesh.h"

namespace flexroute
{
    /** \brief Largest coordinate magnitude [mm] of a placed mesh vertex: the scenario reader's limit
        for every length and coordinate (docs/scenario.md), applied after scale, rotation and translation. */
    inline constexpr double kMaxMeshCoordinate = 1e9;

    /** \brief Reads triangle surfaces from STL (ASCII and binary), OBJ, PLY, OFF, glTF/GLB and the
        other formats assimp knows.

        A binary STL is read directly (one pass over the file, no vertex welding), which is several
        times faster than assimp's importer for the million-triangle scenes of an engine bay. OFF
        and PLY files are read directly too: assimp 5.2's importers for them read past their
        buffers, hang, abort or exhaust memory on malformed files (found by fuzzing). Every other
        file goes through assimp without post-processing: polygons become fans
        here, points and lines are ignored, and the node hierarchy's transforms are applied (glTF
        scenes place their meshes by nodes). Duplicate vertices are kept (harmless); zero-area
        triangles (|(b-a)×(c-a)| <= 1e-12 · longest edge², which includes repeated corners) are dropped. */
    class MeshLoader
    {
    public:
        /** \brief The triangles of \e path in the file's own coordinates.
            \throws ScenarioError with key path \e keyPath + ".file" (and no file name: the caller
            adds the scenario's) when the file is missing, unreadable, malformed, not understood by assimp, or
            holds no triangle of non-zero area. */
        static TriangleMesh readFile(const std::string &path, const std::string &keyPath);

        /** \brief readFile() of \e spec.file, placed by scale, then rotation, then translation.
            A relative file name that does not exist as given is looked up next to
            \e scenarioFile (when that is not empty).
            \throws ScenarioError as readFile(), for a scale that is not finite and > 0, and (key path
            \e keyPath) for a placed vertex beyond kMaxMeshCoordinate. */
        static TriangleMesh load(const MeshSpec &spec, const std::string &keyPath, const std::string &scenarioFile = "");

        /** \brief True when \e path holds a binary STL (its size is 84 + 50 · the count in its header). */
        static bool isBinaryStl(const std::string &path);

    private:
        static TriangleMesh readBinaryStl(const std::string &path, const std::string &keyPath);
        static TriangleMesh readWithAssimp(const std::string &path, const std::string &keyPath);
        static void dropDegenerateTriangles(TriangleMesh &mesh);
    };
}  // namespace flexroute

#endif
