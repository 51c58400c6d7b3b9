// flexroute route SCENARIO -o DIR: nominal routing (and, with the loop, refinement), writing DIR/route.json.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <optional>
#include <thread>

#include "Commands.h"
#include "Options.h"
#include "OutputDirectory.h"
#include "Progress.h"
#include "RoutingChecks.h"
#include "flexroute/common/Errors.h"
#include "flexroute/loop/FeedbackLoop.h"
#include "flexroute/outputs/ClearanceProfiles.h"
#include "flexroute/outputs/ReportWriter.h"
#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/result/RouteJsonWriter.h"
#include "flexroute/result/RouteResultBuilder.h"
#include "flexroute/scenarios/ScenarioError.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/scenarios/World.h"

namespace flexroute::cli
{
    namespace po = boost::program_options;

    namespace
    {
        std::atomic<bool> interrupted{false};

        /** Largest --threads accepted, and the cap of the default (hardware concurrency). */
        constexpr int kMaxThreads = 256;
        constexpr int kDefaultThreadCap = 8;
        /** Default of --refine-time-limit [s] (docs/refinement.md, "Limits"). */
        constexpr double kDefaultRefineTimeLimit = 120.0;

        int defaultThreads()
        {
            const unsigned hardware = std::thread::hardware_concurrency();
            return std::clamp(static_cast<int>(hardware), 1, kDefaultThreadCap);
        }

        /** What the command itself needs besides the scenario: threads and the refinement time limit. */
        struct RunLimits
        {
            int threads{1};
            double refineTimeLimit{kDefaultRefineTimeLimit};
        };

        extern "C" void onInterrupt(int)
        {
            interrupted.store(true);
        }

        po::options_description routeOptions()
        {
            po::options_description options("options");
            options.add_options()                                                                  //
                ("scenario", po::value<std::string>()->required(), "scenario file (YAML or JSON)")  //
                ("output,o", po::value<std::string>()->required(), "output directory DIR")        //
                ("nominal-only", po::bool_switch(), "skip refinement even if the scenario asks for it")  //
                ("grid-spacing", po::value<double>(), "override routing.grid_spacing [mm]")      //
                ("direction-resolution", po::value<int>(), "override routing.direction_resolution (N_D)")  //
                ("strategy", po::value<std::string>(),
                 "override routing.strategy: dijkstra | bidijkstra | astar-euclid | astar-sweep | bi-astar")  //
                ("sweep", po::value<bool>(), "override routing.sweep (true/false)")             //
                ("weight-length", po::value<double>(), "override routing.weights.length (w_L)")  //
                ("weight-clearance", po::value<double>(), "override routing.weights.clearance (w_phi)")  //
                ("weight-segments", po::value<double>(), "override routing.weights.segments (w_N)")  //
                ("time-limit", po::value<double>(), "override routing.time_limit [s]")          //
                ("polish", po::value<bool>(), "override routing.polish (true/false): polish the grid route")  //
                ("refine-time-limit", po::value<double>()->default_value(kDefaultRefineTimeLimit),
                 "wall-time limit of all refinement [s], > 0 (inf: none); when it runs out the best "
                 "refined configuration so far is reported")  //
                ("threads", po::value<int>()->default_value(defaultThreads()),
                 "worker threads of world preparation and the R3 sweep, 1..256 (default: hardware "
                 "concurrency, at most 8); results do not depend on it")  //
                ("quiet,q", po::bool_switch(), "no progress on stderr");
            return options;
        }

        /** The --threads and --refine-time-limit values. \throws ScenarioError naming the option. */
        RunLimits readLimits(const po::variables_map &variables)
        {
            RunLimits limits;
            limits.threads = variables["threads"].as<int>();
            if (limits.threads < 1 || limits.threads > kMaxThreads)
                throw ScenarioError("command line", "--threads",
                                    "must be in [1, " + std::to_string(kMaxThreads) + "], got " +
                                        std::to_string(limits.threads));
            limits.refineTimeLimit = variables["refine-time-limit"].as<double>();
            if (!(limits.refineTimeLimit > 0.0))
                throw ScenarioError("command line", "--refine-time-limit",
                                    "must be > 0 seconds, got " + formatNumber(limits.refineTimeLimit));
            return limits;
        }

        /** Applies the command-line overrides (option = overrideOption(key)); they take precedence over
            the file. */
        void applyOverrides(const po::variables_map &variables, Scenario &scenario)
        {
            RoutingSettings &routing = scenario.routing;
            const std::string source = "command line";
            if (variables.count("grid-spacing"))
                routing.gridSpacing = variables["grid-spacing"].as<double>();
            if (variables.count("direction-resolution"))
                routing.directionResolution = variables["direction-resolution"].as<int>();
            if (variables.count("strategy"))
            {
                const std::string name = variables["strategy"].as<std::string>();
                const auto strategy = parseSearchStrategy(name);
                if (!strategy)
                    throw ScenarioError(source, "--strategy", "unknown strategy '" + name + "'");
                routing.strategy = *strategy;
            }
            if (variables.count("sweep"))
                routing.sweep = variables["sweep"].as<bool>();
            if (variables.count("weight-length"))
                routing.weights.length = variables["weight-length"].as<double>();
            if (variables.count("weight-clearance"))
                routing.weights.clearance = variables["weight-clearance"].as<double>();
            if (variables.count("weight-segments"))
                routing.weights.segments = variables["weight-segments"].as<double>();
            if (variables.count("time-limit"))
                routing.timeLimit = variables["time-limit"].as<double>();
            if (variables.count("polish"))
                routing.polish = variables["polish"].as<bool>();
        }

        /** What a route command produced: the router's answer and, when the loop ran, its result. */
        struct RoutingOutcome
        {
            RouterResult router;
            std::optional<RoutingLoopResult> loop;
        };

        RoutingOutcome routeNominal(const Scenario &scenario, const std::shared_ptr<const World> &world,
                                    const RunLimits &limits, const Progress &progress)
        {
            RoutingSettings settings = scenario.routing;
            settings.threads = limits.threads;
            NominalRouter router(makeWorldEnvironment(world, scenario.component), RouteRequest::fromScenario(scenario),
                                 settings);
            std::string lastPhase;
            RoutingOutcome outcome;
            outcome.router = router.solve(&interrupted, [&](const RouterProgress &update) {
                if (update.phase != lastPhase)
                    progress.stage(update.phase);
                lastPhase = update.phase;
            });
            return outcome;
        }

        RoutingOutcome routeWithLoop(const Scenario &scenario, const World &world, const RunLimits &limits,
                                     const Progress &progress)
        {
            std::string lastPhase;
            int lastIteration = -1;
            LoopOptions options;
            options.threads = limits.threads;
            options.refineTimeLimit = limits.refineTimeLimit;
            RoutingLoopResult loop =
                runRoutingLoop(scenario, world, options, &interrupted, [&](const LoopProgress &update) {
                    if (update.phase == lastPhase && update.iteration == lastIteration)
                        return;
                    lastPhase = update.phase;
                    lastIteration = update.iteration;
                    char detail[160];
                    std::snprintf(detail, sizeof detail, "iteration %d, w_L %.2f, w_phi %.2f, w_r %.2f",
                                  update.iteration, update.weights.length, update.weights.clearance,
                                  update.weights.bend);
                    progress.stage(update.phase, detail);
                });
            RoutingOutcome outcome;
            outcome.router = loop.router;
            outcome.loop = std::move(loop);
            return outcome;
        }

        /** The scenario asks for refinement, the route was found, but no refined shape is reported
            (the message says why: out of time, no finite equilibrium, over the memory cap). */
        bool refinementRequestedButAbsent(const Scenario &scenario, const RoutingOutcome &outcome)
        {
            return outcome.loop && outcome.router.solved() && !outcome.loop->refined && scenario.refinement &&
                   scenario.refinement->enabled;
        }

        std::string summaryLine(const Scenario &scenario, const RoutingOutcome &outcome)
        {
            const RouterResult &result = outcome.router;
            char line[320];
            if (!result.solved())
            {
                std::snprintf(line, sizeof line, "%s: %s: %s", scenario.name.c_str(), toString(result.status),
                              result.message.c_str());
                return line;
            }
            int used = std::snprintf(line, sizeof line, "%s: solved, length %.3f mm, %d bends, cost %.4f",
                                     scenario.name.c_str(), result.route.length(), result.route.bendCount(),
                                     result.cost);
            if (outcome.loop && outcome.loop->refined && used > 0 && used < static_cast<int>(sizeof line))
                std::snprintf(line + used, sizeof line - static_cast<std::size_t>(used),
                              "; refined (%s): %s, min clearance %.3f mm, %d feedback iterations",
                              outcome.loop->optimizer.c_str(), outcome.loop->after.feasible ? "feasible" : "NOT feasible",
                              outcome.loop->after.minClearance, outcome.loop->feedbackIterations);
            used = static_cast<int>(std::strlen(line));
            if (outcome.loop && outcome.loop->status == LoopStatus::TimeLimit && used < static_cast<int>(sizeof line))
                std::snprintf(line + used, sizeof line - static_cast<std::size_t>(used),
                              "; refinement stopped by --refine-time-limit");
            return line;
        }
    }  // namespace

    int runRoute(const std::vector<std::string> &args)
    {
        po::positional_options_description positional;
        positional.add("scenario", 1);
        int status = 0;
        const auto variables = parseOptions("route", "SCENARIO -o DIR", routeOptions(), positional, args, status);
        if (!variables)
            return status;
        Progress progress((*variables)["quiet"].as<bool>());
        std::signal(SIGINT, onInterrupt);
        std::signal(SIGTERM, onInterrupt);

        Scenario scenario;
        std::shared_ptr<const World> world;
        RunLimits limits;
        std::optional<OutputDirectory> directory;
        try
        {
            limits = readLimits(*variables);
            directory.emplace((*variables)["output"].as<std::string>());
            const std::string path = (*variables)["scenario"].as<std::string>();
            progress.stage("reading", path);
            scenario = readScenario(path);
            applyOverrides(*variables, scenario);
            checkRoutingSettings(&*variables, scenario);
            WorldOptions worldOptions;
            worldOptions.threads = limits.threads;
            world = World::build(
                scenario, worldOptions, [&](const std::string &stage, double done) { progress.fraction(stage, done); },
                StopToken(&interrupted));
            checkRoutingGrid(&*variables, scenario, *world);
        }
        catch (const Cancelled &)
        {
            std::fprintf(stderr, "flexroute route: interrupted; nothing written\n");
            return 130;
        }
        catch (const InvalidArgument &error)
        {
            std::fprintf(stderr, "flexroute route: %s\n", error.what());
            return kInvalidInput;
        }
        const double prepareWorld = progress.elapsed();
        progress.stage("world ready", std::to_string(world->triangleCount()) + " triangles, " +
                                          std::to_string(world->obstacleCount()) + " obstacles");

        RoutingOutcome outcome;
        try
        {
            outcome = (*variables)["nominal-only"].as<bool>() ? routeNominal(scenario, world, limits, progress)
                                                              : routeWithLoop(scenario, *world, limits, progress);
        }
        catch (const InvalidArgument &error)
        {
            // Settings that only the roadmap can judge (a grid too large to index, say) arrive here.
            std::fprintf(stderr, "flexroute route: %s: routing: %s\n", scenario.sourceFile.c_str(), error.what());
            return kInvalidInput;
        }
        if (outcome.router.status == RouterStatus::Cancelled || interrupted.load())
        {
            std::fprintf(stderr, "flexroute route: interrupted; nothing written\n");
            return 130;
        }
        const RoutingLoopResult *loop = outcome.loop ? &*outcome.loop : nullptr;
        const RouteResult result =
            buildRouteResult(scenario, *world, outcome.router, loop, RunTimes{prepareWorld, progress.elapsed()});

        directory->add("route.json", writeRouteJson(result));
        if (result.solved())
        {
            progress.stage("writing", "bend table, meshes, plots, viewer, report");
            for (auto &[name, contents] : engineerOutputs(scenario, *world, result))
                directory->add(name, std::move(contents));
        }
        if (outcome.loop && outcome.loop->refined)
        {
            directory->add("clearance-profiles.csv", clearanceProfilesCsv(*outcome.loop));
            directory->add("feedback-profiles.csv", feedbackProfilesCsv(*outcome.loop));
        }
        try
        {
            directory->commit();
        }
        catch (const ScenarioError &error)
        {
            std::fprintf(stderr, "flexroute route: %s\n", error.what());
            return kInvalidInput;
        }
        if (refinementRequestedButAbsent(scenario, outcome))
            std::fprintf(stderr, "flexroute route: note: %s\n", result.message.c_str());
        std::printf("%s -> %s/route.json\n", summaryLine(scenario, outcome).c_str(), directory->path().c_str());
        return result.solved() ? kSolved : kNoRoute;
    }
}  // namespace flexroute::cli
