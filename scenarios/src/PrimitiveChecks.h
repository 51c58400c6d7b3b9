#ifndef FLEXROUTE_SCENARIOS_SRC_PRIMITIVECHECKS_H
#define FLEXROUTE_SCENARIOS_SRC_PRIMITIVECHECKS_H

// Internal helpers shared by the primitive obstacles (not installed).

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "flexroute/scenarios/ScenarioError.h"

namespace flexroute::detail
{
    inline void requirePositive(double value, const std::string &keyPath, const char *key)
    {
        if (!std::isfinite(value) || value <= 0.0)
            throw ScenarioError("", keyPath + "." + key, "must be a finite number > 0, got " + formatNumber(value));
    }

    inline void requireFiniteVector(const Eigen::Vector3d &v, const std::string &keyPath, const char *key)
    {
        if (!v.allFinite())
            throw ScenarioError("", keyPath + "." + key, "must have finite coordinates");
    }

    inline Eigen::Vector3d requireUnitAxis(const Eigen::Vector3d &v, const std::string &keyPath, const char *key)
    {
        requireFiniteVector(v, keyPath, key);
        const double n = v.norm();
        if (n <= 1e-12)
            throw ScenarioError("", keyPath + "." + key, "must not be the zero vector");
        return v / n;
    }

    /** A unit vector orthogonal to the unit vector \e a (deterministic). */
    inline Eigen::Vector3d anyPerpendicular(const Eigen::Vector3d &a)
    {
        const Eigen::Vector3d helper = std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        return a.cross(helper).normalized();
    }
}  // namespace flexroute::detail

#endif
