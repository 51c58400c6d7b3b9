// flexroute simulate SCENARIO [--route ROUTE.json] [--length-scale L] [--twist-start A] [--twist-goal B] -o DIR:
// the component's static equilibrium at a given design, on a given nominal route or the router's,
// written as DIR/route.json with `refined.status: simulated` (the simulation itself: loop/Simulation.h).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>

#include "Commands.h"
#include "Options.h"
#include "OutputDirectory.h"
#include "Progress.h"
#include "flexroute/common/Errors.h"
#include "flexroute/loop/Simulation.h"
#include "flexroute/outputs/ReportWriter.h"
#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/result/RouteJsonReader.h"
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
        std::atomic<bool> simulateInterrupted{false};

        extern "C" void onSimulateInterrupt(int) { simulateInterrupted.store(true); }

        po::options_description simulateOptions()
        {
            po::options_description options("options");
            options.add_options()                                                                  //
                ("scenario", po::value<std::string>()->required(), "scenario file (YAML or JSON)")  //
                ("output,o", po::value<std::string>()->required(), "output directory DIR")        //
                ("route", po::value<std::string>(),
                 "route.json of this scenario whose nominal route is simulated (default: route the scenario)")  //
                ("length-scale", po::value<double>()->default_value(1.0), "design: length scale lambda, in [0.5, 2]")  //
                ("twist-start", po::value<double>()->default_value(0.0), "design: twist at the start port [rad]")  //
                ("twist-goal", po::value<double>()->default_value(0.0), "design: twist at the goal port [rad]")  //
                ("quiet,q", po::bool_switch(), "no progress on stderr");
            return options;
        }

        /** The design of the command line. \throws ScenarioError naming the option. */
        SimulationDesign readDesign(const po::variables_map &variables)
        {
            SimulationDesign design{variables["length-scale"].as<double>(), variables["twist-start"].as<double>(),
                                    variables["twist-goal"].as<double>()};
            try
            {
                design.validate();
            }
            catch (const InvalidArgument &error)
            {
                const std::string what = error.what();
                const std::string option = what.rfind("length_scale", 0) == 0  ? "--length-scale"
                                           : what.rfind("twist_start", 0) == 0 ? "--twist-start"
                                                                               : "--twist-goal";
                throw ScenarioError("command line", option, what.substr(what.find(' ') + 1));
            }
            return design;
        }

        /** The nominal route to simulate and the weights it was made with. */
        struct Nominal
        {
            RouterResult router;
            LoopWeights weights;
        };

        LoopWeights scenarioWeights(const Scenario &scenario)
        {
            const RoutingWeights &w = scenario.routing.weights;
            return LoopWeights{w.length, w.clearance, w.segments, LoopOptions{}.bendWeight};
        }

        /** The nominal route of \e path, checked against \e scenario. \throws InvalidArgument "<path>: ...". */
        Nominal nominalFromFile(const std::string &path, const Scenario &scenario)
        {
            const RouteResult file = readRouteFile(path);
            if (file.scenario != scenario.name)
                throw InvalidArgument(path + ": is a route of scenario \"" + file.scenario + "\", not of \"" +
                                      scenario.name + "\"");
            if (file.components.size() != 1 || !file.components.front().nominal)
                throw InvalidArgument(path + ": holds no nominal route (status " + toString(file.status) + ")");
            const ComponentResult &component = file.components.front();
            Nominal nominal;
            try
            {
                nominal.router.route = routeFromPieces(component.nominal->segments);
            }
            catch (const InvalidArgument &error)
            {
                throw InvalidArgument(path + ": nominal." + error.what());
            }
            try
            {
                requireRouteAtPorts(nominal.router.route, scenario);
            }
            catch (const InvalidArgument &error)
            {
                throw InvalidArgument(path + ": nominal: " + error.what() + " of " + scenario.sourceFile);
            }
            nominal.router.status = RouterStatus::Solved;
            nominal.router.message = "read from " + path;
            nominal.router.cost = component.nominal->cost;
            const bool refinedWeights = component.refined && component.refined->weights;
            nominal.weights = refinedWeights ? *component.refined->weights : scenarioWeights(scenario);
            return nominal;
        }

        Nominal nominalFromRouter(const Scenario &scenario, const std::shared_ptr<const World> &world)
        {
            NominalRouter router(makeWorldEnvironment(world, scenario.component), RouteRequest::fromScenario(scenario),
                                 scenario.routing);
            return Nominal{router.solve(&simulateInterrupted), scenarioWeights(scenario)};
        }

        std::string summaryOf(const Scenario &scenario, const RoutingLoopResult &simulation)
        {
            if (!simulation.refined)
                return scenario.name + ": " + simulation.message;
            char line[256];
            std::snprintf(line, sizeof line, "%s: simulated, length %.3f mm, min clearance %.3f mm, min bend radius %.3f mm, %s",
                          scenario.name.c_str(), simulation.after.length, simulation.after.minClearance,
                          simulation.after.minBendRadius, simulation.after.feasible ? "feasible" : "NOT feasible");
            return line;
        }

        int interruptedExit()
        {
            std::fprintf(stderr, "flexroute simulate: interrupted; nothing written\n");
            return 130;
        }
    }  // namespace

    int runSimulate(const std::vector<std::string> &args)
    {
        po::positional_options_description positional;
        positional.add("scenario", 1);
        int status = 0;
        const auto variables = parseOptions("simulate", "SCENARIO [--route ROUTE.json] -o DIR", simulateOptions(),
                                            positional, args, status);
        if (!variables)
            return status;
        Progress progress((*variables)["quiet"].as<bool>());
        std::signal(SIGINT, onSimulateInterrupt);
        std::signal(SIGTERM, onSimulateInterrupt);

        Scenario scenario;
        std::shared_ptr<const World> world;
        SimulationDesign design;
        std::optional<Nominal> nominal;
        try
        {
            design = readDesign(*variables);
            const std::string path = (*variables)["scenario"].as<std::string>();
            progress.stage("reading", path);
            scenario = readScenario(path);
            validateRoutingSettings(scenario);
            if (!scenario.component.material)
                throw ScenarioError(scenario.sourceFile, "component.material",
                                    "is required to simulate the component (stiffness, mass per length)");
            world = World::build(
                scenario, WorldOptions{}, [&](const std::string &stage, double done) { progress.fraction(stage, done); },
                StopToken(&simulateInterrupted));
            if ((*variables).count("route"))
                nominal = nominalFromFile((*variables)["route"].as<std::string>(), scenario);
        }
        catch (const Cancelled &)
        {
            return interruptedExit();
        }
        catch (const InvalidArgument &error)
        {
            std::fprintf(stderr, "flexroute simulate: %s\n", error.what());
            return kInvalidInput;
        }
        const double prepareWorld = progress.elapsed();

        RoutingLoopResult simulation;
        try
        {
            if (!nominal)
            {
                progress.stage("route");
                nominal = nominalFromRouter(scenario, world);
            }
            if (nominal->router.solved())
            {
                progress.stage("simulate");
                simulation = simulateRoute(scenario, *world, nominal->router, design, nominal->weights, LoopOptions{},
                                           &simulateInterrupted);
            }
        }
        catch (const InvalidArgument &error)
        {
            std::fprintf(stderr, "flexroute simulate: %s: %s\n", scenario.sourceFile.c_str(), error.what());
            return kInvalidInput;
        }
        if (simulateInterrupted.load() || nominal->router.status == RouterStatus::Cancelled ||
            simulation.status == LoopStatus::Cancelled)
            return interruptedExit();

        const bool solved = nominal->router.solved();
        const RouteResult result = buildRouteResult(scenario, *world, nominal->router, solved ? &simulation : nullptr,
                                                    RunTimes{prepareWorld, progress.elapsed()});
        OutputDirectory directory((*variables)["output"].as<std::string>());
        directory.add("route.json", writeRouteJson(result));
        if (result.solved())
            for (auto &[name, contents] : engineerOutputs(scenario, *world, result))
                directory.add(name, std::move(contents));
        directory.commit();
        const std::string summary =
            solved ? summaryOf(scenario, simulation) : scenario.name + ": " + toString(nominal->router.status);
        std::printf("%s -> %s/route.json\n", summary.c_str(), directory.path().c_str());
        return solved ? kSolved : kNoRoute;
    }
}  // namespace flexroute::cli
