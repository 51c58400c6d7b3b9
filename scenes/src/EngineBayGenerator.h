#ifndef FLEXROUTE_SCENES_ENGINEBAYGENERATOR_H
#define FLEXROUTE_SCENES_ENGINEBAYGENERATOR_H

#include "flexroute/scenes/AxisAlignedBox.h"
#include "flexroute/scenes/EngineBay.h"
#include "flexroute/scenes/MeshBuilder.h"
#include "flexroute/scenes/SeededRandom.h"
#include "flexroute/scenes/TriangleSoup.h"

#include <Eigen/Core>

#include <vector>

namespace flexroute::scenes
{
    /** \brief Tessellation counts of one detail level. */
    struct EngineBayTessellation
    {
        int largeSegments;   ///< around pulleys, compressor, strut towers, fan shroud
        int smallSegments;   ///< around bosses, washers, coil packs, terminals
        int hoseSides;       ///< around existing hoses
        int ductSides;       ///< around manifold runners, plenum, ducts
        double tubeStep;     ///< [mm] between rings along hoses and ducts
        double cellSize;     ///< [mm] largest cell of box faces and panels
        double finPitch;     ///< [mm] radiator fin pitch (the condenser's is 1.5 times coarser)
        int bladeCells;      ///< fan blade cells along the span (a quarter of that along the chord)

        /** \brief The counts of \e detail. */
        static EngineBayTessellation of(SceneDetail detail);
    };

    /** \brief Builds the engine bay's triangles part by part (see generateEngineBay()). The big parts
        follow engine_bay_layout; the seed only places the clutter and jitters a few details. Clutter
        is placed with a fixed check step, independent of the detail, so both details share it. */
    class EngineBayGenerator
    {
    public:
        /** \brief Prepares to build the bay of \e options. */
        explicit EngineBayGenerator(const EngineBayOptions &options);

        /** \brief Builds every part and returns the soup (call once). */
        TriangleSoup build();

        /** \brief Hoses placed by build() (the fixed ones and the seeded ones that found a clear path). */
        int hoseCount() const;

        /** \brief Bolts placed by build(), including those holding brackets. */
        int boltCount() const
        {
            return bolts_;
        }

        /** \brief Brackets placed by build(). */
        int bracketCount() const
        {
            return brackets_;
        }

    private:
        /** A rectangle on a part's surface where clutter may attach: centre, half-extent vectors, normal. */
        struct MountPatch
        {
            Eigen::Vector3d center, halfU, halfV, normal;
        };

        void addFirewall();
        void addFrame();
        void addEngineBlock();
        void addCylinderHead();
        void addFrontDrive();
        void addCompressor();
        void addIntake();
        void addExhaust();
        void addRadiator();
        void addCondenser();
        void addFan();
        void addAncillaries();
        void addFixedHoses();
        void addRandomHoses();
        void addBrackets();
        void addBolts();

        void pulley(const Eigen::Vector3d &base, double radius, double width, int grooves);
        void hose(const std::vector<Eigen::Vector3d> &controlPoints, double radius, int sides);
        void bolt(const Eigen::Vector3d &seat, const Eigen::Vector3d &normal, double headRadius);
        bool tryRandomHose();
        Eigen::Vector3d pointOn(const MountPatch &patch);
        bool clearOfCorridor(const Eigen::Vector3d &point, double extent) const;
        bool insideBounds(const Eigen::Vector3d &point, double extent) const;
        bool insideSolid(const Eigen::Vector3d &point, double radius) const;

        EngineBayTessellation tessellation_;
        SeededRandom random_;
        TriangleSoup soup_;
        MeshBuilder builder_;
        std::vector<std::vector<Eigen::Vector3d>> corridorPaths_;  // each: start port ... goal port
        std::vector<AxisAlignedBox> solids_;         // coarse boxes of the big parts, for clutter placement
        std::vector<MountPatch> hosePatches_;
        std::vector<MountPatch> clutterPatches_;
        int randomHoses_{0};
        int bolts_{0};
        int brackets_{0};
    };
}  // namespace flexroute::scenes

#endif
