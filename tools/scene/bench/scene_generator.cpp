// Google Benchmark: time to generate (and verify) the procedural engine bay, and to encode its STL.
#include "flexroute/scene/EngineBay.h"

#include <benchmark/benchmark.h>

namespace
{
    void generateEngineBay(benchmark::State &state)
    {
        const flexroute::scene::EngineBayOptions options{
            7, state.range(0) != 0 ? flexroute::scene::SceneDetail::Full : flexroute::scene::SceneDetail::Small};
        std::size_t triangles = 0;
        for (auto _ : state)
        {
            const flexroute::scene::EngineBayScene scene = flexroute::scene::generateEngineBay(options);
            triangles = scene.mesh.size();
            benchmark::DoNotOptimize(triangles);
        }
        state.counters["triangles"] = static_cast<double>(triangles);
    }
    BENCHMARK(generateEngineBay)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

    void encodeBinaryStl(benchmark::State &state)
    {
        const flexroute::scene::EngineBayOptions options{7, flexroute::scene::SceneDetail::Full};
        const flexroute::scene::EngineBayScene scene = flexroute::scene::generateEngineBay(options);
        for (auto _ : state)
        {
            const std::vector<char> image = scene.mesh.toBinaryStl(flexroute::scene::engineBayStlHeader(options));
            benchmark::DoNotOptimize(image.data());
        }
        state.counters["triangles"] = static_cast<double>(scene.mesh.size());
    }
    BENCHMARK(encodeBinaryStl)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
