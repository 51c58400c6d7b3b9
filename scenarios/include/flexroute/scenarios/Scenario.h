#ifndef FLEXROUTE_SCENARIOS_SCENARIO_H
#define FLEXROUTE_SCENARIOS_SCENARIO_H

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "flexroute/geometry/ManufacturingRules.h"
#include "flexroute/geometry/Pose.h"

namespace flexroute
{
    /** \brief An axis-aligned box [mm]. */
    struct Bounds
    {
        Eigen::Vector3d min{Eigen::Vector3d::Zero()};
        Eigen::Vector3d max{Eigen::Vector3d::Zero()};
        bool contains(const Eigen::Vector3d &p) const
        {
            return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
        }
    };

    /** \brief `box:` — a rotated box; \e rotation maps box-local axes to world axes. */
    struct BoxSpec
    {
        Eigen::Vector3d center{Eigen::Vector3d::Zero()};
        Eigen::Vector3d size{Eigen::Vector3d::Ones()};
        Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};
    };

    /** \brief `sphere:` */
    struct SphereSpec
    {
        Eigen::Vector3d center{Eigen::Vector3d::Zero()};
        double radius{1.0};
    };

    /** \brief `cylinder:` — solid, flat caps, centred on \e center; \e axis is unit length. */
    struct CylinderSpec
    {
        Eigen::Vector3d center{Eigen::Vector3d::Zero()};
        Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
        double radius{1.0};
        double length{1.0};
    };

    /** \brief `torus:` — solid ring, major radius R > minor radius r; \e axis is unit length. */
    struct TorusSpec
    {
        Eigen::Vector3d center{Eigen::Vector3d::Zero()};
        Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
        double majorRadius{2.0};
        double minorRadius{1.0};
    };

    /** \brief `mesh:` — a triangle surface from a file, placed by scale, then rotation, then
        translation. \e file is resolved against the scenario file's folder. */
    struct MeshSpec
    {
        std::string file;         ///< the path to open: readScenario stores it resolved and absolute
        std::string fileAsWritten; ///< `file:` exactly as written in the scenario (for messages)
        double scale{1.0};
        Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};
        Eigen::Vector3d translation{Eigen::Vector3d::Zero()};
    };

    /** \brief One obstacle of the scenario, with the key path it was read from (for messages). */
    struct ObstacleSpec
    {
        std::variant<BoxSpec, SphereSpec, CylinderSpec, TorusSpec, MeshSpec> shape;
        std::string keyPath;  ///< e.g. "obstacles[3].torus"
    };

    /** \brief `component.material`, converted to SI values as read (N·m², N, kg/m). */
    struct Material
    {
        double bendingStiffness{0.0};   ///< EI [N m²]
        double torsionalStiffness{0.0}; ///< GJ [N m²]; default EI / 1.3
        std::optional<double> axialStiffness;  ///< EA [N]; the rod chooses a default when absent
        std::optional<double> shearStiffness;  ///< GA [N]; the rod chooses a default when absent
        double massPerLength{0.0};      ///< [kg/m]
    };

    /** \brief `component:` — the flexible 1D component. */
    struct Component
    {
        double radius{1.0};             ///< [mm]
        double clearance{0.0};          ///< [mm], extra gap demanded except on the port legs
        double minBendRadius{1.0};      ///< r_min [mm]
        std::vector<double> bendRadii;  ///< allowed radii, ascending; defaults to {r_min}
        double minStraightLength{0.0};  ///< l_min [mm]
        std::optional<Material> material;
        bool preformed{true};

        /** \brief The manufacturing rules h_m of this component. */
        ManufacturingRules rules() const { return ManufacturingRules(minBendRadius, minStraightLength, bendRadii); }
    };

    /** \brief The five roadmap search strategies of §3.5. */
    enum class SearchStrategy
    {
        Dijkstra,
        BiDijkstra,
        AStarEuclid,
        AStarSweep,
        BiAStar
    };

    /** \brief `routing.weights` — w_L, w_φ, w_N of Eq. 12. */
    struct RoutingWeights
    {
        double length{1.0};
        double clearance{0.0};
        double segments{0.0};
    };

    /** \brief `routing:` with the project's defaults. */
    struct RoutingSettings
    {
        double gridSpacing{10.0};
        int directionResolution{2};
        SearchStrategy strategy{SearchStrategy::AStarSweep};
        bool sweep{true};
        RoutingWeights weights;
        double timeLimit{60.0};
    };

    enum class RefinementOptimizer
    {
        NelderMead,
        Ipopt
    };

    /** \brief `refinement:` with the project's defaults. */
    struct RefinementSettings
    {
        bool enabled{true};
        Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< [m/s²]
        RefinementOptimizer optimizer{RefinementOptimizer::NelderMead};
        int elements{100};
        int feedbackIterations{10};
        double epsilon{0.1};
    };

    /** \brief A routing problem as read from a `flexroute-scenario/1` file (see docs/scenario.md). */
    struct Scenario
    {
        std::string name;
        std::string description;
        std::string sourceFile;   ///< the file it was read from ("" when built in code)
        std::optional<Bounds> bounds;  ///< absent: the World computes the documented default
        std::vector<ObstacleSpec> obstacles;
        Component component;
        Pose start;
        Pose goal;
        RoutingSettings routing;
        std::optional<RefinementSettings> refinement;  ///< present when the block is present
    };

    /** \brief Parses a strategy name (dijkstra | bidijkstra | astar-euclid | astar-sweep | bi-astar). */
    std::optional<SearchStrategy> parseSearchStrategy(const std::string &name);
    /** \brief The file-format name of a strategy. */
    const char *toString(SearchStrategy strategy);
}  // namespace flexroute

#endif
