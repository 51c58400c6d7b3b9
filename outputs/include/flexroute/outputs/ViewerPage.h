#ifndef FLEXROUTE_OUTPUTS_VIEWERPAGE_H
#define FLEXROUTE_OUTPUTS_VIEWERPAGE_H

#include <cstddef>
#include <string>
#include <vector>

#include "flexroute/scenarios/Scenario.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/result/SampledConfiguration.h"

namespace flexroute
{
    /** \brief How viewerHtml() builds the page. */
    struct ViewerOptions
    {
        /** \brief three.js (UMD build) to inline; default: Debian libjs-three's three.min.js. */
        std::string threeJsPath;
        /** \brief OrbitControls (UMD build from three's examples/js) to inline; default: libjs-three's.
            When empty and not found, the page uses its own small orbit control. */
        std::string orbitControlsPath;
        /** \brief Largest number of scene triangles embedded; larger meshes are decimated by uniform
            vertex clustering (the budget is shared among meshes in proportion to their size). */
        std::size_t maxTriangles{300'000};
        /** \brief Vertices per ring of the component tube. */
        int tubeSides{16};
    };

    /** \brief The default path of three.min.js (found at configure time). */
    std::string defaultThreeJsPath();

    /** \brief viewer.html: a self-contained page (three.js inlined, the data embedded as base64
        Float32/Uint32 arrays; no network access at view time) showing the scene's obstacles
        (primitives as three.js geometries, meshes decimated to ViewerOptions::maxTriangles), each
        configuration as a tube coloured by clearance with a legend, the ports, and orbit controls.
        The page sets `data-status="ok"` on the element `#flexroute-status` (and document.title to
        "flexroute viewer: ok") after its first frame; script errors are listed in `#flexroute-errors`
        and set the status to "error".
        \throws InvalidArgument if three.js cannot be read (the message names the path and the Debian
        package libjs-three), a configuration has fewer than 2 samples, or maxTriangles < 100. */
    std::string viewerHtml(const Scenario &scenario, const World &world, const std::vector<SampledConfiguration> &configurations,
                           const ViewerOptions &options = {});

    /** \brief A decimated indexed triangle surface (exposed for testing). */
    struct DecimatedMesh
    {
        std::vector<float> positions;       ///< xyz triples
        std::vector<std::uint32_t> indices; ///< triangle index triples
        double cellSize{0.0};               ///< clustering cell [mm]; 0 = vertices only welded
    };

    /** \brief Uniform vertex clustering of the triangles \e corners (3 per triangle): vertices in one
        grid cell merge to their mean; degenerate triangles are dropped; the cell grows by 1.25× until
        at most \e maxTriangles remain. Deterministic. \throws InvalidArgument if maxTriangles is 0. */
    DecimatedMesh clusterTriangles(const std::vector<Eigen::Vector3d> &corners, std::size_t maxTriangles);
}  // namespace flexroute

#endif
