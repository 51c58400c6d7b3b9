// libFuzzer target: arbitrary bytes as scenario text. The reader must either return a Scenario or
// throw ScenarioError; any other exception, a crash, a sanitizer report, a hang or runaway memory
// is a finding. Mesh paths resolve against /nonexistent, so no file is ever opened.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "flexroute/scenarios/ScenarioError.h"
#include "flexroute/scenarios/ScenarioReader.h"

namespace
{
    /** A returned scenario must satisfy the invariants the reader documents. */
    void checkInvariants(const flexroute::Scenario &scenario)
    {
        const auto unit = [](const Eigen::Vector3d &v) { return std::abs(v.norm() - 1.0) < 1e-9; };
        if (!unit(scenario.start.direction) || !unit(scenario.goal.direction))
            std::abort();
        if (!(scenario.component.radius > 0.0) || !(scenario.component.minBendRadius > 0.0))
            std::abort();
        if (!(scenario.routing.gridSpacing > 0.0) || scenario.routing.directionResolution < 1)
            std::abort();
        for (double radius : scenario.component.bendRadii)
            if (!(radius >= scenario.component.minBendRadius))
                std::abort();
        if (scenario.bounds && (!scenario.bounds->contains(scenario.start.position) ||
                                !scenario.bounds->contains(scenario.goal.position)))
            std::abort();
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    try
    {
        checkInvariants(flexroute::parseScenario(text, "fuzz.yaml", "/nonexistent"));
    }
    catch (const flexroute::ScenarioError &)
    {
    }
    return 0;
}
