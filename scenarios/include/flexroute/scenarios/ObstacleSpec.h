#ifndef FLEXROUTE_SCENARIOS_OBSTACLESPEC_H
#define FLEXROUTE_SCENARIOS_OBSTACLESPEC_H

#include <string>
#include <variant>

#include <Eigen/Core>

namespace flexroute
{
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

    /** \brief One obstacle of the scenario (`obstacles[i]`), with the key path it was read from (for
        messages). */
    struct ObstacleSpec
    {
        std::variant<BoxSpec, SphereSpec, CylinderSpec, TorusSpec, MeshSpec> shape;
        std::string keyPath;  ///< e.g. "obstacles[3].torus"
    };
}  // namespace flexroute

#endif
