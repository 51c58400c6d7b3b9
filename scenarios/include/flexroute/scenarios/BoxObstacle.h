#ifndef FLEXROUTE_SCENARIOS_BOXOBSTACLE_H
#define FLEXROUTE_SCENARIOS_BOXOBSTACLE_H

#include "flexroute/scenarios/Obstacle.h"
#include "flexroute/scenarios/Scenario.h"

namespace flexroute
{
    /** \brief `box:` — a rotated solid box, with its exact signed distance (negative inside), closest
        surface point and outward normal. */
    class BoxObstacle : public Obstacle
    {
    public:
        /** \brief Builds the obstacle from its validated spec.
            \throws ScenarioError naming \e keyPath if a size or radius is not positive and finite or
            an axis/rotation is not finite or (for axes) zero. */
        BoxObstacle(const BoxSpec &spec, std::string keyPath);

        double signedDistance(const Eigen::Vector3d &p) const override;
        DistanceResult closest(const Eigen::Vector3d &p) const override;
        Eigen::AlignedBox3d boundingBox() const override;
        bool isSolid() const override { return true; }

        const BoxSpec &spec() const { return spec_; }

    private:
        BoxSpec spec_;
    };
}  // namespace flexroute

#endif
