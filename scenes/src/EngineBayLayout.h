#ifndef FLEXROUTE_SCENES_ENGINEBAYLAYOUT_H
#define FLEXROUTE_SCENES_ENGINEBAYLAYOUT_H

#include "flexroute/scenes/AxisAlignedBox.h"
#include "flexroute/scenes/EngineBay.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace flexroute::scenes
{
    /** \brief The fixed design of the engine bay, in millimetres: x points forward (firewall at x = 0,
        radiator near x = 850), y to the left, z up. The ports, the corridors between them and the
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
        /** \brief Centre-line clearance demanded along each guaranteed corridor: the hose radius plus 2 mm
            (the corridors past the coolant pipe are tight by design). */
        inline constexpr double corridorClearance = hoseRadius + 2.0;
        /** \brief Clutter (hoses, brackets, bolts) keeps at least this far from the corridors, plus its size. */
        inline constexpr double clutterKeepOut = 45.0;

        /** \brief The compressor: axis x, centre-line at y = -290, z = 300, body from x = 560 to 722. */
        inline const Eigen::Vector3d compressorAxisPoint{560.0, -290.0, 300.0};
        /** \brief The discharge boss on top of the compressor, 30 mm inboard of its axis (x, y). */
        inline const Eigen::Vector2d dischargeBossAxis{660.0, -260.0};
        /** \brief Top of the discharge boss. */
        inline constexpr double dischargeBossTop = 375.0;
        /** \brief How far each port stands off the end of its boss. */
        inline constexpr double portStandoff = 18.0;

        /** \brief The start port: above the discharge boss, pointing up. */
        inline ScenePort startPort()
        {
            return {{dischargeBossAxis.x(), dischargeBossAxis.y(), dischargeBossTop + portStandoff}, {0.0, 0.0, 1.0}};
        }

        /** \brief The condenser inlet fitting points rearwards and 26.6 degrees inboard, so the hose
            arrives heading (2, -1, 0) / sqrt 5; its ray passes above the discharge boss. */
        inline Eigen::Vector3d goalDirection()
        {
            return Eigen::Vector3d(2.0, -1.0, 0.0).normalized();
        }

        /** \brief The goal port, high on the right header tank of the condenser. */
        inline ScenePort goalPort()
        {
            return {{850.0, -355.0, 560.0}, goalDirection()};
        }

        /** \brief The end of the condenser inlet boss (the goal port stands off it). */
        inline Eigen::Vector3d condenserBossEnd()
        {
            return goalPort().position + portStandoff * goalDirection();
        }

        /** \brief The steel coolant pipe that crosses the plane of the two port rays between them: the
            one-bend route passes above it, the short two-bend route below it, both within a few mm. */
        struct CoolantPipe
        {
            Eigen::Vector3d center;  ///< where the pipe crosses the plane of the port rays
            Eigen::Vector3d axis;    ///< unit, normal to that plane
            double radius;           ///< [mm]
            double halfLength;       ///< [mm]
        };

        /** \brief The coolant pipe's placement. */
        inline CoolantPipe coolantPipe()
        {
            return {{692.8, -276.4, 523.3}, Eigen::Vector3d(1.0, 2.0, 0.0).normalized(), 15.0, 110.0};
        }

        /** \brief The centre-line through \e corners with every interior corner replaced by an arc of
            \e radius (C1, like the router's construction segments), sampled at most \e step apart.
            The caller keeps every leg long enough for its tangent lengths. */
        inline std::vector<Eigen::Vector3d> filletedCenterLine(const std::vector<Eigen::Vector3d> &corners,
                                                               double radius, double step)
        {
            std::vector<Eigen::Vector3d> points{corners.front()};
            const auto line = [&](const Eigen::Vector3d &to) {
                const Eigen::Vector3d from = points.back();
                const int n = std::max(1, static_cast<int>(std::ceil((to - from).norm() / step)));
                for (int k = 1; k <= n; ++k)
                    points.push_back(from + (to - from) * (double(k) / n));
            };
            for (std::size_t i = 1; i + 1 < corners.size(); ++i)
            {
                const Eigen::Vector3d in = (corners[i] - corners[i - 1]).normalized();
                const Eigen::Vector3d out = (corners[i + 1] - corners[i]).normalized();
                const double angle = std::acos(std::clamp(in.dot(out), -1.0, 1.0));
                const double tangent = radius * std::tan(0.5 * angle);
                line(corners[i] - tangent * in);
                const Eigen::Vector3d toCentre = (out - in.dot(out) * in).normalized();
                const Eigen::Vector3d centre = points.back() + radius * toCentre;
                const Eigen::Vector3d arm = points.back() - centre;
                const int n = std::max(1, static_cast<int>(std::ceil(radius * angle / step)));
                for (int k = 1; k <= n; ++k)
                {
                    const double a = angle * k / n;
                    points.push_back(centre + std::cos(a) * arm + std::sin(a) * radius * in);
                }
            }
            line(corners.back());
            return points;
        }

        /** \brief A corridor the generator guarantees: a C1 centre-line from the start port to the goal
            port with bends of minBendRadius and straights of at least minStraightLength. */
        struct CorridorDesign
        {
            const char *name;                      ///< what the corridor is
            std::vector<Eigen::Vector3d> corners;  ///< start port, corners, goal port
            double requiredClearance;              ///< [mm] centre-line distance demanded beyond the port legs
        };

        /** \brief Centre-line distance demanded along the roomy corridor: 20 mm beyond the hose radius. */
        inline constexpr double roomyCorridorClearance = hoseRadius + 20.0;

        /** \brief The guaranteed corridors. Two tight ones in the plane of the port rays: above the
            coolant pipe with one bend where the rays meet, and below it cutting the corner with two
            45-degree bends (each passes the pipe within a few mm). One roomy one: back and outboard
            round the pipe's outer end, up past the inner fender and forward to the condenser. */
        inline std::vector<CorridorDesign> corridorDesigns()
        {
            const ScenePort start = startPort(), goal = goalPort();
            const Eigen::Vector3d meet(start.position.x(), start.position.y(), goal.position.z());
            const Eigen::Vector3d low(start.position.x(), start.position.y(), 448.0);
            const Eigen::Vector3d high = meet + 112.0 * goalDirection();
            const std::vector<Eigen::Vector3d> roomy{start.position,     {660, -260, 460}, {590, -330, 495},
                                                     {440, -480, 420},   {580, -480, 560}, {673.33, -433.33, 653.33},
                                                     {720, -340, 560},   {820, -340, 560}, goal.position};
            return {{"one bend, above the coolant pipe", {start.position, meet, goal.position}, corridorClearance},
                    {"two bends, below the coolant pipe", {start.position, low, high, goal.position}, corridorClearance},
                    {"roomy, round the outer end of the coolant pipe", roomy, roomyCorridorClearance}};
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
}  // namespace flexroute::scenes

#endif
