#ifndef FLEXROUTE_SCENARIOS_DISTANCERESULT_H
#define FLEXROUTE_SCENARIOS_DISTANCERESULT_H

#include <Eigen/Core>

namespace flexroute
{
    /** \brief The answer of a closest-point query against an obstacle or the whole world.

        \e distance is signed for solid primitives (negative inside) and unsigned for meshes (a mesh
        is a surface). \e point is the closest surface point, \e normal the unit normal there pointing
        away from the obstacle (the direction that pushes a rod out of contact), \e obstacle the index
        of the obstacle in Scenario::obstacles (-1 when the world has no obstacle; distance is then
        +inf). */
    struct DistanceResult
    {
        double distance{0.0};
        Eigen::Vector3d point{Eigen::Vector3d::Zero()};
        Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
        int obstacle{-1};
    };
}  // namespace flexroute

#endif
