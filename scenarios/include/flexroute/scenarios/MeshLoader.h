#ifndef FLEXROUTE_SCENARIOS_MESHLOADER_H
#define FLEXROUTE_SCENARIOS_MESHLOADER_H

#include <cstddef>
#include <string>

#include "flexroute/meshes/MeshReader.h"
#include "flexroute/scenarios/ObstacleSpec.h"
#include "flexroute/scenarios/ScenarioError.h"

namespace flexroute
{
    /** \brief Largest coordinate magnitude [mm] of a placed mesh vertex: the scenario reader's limit
        for every length and coordinate (docs/scenario.md), applied after scale, rotation and translation. */
    inline constexpr double kMaxMeshCoordinate = 1e9;

    /** \brief A scenario's mesh obstacle as triangles in the scenario's frame: the file found beside
        the scenario, read by MeshReader, and placed. */
    class MeshLoader
    {
    public:
        /** \brief MeshReader::readFile() of \e spec.file, placed by scale, then rotation, then translation.
            A relative file name that does not exist as given is looked up next to
            \e scenarioFile (when that is not empty). Files the mesh references must lie in the
            scenario file's folder tree when the mesh file does, else in the mesh file's folder tree.
            \throws ScenarioError as MeshReader::readFile(), for a scale that is not finite and > 0, and (key path
            \e keyPath) for a placed vertex beyond kMaxMeshCoordinate. \e trianglesRead (if not null)
            receives the number of triangles the file held before zero-area ones were dropped (what
            MeshLimits counts). */
        static TriangleMesh load(const MeshSpec &spec, const std::string &keyPath, const std::string &scenarioFile = "",
                                 const MeshLimits &limits = {}, std::size_t *trianglesRead = nullptr);
    };
}  // namespace flexroute

#endif
