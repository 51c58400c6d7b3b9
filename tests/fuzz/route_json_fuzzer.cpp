// libFuzzer target: arbitrary bytes as a route.json, read and verified as `flexroute verify` does.
// readRouteJson must return a RouteResult or throw InvalidArgument; a returned result must verify
// against the fixed scenario (RouteFuzzScenario.h) without throwing, and write -> read -> write must
// be byte-identical for what it returned (when its format is the one the writer writes). Any other
// exception, a crash, a sanitizer report, a hang or runaway memory is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "flexroute/common/Errors.h"
#include "flexroute/result/RouteJsonReader.h"
#include "flexroute/result/RouteJsonWriter.h"
#include "flexroute/result/RouteVerifier.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/scenarios/World.h"

#include "RouteFuzzScenario.h"

namespace
{
    struct Fixture
    {
        flexroute::Scenario scenario = flexroute::parseScenario(flexroute::fuzz::routeFuzzScenarioText(), "fuzz.yaml", "");
        std::shared_ptr<const flexroute::World> world = flexroute::World::build(scenario);
    };

    const Fixture &fixture()
    {
        static const Fixture f;
        return f;
    }

    void checkRoundTrip(const flexroute::RouteResult &route)
    {
        std::string first;
        try
        {
            first = flexroute::writeRouteJson(route);
        }
        catch (const flexroute::InvalidArgument &)
        {
            return;  // a format or layout the writer does not write (documented refusal)
        }
        if (flexroute::writeRouteJson(flexroute::readRouteJson(first)) != first)
            std::abort();
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    flexroute::RouteResult route;
    try
    {
        route = flexroute::readRouteJson(text);
    }
    catch (const flexroute::InvalidArgument &)
    {
        return 0;
    }
    const flexroute::VerificationReport report = flexroute::verifyRoute(fixture().scenario, *fixture().world, route);
    if (report.text().empty())
        std::abort();
    checkRoundTrip(route);
    return 0;
}
