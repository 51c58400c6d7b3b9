// flexroute validate SCENARIO: the scenario checks alone (file rules, routing settings, meshes, ports
// against the world).
#include <atomic>
#include <csignal>
#include <cstdio>

#include "Commands.h"
#include "Options.h"
#include "Progress.h"
#include "RoutingChecks.h"
#include "flexroute/scenarios/ScenarioError.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/scenarios/World.h"

namespace flexroute::cli
{
    namespace po = boost::program_options;

    namespace
    {
        std::atomic<bool> validateInterrupted{false};

        extern "C" void onValidateInterrupt(int) { validateInterrupted.store(true); }
    }  // namespace

    int runValidate(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("scenario", po::value<std::string>()->required(), "scenario file (YAML or JSON)")(
            "quiet,q", po::bool_switch(), "no progress on stderr");
        po::positional_options_description positional;
        positional.add("scenario", 1);
        int status = 0;
        const auto variables = parseOptions("validate", "SCENARIO", options, positional, args, status);
        if (!variables)
            return status;

        Progress progress((*variables)["quiet"].as<bool>());
        std::signal(SIGINT, onValidateInterrupt);
        std::signal(SIGTERM, onValidateInterrupt);
        const std::string path = (*variables)["scenario"].as<std::string>();
        try
        {
            progress.stage("reading", path);
            const Scenario scenario = readScenario(path);
            checkRoutingSettings(nullptr, scenario);
            const auto world = World::build(
                scenario, WorldOptions{}, [&](const std::string &stage, double done) { progress.fraction(stage, done); },
                StopToken(&validateInterrupted));
            checkRoutingGrid(nullptr, scenario, *world);
            const Bounds &bounds = world->bounds();
            std::printf("%s: valid scenario '%s': %zu obstacles, %zu triangles, bounds [%g %g %g] .. [%g %g %g]\n",
                        path.c_str(), scenario.name.c_str(), scenario.obstacles.size(), world->triangleCount(),
                        bounds.min.x(), bounds.min.y(), bounds.min.z(), bounds.max.x(), bounds.max.y(),
                        bounds.max.z());
            return kSolved;
        }
        catch (const ScenarioError &error)
        {
            std::fprintf(stderr, "flexroute validate: %s\n", error.what());
            return kInvalidInput;
        }
        catch (const Cancelled &)
        {
            std::fprintf(stderr, "flexroute validate: interrupted\n");
            return 130;
        }
    }
}  // namespace flexroute::cli
