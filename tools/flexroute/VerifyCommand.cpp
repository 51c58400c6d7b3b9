// flexroute verify SCENARIO ROUTE.json: an independent check of a result (result/ RouteVerifier).
#include <cstdio>

#include "Commands.h"
#include "Options.h"
#include "Progress.h"
#include "flexroute/scenarios/ScenarioError.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/result/RouteJsonReader.h"
#include "flexroute/result/RouteVerifier.h"

namespace flexroute::cli
{
    namespace po = boost::program_options;

    int runVerify(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("scenario", po::value<std::string>()->required(), "scenario file the route was made for")(
            "route", po::value<std::string>()->required(), "route.json to check")(
            "quiet,q", po::bool_switch(), "no progress on stderr");
        po::positional_options_description positional;
        positional.add("scenario", 1).add("route", 1);
        int status = 0;
        const auto variables = parseOptions("verify", "SCENARIO ROUTE.json", options, positional, args, status);
        if (!variables)
            return status;
        Progress progress((*variables)["quiet"].as<bool>());
        const std::string routePath = (*variables)["route"].as<std::string>();
        try
        {
            const Scenario scenario = readScenario((*variables)["scenario"].as<std::string>());
            const auto world = World::build(scenario, WorldOptions{},
                                            [&](const std::string &stage, double done) { progress.fraction(stage, done); });
            const RouteResult route = readRouteFile(routePath);
            progress.stage("verifying", routePath);
            const VerificationReport report = verifyRoute(scenario, *world, route);
            std::fputs(report.text().c_str(), stdout);
            return report.ok() ? kSolved : kNoRoute;
        }
        catch (const InvalidArgument &error)
        {
            std::fprintf(stderr, "flexroute verify: %s\n", error.what());
            return kInvalidInput;
        }
    }
}  // namespace flexroute::cli
