// flexroute-bench SCENARIO... -o DIR [--runs N] [--time-limit S] [--seed S] [--planners LIST]
// Runs ompl::tools::Benchmark on every scenario, writes DIR/<scenario>.log, converts the logs to
// DIR/results.db with ompl_benchmark_statistics and writes the summary and plots (summarize.py).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "flexroute/benchmark/PlannerRegistry.h"
#include "flexroute/benchmark/RoutingProblem.h"

namespace
{
    struct Options
    {
        std::vector<std::string> scenarios;
        std::string outputDir;
        unsigned int runs{20};
        double timeLimit{10.0};
        unsigned long seed{1};
        std::vector<std::string> planners;
    };

    std::vector<std::string> splitList(const std::string &list)
    {
        std::vector<std::string> items;
        std::string item;
        int depth = 0;
        for (const char c : list)
        {
            depth += c == '[' ? 1 : (c == ']' ? -1 : 0);
            if (c == ',' && depth == 0)
            {
                items.push_back(item);
                item.clear();
            }
            else
                item.push_back(c);
        }
        if (!item.empty())
            items.push_back(item);
        return items;
    }

    [[noreturn]] void usage(const std::string &problem)
    {
        std::cerr << "flexroute-bench: " << problem << "\n"
                  << "usage: flexroute-bench SCENARIO... -o DIR [--runs N] [--time-limit S] [--seed S]"
                     " [--planners NAME,NAME[opt],...]\n";
        std::exit(2);
    }

    template <typename T>
    T parseNumber(const std::string &text, const std::string &flag)
    {
        std::istringstream in(text);
        T value{};
        if (!(in >> value) || !in.eof())
            usage("bad value '" + text + "' for " + flag);
        return value;
    }

    Options parseOptions(int argc, char **argv)
    {
        Options options;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc)
                    usage(arg + " needs a value");
                return argv[++i];
            };
            if (arg == "-o" || arg == "--output")
                options.outputDir = value();
            else if (arg == "--runs")
                options.runs = parseNumber<unsigned int>(value(), arg);
            else if (arg == "--time-limit")
                options.timeLimit = parseNumber<double>(value(), arg);
            else if (arg == "--seed")
                options.seed = parseNumber<unsigned long>(value(), arg);
            else if (arg == "--planners")
                options.planners = splitList(value());
            else if (arg == "-h" || arg == "--help")
                usage("help");
            else if (!arg.empty() && arg[0] == '-')
                usage("unknown option " + arg);
            else
                options.scenarios.push_back(arg);
        }
        if (options.scenarios.empty())
            usage("no scenario given");
        if (options.outputDir.empty())
            usage("-o DIR is required");
        if (options.runs == 0 || !(options.timeLimit > 0.0))
            usage("--runs and --time-limit must be positive");
        return options;
    }

    void recordSolution(const flexroute::RoutingProblem &problem, const ompl::base::PlannerPtr &planner,
                        ompl::tools::Benchmark::RunProperties &run)
    {
        const ompl::base::ProblemDefinitionPtr &pdef = planner->getProblemDefinition();
        if (!pdef->hasExactSolution())
            return;
        try
        {
            const auto *path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
            const bool valid = path->check();
            run["solution valid BOOLEAN"] = valid ? "1" : "0";
            if (valid)
            {
                run["solution cost REAL"] = std::to_string(path->cost(problem.objective).value());
                run["route length REAL"] = std::to_string(path->length());
            }
        }
        catch (const std::exception &error)
        {
            run["solution valid BOOLEAN"] = "0";
            OMPL_WARN("flexroute-bench: could not evaluate the solution: %s", error.what());
        }
    }

    std::string benchmarkScenario(const std::string &file, const Options &options,
                                  const flexroute::PlannerRegistry &registry)
    {
        flexroute::RoutingProblem problem = flexroute::loadRoutingProblem(file);
        problem.setup->setup();
        const std::string name = problem.scenario.name.empty() ? std::filesystem::path(file).stem().string()
                                                                : problem.scenario.name;
        ompl::tools::Benchmark benchmark(*problem.setup, name);
        const flexroute::Component &component = problem.scenario.component;
        benchmark.addExperimentParameter("scenario", "VARCHAR(512)", name);
        benchmark.addExperimentParameter("r_min", "REAL", std::to_string(component.minBendRadius));
        benchmark.addExperimentParameter("l_min", "REAL", std::to_string(component.minStraightLength));
        benchmark.addExperimentParameter("radius", "REAL", std::to_string(component.radius));
        benchmark.addExperimentParameter("clearance", "REAL", std::to_string(component.clearance));
        benchmark.addExperimentParameter("planner_range", "REAL",
                                         std::to_string(flexroute::PlannerRegistry::defaultRange(problem)));
        benchmark.addExperimentParameter("goal_bias", "REAL", std::to_string(flexroute::PlannerRegistry::kGoalBias));
        const std::vector<std::string> planners =
            options.planners.empty() ? registry.defaultSpecifications() : options.planners;
        for (const std::string &spec : planners)
            benchmark.addPlanner(registry.allocate(spec, problem));
        benchmark.setPostRunEvent([&problem](const ompl::base::PlannerPtr &planner,
                                             ompl::tools::Benchmark::RunProperties &run) {
            recordSolution(problem, planner, run);
        });

        ompl::tools::Benchmark::Request request;
        request.maxTime = options.timeLimit;
        request.maxMem = 8192.0;
        request.runCount = options.runs;
        request.timeBetweenUpdates = 0.05;
        request.displayProgress = false;
        request.simplify = false;
        benchmark.benchmark(request);
        const std::string log = (std::filesystem::path(options.outputDir) / (name + ".log")).string();
        benchmark.saveResultsToFile(log.c_str());
        std::cout << "flexroute-bench: " << file << " -> " << log << "\n";
        return log;
    }

    std::string quote(const std::string &text)
    {
        std::string quoted = "'";
        for (const char c : text)
            quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return quoted + "'";
    }

    int run(const std::string &command)
    {
        std::cout << "flexroute-bench: " << command << "\n" << std::flush;
        const int status = std::system(command.c_str());
        return status == 0 ? 0 : 1;
    }
}  // namespace

int main(int argc, char **argv)
{
    Options options = parseOptions(argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(options.seed);
    try
    {
        std::filesystem::create_directories(options.outputDir);
        // Benchmark writes its ompl_<host>_<date>.console file into the working directory: use DIR.
        for (std::string &file : options.scenarios)
            file = std::filesystem::absolute(file).string();
        options.outputDir = std::filesystem::absolute(options.outputDir).string();
        std::filesystem::current_path(options.outputDir);
        const flexroute::PlannerRegistry registry = flexroute::PlannerRegistry::withDefaults();
        std::vector<std::string> logs;
        for (const std::string &file : options.scenarios)
            logs.push_back(benchmarkScenario(file, options, registry));

        const std::filesystem::path dir(options.outputDir);
        const std::filesystem::path db = dir / "results.db";
        std::filesystem::remove(db);
        std::string convert = quote(FLEXROUTE_BENCHMARK_STATISTICS);
        for (const std::string &log : logs)
            convert += " " + quote(log);
        convert += " -d " + quote(db.string()) + " > " + quote((dir / "ompl_benchmark_statistics.txt").string());
        if (run(convert) != 0)
            return 1;
        return run(quote(FLEXROUTE_BENCH_SUMMARIZE) + " " + quote(db.string()) + " " + quote(dir.string()));
    }
    catch (const std::exception &error)
    {
        std::cerr << "flexroute-bench: " << error.what() << "\n";
        return 1;
    }
}
