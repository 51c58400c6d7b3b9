#ifndef FLEXROUTE_SCENARIOS_OBSTACLE_H
#define FLEXROUTE_SCENARIOS_OBSTACLE_H

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flexroute/scenarios/DistanceResult.h"

namespace flexroute
{
    /** \brief One obstacle of the world: a solid primitive (exact signed distance, negative inside)
        or a triangle surface (unsigned distance).

        Every query is const and thread safe. Distances are in the scenario's unit (mm). */
    class Obstacle
    {
    public:
        virtual ~Obstacle() = default;

        /** \brief Distance from \e p to the obstacle's surface: signed (negative inside) for solids,
            unsigned for surfaces. 1-Lipschitz in p. */
        virtual double signedDistance(const Eigen::Vector3d &p) const = 0;

        /** \brief signedDistance(p), the closest surface point and the outward unit normal there
            (DistanceResult::obstacle is left at -1; the World fills it in). */
        virtual DistanceResult closest(const Eigen::Vector3d &p) const = 0;

        /** \brief An axis-aligned box containing the obstacle. */
        virtual Eigen::AlignedBox3d boundingBox() const = 0;

        /** \brief True for solid primitives (signed distance), false for triangle surfaces. */
        virtual bool isSolid() const = 0;

        /** \brief The key path the obstacle was read from, e.g. "obstacles[3].torus". */
        const std::string &keyPath() const { return keyPath_; }

    protected:
        explicit Obstacle(std::string keyPath) : keyPath_(std::move(keyPath)) {}

    private:
        std::string keyPath_;
    };

    /** \brief Distance from \e p to the box \e box (0 inside): a lower bound of the distance to
        anything contained in the box. */
    inline double distanceToBox(const Eigen::AlignedBox3d &box, const Eigen::Vector3d &p)
    {
        const Eigen::Vector3d gap = (box.min() - p).cwiseMax(p - box.max()).cwiseMax(0.0);
        return gap.norm();
    }
}  // namespace flexroute

#endif
