#ifndef FLEXROUTE_SCENES_ENGINEBAY_H
#define FLEXROUTE_SCENES_ENGINEBAY_H

#include "flexroute/scenes/AxisAlignedBox.h"
#include "flexroute/scenes/SceneError.h"
#include "flexroute/scenes/TriangleSoup.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace flexroute::scenes
{
    /** \brief How finely the engine bay is tessellated. Full gives about 1.2 million triangles (the
        paper's scale); Small gives a few tens of thousands with the same layout, for tests. */
    enum class SceneDetail
    {
        Small,
        Full
    };

    /** \brief "small" or "full". */
    std::string toString(SceneDetail detail);

    /** \brief The detail named \e name ("small" or "full").
        \throws flexroute::InvalidArgument naming \e name otherwise. */
    SceneDetail parseSceneDetail(const std::string &name);

    /** \brief What to generate. */
    struct EngineBayOptions
    {
        /** \brief Seeds the clutter (hoses, brackets, bolts, small jitter); the big parts and the two
            ports are the same for every seed. */
        std::uint64_t seed{1};
        /** \brief The tessellation level. */
        SceneDetail detail{SceneDetail::Full};
    };

    /** \brief A port of the component: a position [mm] and the unit tangent of the component there
        (leaving the start port, arriving at the goal port), as in the scenario format. */
    struct ScenePort
    {
        /** \brief The centre of the component's cross-section at the port [mm]. */
        Eigen::Vector3d position;
        /** \brief The unit tangent of the component at the port. */
        Eigen::Vector3d direction;
    };

    /** \brief A free corridor between the ports that the generator guarantees: the sampled C1 centre-line
        of a route that obeys the hose's rules (bends of the min bend radius, straights of at least the min
        straight length), from the start port to the goal port. */
    struct SceneCorridor
    {
        /** \brief What the corridor is ("one bend, above the coolant pipe", ...). */
        std::string name;
        /** \brief The centre-line, sampled at most 2 mm apart, from the start port to the goal port. */
        std::vector<Eigen::Vector3d> centerLine;
        /** \brief The centre-line distance to the mesh demanded beyond the port legs [mm] (hose radius + 2). */
        double requiredClearance{0.0};
        /** \brief The measured centre-line distance to the nearest triangle beyond the port legs (the first
            and last portLegLength of arc length), capped at 50 mm. */
        double clearance{0.0};
    };

    /** \brief A generated engine bay: the mesh, its scenario text and what the generator verified. */
    struct EngineBayScene
    {
        /** \brief All triangles of the bay, in scenario coordinates [mm]. */
        TriangleSoup mesh;
        /** \brief The flexroute-scenario/1 YAML text; its mesh obstacle refers to engineBayStlName. */
        std::string scenarioYaml;
        /** \brief The AC compressor's discharge port (start). */
        ScenePort start;
        /** \brief The condenser's inlet port (goal). */
        ScenePort goal;
        /** \brief The number of existing hoses in the mesh (about twenty). */
        int hoseCount{0};
        /** \brief The number of bolts in the mesh. */
        int boltCount{0};
        /** \brief The number of brackets in the mesh. */
        int bracketCount{0};
        /** \brief The routing bounds written to the scenario; every triangle lies inside. */
        AxisAlignedBox bounds;
        /** \brief The AC hose radius [mm]. */
        double hoseRadius{0.0};
        /** \brief The clearance demanded of each port and its first straight leg [mm]:
            hoseRadius plus a margin. */
        double requiredPortClearance{0.0};
        /** \brief The length of the straight leg checked at each port [mm] (the min straight length). */
        double portLegLength{0.0};
        /** \brief The measured distance from the start port and its leg to the nearest triangle, capped
            at 100 mm. */
        double startClearance{0.0};
        /** \brief The measured distance from the goal port and its leg to the nearest triangle, capped
            at 100 mm. */
        double goalClearance{0.0};
        /** \brief The corridors the generator guarantees (see SceneCorridor), at least one. */
        std::vector<SceneCorridor> corridors;
    };

    /** \brief The file name of the mesh, as the scenario refers to it (beside the scenario file). */
    inline constexpr const char *engineBayStlName = "engine-bay.stl";
    /** \brief The file name of the scenario. */
    inline constexpr const char *engineBayScenarioName = "engine-bay.yaml";

    /** \brief Builds the engine bay of \e options: engine block with ribs and bores, intake and exhaust
        manifolds as swept tubes, a finned radiator and condenser with a fan, pulleys and the AC
        compressor as tessellated solids of revolution, frame rails, strut towers and the firewall,
        twenty existing hoses along smooth splines and a few hundred brackets and bolts. The same
        options give bit-identical output. Before returning it verifies by brute force over all
        triangles that both ports and their first straight legs keep requiredPortClearance, that every
        corridor keeps its requiredClearance and that the bounds enclose every triangle.
        \throws flexroute::scenes::SceneError if any of these checks fails (a generator bug). */
    EngineBayScene generateEngineBay(const EngineBayOptions &options);

    /** \brief The 80-byte STL header text for \e options (names the generator, seed and detail). */
    std::string engineBayStlHeader(const EngineBayOptions &options);

    /** \brief Writes \e scene as \e directory/engine-bay.stl and \e directory/engine-bay.yaml, creating
        \e directory if needed. Each file is written to a temporary name and renamed when complete.
        \throws flexroute::scenes::SceneError naming the path if a file cannot be written. */
    void writeEngineBay(const EngineBayScene &scene, const EngineBayOptions &options, const std::string &directory);
}  // namespace flexroute::scenes

#endif
