// NominalRouter on the paper's academic example (scenarios/three-tori.yaml): Table 1 (every strategy
// with and without the R³ sweep) and Fig. 6(b, c) (arc length and time against grid spacing and N_D),
// plus the sealed box. Each iteration is one complete solve (preparation, sweep, search) on a world
// built once. Counters: arc length [mm], N_E, N_I, N_E per roadmap node on the route, phase times.
//
//   bench_router --benchmark_filter=Table1            # the table (Dijkstra without sweep takes ~1 min)
//   bench_router --benchmark_filter=Resolution        # Fig. 6(b, c)
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/scenarios/World.h"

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

    RouterResult solveOnce(const Prepared &p, const RouterSettings &settings)
    {
        NominalRouter router(makeWorldEnvironment(p.world, p.scenario.component), p.scenario.start, p.scenario.goal,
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
        state.counters["sweep_s"] = s.sweepTime;
        state.counters["search_s"] = s.searchTime;
        state.counters["prepare_s"] = s.prepareTime;
        state.counters["mu"] = s.exclusionFactor;
        state.counters["solved"] = result.solved() ? 1.0 : 0.0;
    }

    void Table1(benchmark::State &state)
    {
        const Prepared &p = prepared("three-tori");
        RouterSettings settings = RouterSettings::fromScenario(p.scenario);
        settings.strategy = static_cast<SearchStrategy>(state.range(0));
        settings.sweep = state.range(1) != 0;
        settings.timeLimit = 900.0;
        RouterResult result;
        for (auto _ : state)
            result = solveOnce(p, settings);
        report(state, result);
        state.SetLabel(std::string(toString(settings.strategy)) + (settings.sweep ? " +sweep" : " no-sweep"));
    }

    void Resolution(benchmark::State &state)
    {
        const Prepared &p = prepared("three-tori");
        RouterSettings settings = RouterSettings::fromScenario(p.scenario);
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
        const RouterSettings settings = RouterSettings::fromScenario(p.scenario);
        RouterResult result;
        for (auto _ : state)
            result = solveOnce(p, settings);
        report(state, result);
        if (result.status != RouterStatus::NoRoute)
            state.SkipWithError("the sealed box must have no route");
    }

    void registerAll()
    {
        const std::pair<SearchStrategy, bool> table[] = {
            {SearchStrategy::Dijkstra, false},   {SearchStrategy::Dijkstra, true},   {SearchStrategy::BiDijkstra, false},
            {SearchStrategy::BiDijkstra, true},  {SearchStrategy::AStarEuclid, false}, {SearchStrategy::AStarEuclid, true},
            {SearchStrategy::AStarSweep, false}, {SearchStrategy::AStarSweep, true}, {SearchStrategy::BiAStar, false},
            {SearchStrategy::BiAStar, true}};
        for (const auto &[strategy, sweep] : table)
        {
            auto *b = benchmark::RegisterBenchmark("Table1", Table1)
                          ->Args({static_cast<long>(strategy), sweep ? 1 : 0})
                          ->Unit(benchmark::kMillisecond)
                          ->UseRealTime();
            // The slow baselines run once; the rest often enough for a stable mean.
            const bool slow = !sweep && (strategy == SearchStrategy::Dijkstra || strategy == SearchStrategy::BiDijkstra ||
                                         strategy == SearchStrategy::AStarEuclid);
            b->Iterations(slow ? 1 : 10);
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
