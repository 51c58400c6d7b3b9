// NominalRouter on the paper's academic example (scenarios/three-tori.yaml): Table 1 (every strategy
// with and without the R³ sweep) and Fig. 6(b, c) (arc length and time against grid spacing and N_D),
// plus the sealed box. Each iteration is one complete solve (preparation, sweep, search) on a world
// built once. Counters: arc length [mm], N_E, N_I, N_E per roadmap node on the route, phase times.
// Table1 and EngineBayRoute run each unidirectional search with lazy edge tests (as shipped) and
// eager ones (lazy:0, every relaxed edge tested, as in the paper) side by side.
//
//   bench_router --benchmark_filter=Table1            # the table (Dijkstra without sweep takes ~1 min)
//   bench_router --benchmark_filter=Resolution        # Fig. 6(b, c)
//   bench_router --benchmark_filter=EngineBay         # issue 4's engine bay and Fig. 7(a)
//
// The engine bay (flexroute::scene, seed 1, full detail, about 1.16 M triangles) is generated once
// into $TMPDIR/flexroute-bench-engine-bay and read back like the command line reads it.
// EngineBayPrepare builds the World (mesh load, hierarchy, field); EngineBayRoute solves the AC
// hose on a world built once, under the three priorities of Fig. 7(a) (length {1, 0, 0}, clearance
// {0.01, 1, 0}, segments {1, 0, 1000}), with the sweep's distance shortcut as shipped ("exact": field
// bound first, then exact end-point distances) and as before ("field": the field bound alone), side by
// side; the rest of the sweep is the same in both. Its counters are Fig. 7(a)'s table: length_mm,
// min_clearance_mm, bends, route_s (the router's total wall time) and cpu_s (process CPU time of one
// solve, all threads). The clearance priority takes about 9 s (25 s eager), so it runs once.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/scenes/EngineBay.h"

namespace
{
    using namespace flexroute;

    struct Prepared
    {
        Scenario scenario;
        std::shared_ptr<const World> world;
    };

    const Prepared &prepared(const std::string &name)
    {
        static std::map<std::string, Prepared> cache;
        auto it = cache.find(name);
        if (it == cache.end())
        {
            Prepared p;
            p.scenario = readScenario(std::string(FLEXROUTE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
            p.world = World::build(p.scenario);
            it = cache.emplace(name, std::move(p)).first;
        }
        return it->second;
    }

    RouterResult solveOnce(const Prepared &p, const RoutingSettings &settings)
    {
        NominalRouter router(makeWorldEnvironment(p.world, p.scenario.component), RouteRequest::fromScenario(p.scenario),
                             settings);
        return router.solve();
    }

    void report(benchmark::State &state, const RouterResult &result)
    {
        if (!result.solved() && result.status != RouterStatus::NoRoute)
        {
            state.SkipWithError(result.message.c_str());
            return;
        }
        const RouterStats &s = result.stats;
        state.counters["length_mm"] = result.route.length();
        state.counters["N_E"] = static_cast<double>(s.heapExtractions);
        state.counters["N_I"] = static_cast<double>(s.heapSize);
        state.counters["route_nodes"] = static_cast<double>(s.routeNodes);
        state.counters["N_E_per_node"] =
            s.routeNodes > 0 ? static_cast<double>(s.heapExtractions) / static_cast<double>(s.routeNodes) : 0.0;
        state.counters["edges_checked"] = static_cast<double>(s.edgesChecked);
        state.counters["colliding_extractions"] = static_cast<double>(s.collidingExtractions);
        state.counters["sweep_s"] = s.sweepTime;
        state.counters["search_s"] = s.searchTime;
        state.counters["prepare_s"] = s.prepareTime;
        state.counters["mu"] = s.exclusionFactor;
        state.counters["solved"] = result.solved() ? 1.0 : 0.0;
    }

    void Table1(benchmark::State &state)
    {
        const Prepared &p = prepared("three-tori");
        RoutingSettings settings = p.scenario.routing;
        settings.strategy = static_cast<SearchStrategy>(state.range(0));
        settings.sweep = state.range(1) != 0;
        settings.lazyEdgeTests = state.range(2) != 0;
        settings.timeLimit = 900.0;
        RouterResult result;
        for (auto _ : state)
            result = solveOnce(p, settings);
        report(state, result);
        state.SetLabel(std::string(toString(settings.strategy)) + (settings.sweep ? " +sweep" : " no-sweep") +
                       (settings.lazyEdgeTests ? "" : " eager"));
    }

    void Resolution(benchmark::State &state)
    {
        const Prepared &p = prepared("three-tori");
        RoutingSettings settings = p.scenario.routing;
        settings.gridSpacing = static_cast<double>(state.range(0)) / 10.0;
        settings.directionResolution = static_cast<int>(state.range(1));
        settings.strategy = SearchStrategy::AStarSweep;
        settings.sweep = true;
        settings.timeLimit = 300.0;
        RouterResult result;
        for (auto _ : state)
            result = solveOnce(p, settings);
        report(state, result);
    }

    void SealedBox(benchmark::State &state)
    {
        const Prepared &p = prepared("sealed-box");
        const RoutingSettings settings = p.scenario.routing;
        RouterResult result;
        for (auto _ : state)
            result = solveOnce(p, settings);
        report(state, result);
        if (result.status != RouterStatus::NoRoute)
            state.SkipWithError("the sealed box must have no route");
    }

    std::string engineBayScenario()
    {
        static const std::string file = [] {
            const std::filesystem::path directory =
                std::filesystem::temp_directory_path() / "flexroute-bench-engine-bay";
            std::filesystem::create_directories(directory);
            scenes::EngineBayOptions options;
            options.seed = 1;
            options.detail = scenes::SceneDetail::Full;
            scenes::writeEngineBay(scenes::generateEngineBay(options), options, directory.string());
            return (directory / "engine-bay.yaml").string();
        }();
        return file;
    }

    const Prepared &engineBay()
    {
        static const Prepared bay = [] {
            Prepared p;
            p.scenario = readScenario(engineBayScenario());
            p.world = World::build(p.scenario);
            return p;
        }();
        return bay;
    }

    void EngineBayPrepare(benchmark::State &state)
    {
        const Scenario scenario = readScenario(engineBayScenario());
        std::shared_ptr<const World> world;
        for (auto _ : state)
        {
            world.reset();
            world = World::build(scenario);
        }
        const World::Timings &t = world->timings();
        state.counters["triangles"] = static_cast<double>(world->triangleCount());
        state.counters["mesh_load_s"] = t.meshLoad;
        state.counters["hierarchy_s"] = t.distanceHierarchy;
        state.counters["field_s"] = t.distanceField;
        state.counters["total_s"] = t.total;
        state.counters["field_cell_mm"] = world->fieldCellSize();
    }

    /** Fig. 7(a)'s priorities (the benchmark argument "priority"). */
    enum class Priority
    {
        Length,     ///< {1, 0, 0}
        Clearance,  ///< {w_L small, w_phi large}
        Segments    ///< {1, 0, w_N large}
    };

    RoutingWeights weightsOf(Priority priority)
    {
        RoutingWeights w;
        if (priority == Priority::Clearance)
        {
            w.length = 0.01;
            w.clearance = 1.0;
        }
        else if (priority == Priority::Segments)
            w.segments = 1000.0;
        return w;
    }

    const char *priorityName(Priority priority)
    {
        switch (priority)
        {
            case Priority::Length: return "length";
            case Priority::Clearance: return "clearance";
            case Priority::Segments: return "segments";
        }
        return "unknown";
    }

    void EngineBayRoute(benchmark::State &state)
    {
        const Prepared &p = engineBay();
        RoutingSettings settings = p.scenario.routing;
        const auto priority = static_cast<Priority>(state.range(0));
        settings.weights = weightsOf(priority);
        settings.lazyEdgeTests = state.range(2) != 0;
        settings.timeLimit = 120.0;
        RoutingEnvironment environment = makeWorldEnvironment(p.world, p.scenario.component);
        const bool fieldOnly = state.range(1) == 0;
        if (fieldOnly)
        {
            // The shortcut before the exact end-point distances: the field bound alone, no collision shortcut.
            environment.distance = environment.coarseDistance;
            environment.coarseDistance = nullptr;
            environment.distanceBelow = nullptr;
            environment.blockedDistance = -std::numeric_limits<double>::infinity();
        }
        RouterResult result;
        double cpuSeconds = 0.0;
        for (auto _ : state)
        {
            const std::clock_t before = std::clock();
            NominalRouter router(environment, RouteRequest::fromScenario(p.scenario), settings);
            result = router.solve();
            cpuSeconds = static_cast<double>(std::clock() - before) / CLOCKS_PER_SEC;
        }
        report(state, result);
        state.counters["route_s"] = result.stats.totalTime;
        state.counters["cpu_s"] = cpuSeconds;
        if (!result.solved())
            return;
        int bends = 0;
        for (const CurvePiece &piece : result.route.pieces())
            bends += piece.isArc() ? 1 : 0;
        state.counters["bends"] = bends;
        state.counters["min_clearance_mm"] = p.world->routeDistance(result.route) - p.scenario.component.radius;
        state.counters["sweep_tube_tests"] = static_cast<double>(result.stats.sweepEdgesChecked);
        state.counters["sweep_optimum"] = result.stats.sweepOptimum;
        state.counters["cost"] = result.cost;
        state.SetLabel(std::string(priorityName(priority)) +
                       (fieldOnly ? " field" : " exact") + (settings.lazyEdgeTests ? " lazy" : " eager"));
    }

    void registerAll()
    {
        benchmark::RegisterBenchmark("EngineBayPrepare", EngineBayPrepare)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->Iterations(3);
        // As shipped (exact distances, lazy edge tests), then each of the two changed back alone.
        for (const Priority priority : {Priority::Length, Priority::Clearance, Priority::Segments})
            for (const auto &[exact, lazy] : {std::pair{1, 1}, std::pair{1, 0}, std::pair{0, 1}})
                benchmark::RegisterBenchmark("EngineBayRoute", EngineBayRoute)
                    ->Args({static_cast<int>(priority), exact, lazy})
                    ->ArgNames({"priority", "exact", "lazy"})
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime()
                    ->Iterations(priority == Priority::Clearance ? 1 : 3);
        const std::pair<SearchStrategy, bool> table[] = {
            {SearchStrategy::Dijkstra, false},   {SearchStrategy::Dijkstra, true},   {SearchStrategy::BiDijkstra, false},
            {SearchStrategy::BiDijkstra, true},  {SearchStrategy::AStarEuclid, false}, {SearchStrategy::AStarEuclid, true},
            {SearchStrategy::AStarSweep, false}, {SearchStrategy::AStarSweep, true}, {SearchStrategy::BiAStar, false},
            {SearchStrategy::BiAStar, true}};
        for (const auto &[strategy, sweep] : table)
        {
            const bool bidirectional = strategy == SearchStrategy::BiDijkstra || strategy == SearchStrategy::BiAStar;
            for (int lazy : {1, 0})
            {
                if (bidirectional && lazy == 0)
                    continue;  // bidirectional searches always test edges when relaxing them
                auto *b = benchmark::RegisterBenchmark("Table1", Table1)
                              ->Args({static_cast<long>(strategy), sweep ? 1 : 0, lazy})
                              ->ArgNames({"strategy", "sweep", "lazy"})
                              ->Unit(benchmark::kMillisecond)
                              ->UseRealTime();
                // The slow baselines run once; the rest often enough for a stable mean.
                const bool slow = !sweep && (strategy == SearchStrategy::Dijkstra ||
                                             strategy == SearchStrategy::BiDijkstra ||
                                             strategy == SearchStrategy::AStarEuclid);
                b->Iterations(slow ? 1 : 10);
            }
        }
        for (int nd : {1, 2, 3})
            for (int spacingTenths : {200, 150, 100, 75, 50})
                benchmark::RegisterBenchmark("Resolution", Resolution)
                    ->Args({spacingTenths, nd})
                    ->ArgNames({"spacing_x10", "N_D"})
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime()
                    ->Iterations(nd == 3 || spacingTenths <= 50 ? 1 : 3);
        benchmark::RegisterBenchmark("SealedBox", SealedBox)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
    }
}  // namespace

int main(int argc, char **argv)
{
    registerAll();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
