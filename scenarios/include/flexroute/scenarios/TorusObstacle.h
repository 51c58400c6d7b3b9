#ifndef FLEXROUTE_SCENARIOS_TORUSOBSTACLE_H
#define FLEXROUTE_SCENARIOS_TORUSOBSTACLE_H

#include "flexroute/scenarios/Obstacle.h"
#include "flexroute/scenarios/Scenario.h"

namespace flexroute
{
    /** \brief `torus:` — a solid torus (the ring of minor radius r about the major circle R), with its exact signed distance (negative inside), closest
        surface point and outward normal. */
    class TorusObstacle : public Obstacle
    {
    public:
        /** \brief Builds the obstacle from its validated spec.
            \throws ScenarioError naming \e keyPath if a size or radius is not positive and finite or
            an axis/rotation is not finite or (for axes) zero. */
        TorusObstacle(const TorusSpec &spec, std::string keyPath);

        double signedDistance(const Eigen::Vector3d &p) const override;
        DistanceResult closest(const Eigen::Vector3d &p) const override;
        Eigen::AlignedBox3d boundingBox() const override;
        bool isSolid() const override { return true; }

        const TorusSpec &spec() const { return spec_; }

    private:
        TorusSpec spec_;
    };
}  // namespace flexroute

#endif
