#include "flexroute/planners/RouterSettings.h"

#include <cmath>

#include "flexroute/planners/RouterResult.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        void requirePositive(double value, const char *name)
        {
            if (!std::isfinite(value) || value <= 0.0)
                throw InvalidArgument(std::string("routing setting ") + name + " = " + formatNumber(value) +
                                      " must be finite and > 0");
        }

        void requireNonNegative(double value, const char *name)
        {
            if (!std::isfinite(value) || value < 0.0)
                throw InvalidArgument(std::string("routing setting ") + name + " = " + formatNumber(value) +
                                      " must be finite and >= 0");
        }
    }  // namespace

    RouterSettings RouterSettings::fromScenario(const Scenario &scenario)
    {
        RouterSettings settings;
        settings.gridSpacing = scenario.routing.gridSpacing;
        settings.directionResolution = scenario.routing.directionResolution;
        settings.strategy = scenario.routing.strategy;
        settings.sweep = scenario.routing.sweep;
        settings.weights = scenario.routing.weights;
        settings.timeLimit = scenario.routing.timeLimit;
        settings.tubeRadius = scenario.component.radius;
        settings.rules = scenario.component.rules();
        return settings;
    }

    void RouterSettings::validate() const
    {
        requirePositive(gridSpacing, "grid_spacing");
        if (directionResolution < 1 || directionResolution > 16)
            throw InvalidArgument("routing setting direction_resolution = " + std::to_string(directionResolution) +
                                  " must be in [1, 16]");
        requireNonNegative(weights.length, "weights.length");
        requireNonNegative(weights.clearance, "weights.clearance");
        requireNonNegative(weights.segments, "weights.segments");
        requirePositive(timeLimit, "time_limit");
        requirePositive(tubeRadius, "tube radius");
        requireNonNegative(exclusionStart, "exclusion start");
        requirePositive(exclusionStep, "exclusion step");
        requireNonNegative(portReach, "port reach");
        if (!std::isfinite(portAngle) || portAngle < 0.0 || portAngle > 3.14159265358979323846)
            throw InvalidArgument("routing setting port angle = " + formatNumber(portAngle) + " must be in [0, pi]");
        requireNonNegative(clearanceStep, "clearance step");
        if (memoryLimit == 0)
            throw InvalidArgument("routing setting memory limit must be > 0");
        if (threads < 1)
            throw InvalidArgument("routing setting threads = " + std::to_string(threads) + " must be >= 1");
    }

    const char *toString(RouterStatus status)
    {
        switch (status)
        {
            case RouterStatus::Solved:
                return "solved";
            case RouterStatus::NoRoute:
                return "no_route";
            case RouterStatus::TimeLimit:
                return "time_limit";
            case RouterStatus::MemoryLimit:
                return "memory_limit";
            case RouterStatus::Cancelled:
                return "cancelled";
        }
        return "unknown";
    }
}  // namespace flexroute
