// Google Benchmark: time to generate (and verify) the procedural engine bay, and to encode its STL.
#include "flexroute/scenes/EngineBay.h"

#include <benchmark/benchmark.h>

namespace
{
    void generateEngineBay(benchmark::State &state)
    {
        const flexroute::scenes::EngineBayOptions options{
            7, state.range(0) != 0 ? flexroute::scenes::SceneDetail::Full : flexroute::scenes::SceneDetail::Small};
        std::size_t triangles = 0;
        for (auto _ : state)
        {
            const flexroute::scenes::EngineBayScene scene = flexroute::scenes::generateEngineBay(options);
            triangles = scene.mesh.size();
            benchmark::DoNotOptimize(triangles);
        }
        state.counters["triangles"] = static_cast<double>(triangles);
    }
    BENCHMARK(generateEngineBay)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

    void encodeBinaryStl(benchmark::State &state)
    {
        const flexroute::scenes::EngineBayOptions options{7, flexroute::scenes::SceneDetail::Full};
        const flexroute::scenes::EngineBayScene scene = flexroute::scenes::generateEngineBay(options);
        for (auto _ : state)
        {
            const std::vector<char> image = scene.mesh.toBinaryStl(flexroute::scenes::engineBayStlHeader(options));
            benchmark::DoNotOptimize(image.data());
        }
        state.counters["triangles"] = static_cast<double>(scene.mesh.size());
    }
    BENCHMARK(encodeBinaryStl)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
