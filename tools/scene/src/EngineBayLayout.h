#ifndef FLEXROUTE_SCENE_ENGINE_BAY_LAYOUT_H
#define FLEXROUTE_SCENE_ENGINE_BAY_LAYOUT_H

#include "flexroute/scene/AxisAlignedBox.h"
#include "flexroute/scene/EngineBay.h"

#include <Eigen/Core>

#include <vector>

namespace flexroute::scene
{
    /** \brief The fixed design of the engine bay, in millimetres: x points forward (firewall at x = 0,
        radiator near x = 850), y to the left, z up. The ports, the corridor between them and the
        bounds are the same for every seed and detail. */
    namespace engine_bay_layout
    {
        /** \brief The AC hose (an aluminium tube of 16 mm outer diameter). */
        inline constexpr double hoseRadius = 8.0;
        /** \brief Extra distance beyond the hose radius that ports and their legs must keep. */
        inline constexpr double portMargin = 4.0;
        /** \brief The min straight length of the hose, also the length of the checked port legs. */
        inline constexpr double minStraightLength = 30.0;
        /** \brief The min bend radius of the hose. */
        inline constexpr double minBendRadius = 60.0;
        /** \brief Clearance demanded along the free corridor between the port legs. */
        inline constexpr double corridorClearance = 30.0;
        /** \brief Clutter (hoses, brackets, bolts) keeps at least this far from the corridor, plus its size. */
        inline constexpr double clutterKeepOut = 45.0;

        /** \brief The compressor: axis x, centre-line at y = -290, z = 300, body from x = 560 to 722. */
        inline const Eigen::Vector3d compressorAxisPoint{560.0, -290.0, 300.0};
        /** \brief Top of the discharge boss on the compressor (x = 660). */
        inline constexpr double dischargeBossTop = 375.0;
        /** \brief Condenser inlet boss: ends at x = 872 on the left header tank, y = -356, z = 450. */
        inline constexpr double condenserBossEnd = 872.0;
        /** \brief How far each port stands off the end of its boss. */
        inline constexpr double portStandoff = 18.0;

        /** \brief The start port: above the discharge boss, pointing up. */
        inline ScenePort startPort()
        {
            return {{660.0, -290.0, dischargeBossTop + portStandoff}, {0.0, 0.0, 1.0}};
        }

        /** \brief The goal port: behind the condenser inlet boss; the hose arrives heading +x. */
        inline ScenePort goalPort()
        {
            return {{condenserBossEnd - portStandoff, -356.0, 450.0}, {1.0, 0.0, 0.0}};
        }

        /** \brief The free corridor from the end of the start leg to the start of the goal leg. */
        inline std::vector<Eigen::Vector3d> corridor()
        {
            const ScenePort start = startPort(), goal = goalPort();
            return {start.position + minStraightLength * start.direction, {660.0, -290.0, 480.0},
                    {790.0, -340.0, 480.0}, goal.position - minStraightLength * goal.direction};
        }

        /** \brief The routing bounds; every triangle lies inside. */
        inline AxisAlignedBox bounds()
        {
            AxisAlignedBox box;
            box.extend({-60.0, -540.0, 0.0});
            box.extend({1040.0, 540.0, 800.0});
            return box;
        }
    }  // namespace engine_bay_layout
}  // namespace flexroute::scene

#endif
