// Preparation and query speed of the collision world on a synthetic 1.2 M-triangle scene: 40
// tessellated tori (30,000 triangles each) in one binary STL, as an engine bay would be.
//
//   bench_world --benchmark_counters_tabular=true
//
// Counters: load/hierarchy/collision/field/total wall seconds, memory MiB, tube checks per second.
// The CPU column of the load and build benchmarks is the process CPU time (all threads).

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include "flexroute/meshes/MeshReader.h"
#include "flexroute/scenarios/World.h"

using namespace flexroute;

namespace
{
    constexpr int kTori = 40, kU = 150, kV = 100;  // 40 x 150 x 100 x 2 = 1.2 M triangles

    const std::string &sceneFile()
    {
        static const std::string path = [] {
            const std::string file = (std::filesystem::temp_directory_path() / "flexroute_bench_world_tori.stl").string();
            std::mt19937 rng(2016);
            std::normal_distribution<double> normal(0.0, 1.0);
            std::ofstream out(file, std::ios::binary);
            char header[80] = "flexroute bench: 40 tori";
            out.write(header, 80);
            const std::uint32_t count = kTori * kU * kV * 2;
            out.write(reinterpret_cast<const char *>(&count), 4);
            for (int t = 0; t < kTori; ++t)
            {
                const Eigen::Vector3d centre(150.0 * (t % 5), 150.0 * ((t / 5) % 4), 150.0 * (t / 20));
                const Eigen::Vector3d axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
                const Eigen::Matrix3d frame = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
                auto vertex = [&](int i, int j) {
                    const double u = 2 * M_PI * i / kU, v = 2 * M_PI * j / kV;
                    const Eigen::Vector3d local((40 + 12 * std::cos(v)) * std::cos(u), (40 + 12 * std::cos(v)) * std::sin(u),
                                                12 * std::sin(v));
                    return Eigen::Vector3f((centre + frame * local).cast<float>());
                };
                for (int i = 0; i < kU; ++i)
                    for (int j = 0; j < kV; ++j)
                    {
                        const Eigen::Vector3f a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
                        for (const auto &tri : {std::array<Eigen::Vector3f, 3>{a, b, c}, std::array<Eigen::Vector3f, 3>{a, c, d}})
                        {
                            float record[12] = {0, 0, 0};
                            for (int k = 0; k < 3; ++k)
                                for (int x = 0; x < 3; ++x)
                                    record[3 + 3 * k + x] = tri[k][x];
                            out.write(reinterpret_cast<const char *>(record), sizeof record);
                            const std::uint16_t attribute = 0;
                            out.write(reinterpret_cast<const char *>(&attribute), 2);
                        }
                    }
            }
            return file;
        }();
        return path;
    }

    Scenario scene()
    {
        Scenario s;
        s.name = "bench-tori";
        s.component.radius = 8.0;
        s.component.minBendRadius = 60.0;
        s.component.minStraightLength = 30.0;
        s.routing.gridSpacing = 10.0;
        s.bounds = Bounds{{-100, -100, -100}, {700, 550, 250}};
        s.start = Pose{{-90, -90, -90}, {1, 0, 0}};
        s.goal = Pose{{690, 540, 240}, {1, 0, 0}};
        MeshSpec mesh;
        mesh.file = sceneFile();
        s.obstacles.push_back({mesh, "obstacles[0].mesh"});
        return s;
    }

    const char *const kNames[] = {"exact", "FCL AABB", "FCL OBBRSS"};

    std::shared_ptr<const World> preparedWorld(MeshBvhType type)
    {
        static std::map<int, std::shared_ptr<const World>> worlds;
        auto &world = worlds[static_cast<int>(type)];
        if (!world)
        {
            WorldOptions options;
            options.meshBvh = type;
            world = World::build(scene(), options);
        }
        return world;
    }

    void BM_MeshLoadDirect(benchmark::State &state)
    {
        const std::string &file = sceneFile();
        std::size_t triangles = 0;
        for (auto _ : state)
            triangles = MeshReader::readFile(file, "obstacles[0].mesh").triangleCount();
        state.counters["triangles"] = static_cast<double>(triangles);
    }
    BENCHMARK(BM_MeshLoadDirect)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond)->Iterations(3);

    void BM_MeshLoadAssimp(benchmark::State &state)
    {
        const std::string &file = sceneFile();
        std::size_t triangles = 0;
        for (auto _ : state)
        {
            Assimp::Importer importer;
            const aiScene *scene = importer.ReadFile(file, aiProcess_Triangulate);
            triangles = scene ? scene->mMeshes[0]->mNumFaces : 0;
        }
        state.counters["triangles"] = static_cast<double>(triangles);
    }
    BENCHMARK(BM_MeshLoadAssimp)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond)->Iterations(1);

    void BM_WorldBuild(benchmark::State &state)
    {
        const Scenario s = scene();
        WorldOptions options;
        options.meshBvh = static_cast<MeshBvhType>(state.range(0));
        options.threads = static_cast<int>(state.range(1));
        std::shared_ptr<const World> world;
        for (auto _ : state)
        {
            world.reset();
            world = World::build(s, options);
        }
        const World::Timings &t = world->timings();
        state.SetLabel(kNames[state.range(0)]);
        state.counters["load_s"] = t.meshLoad;
        state.counters["hierarchy_s"] = t.distanceHierarchy;
        state.counters["collision_s"] = t.collisionModels;
        state.counters["field_s"] = t.distanceField;
        state.counters["total_s"] = t.total;
        state.counters["memory_MiB"] = static_cast<double>(world->memoryBytes()) / (1 << 20);
        state.counters["triangles"] = static_cast<double>(world->triangleCount());
        state.counters["cell_mm"] = world->fieldCellSize();
    }
    BENCHMARK(BM_WorldBuild)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({2, 0})->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond)->Iterations(1);

    /** Random tube checks (radius 8, half lines and half arcs of 10–60 mm) anywhere in the bounds. */
    void BM_TubeChecks(benchmark::State &state)
    {
        const auto world = preparedWorld(static_cast<MeshBvhType>(state.range(0)));
        state.SetLabel(kNames[state.range(0)]);
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> x(-80, 680), y(-80, 530), z(-80, 230), unit(0, 1);
        std::normal_distribution<double> normal(0, 1);
        std::vector<CurvePiece> pieces;
        for (int i = 0; i < 20000; ++i)
        {
            const Eigen::Vector3d start(x(rng), y(rng), z(rng));
            const Eigen::Vector3d tangent = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
            if (i % 2 == 0)
                pieces.push_back(CurvePiece::makeLine(start, tangent, 10 + 50 * unit(rng)));
            else
            {
                const Eigen::Vector3d towards = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).cross(tangent).normalized();
                pieces.push_back(CurvePiece::makeArc(start, tangent, towards, 60.0, (10 + 50 * unit(rng)) / 60.0));
            }
        }
        std::size_t i = 0, free = 0;
        for (auto _ : state)
        {
            free += world->isPieceFree(pieces[i % pieces.size()], 8.0);
            ++i;
        }
        state.counters["checks_per_s"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
        state.counters["free_fraction"] = static_cast<double>(free) / static_cast<double>(i);
    }
    BENCHMARK(BM_TubeChecks)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

    void BM_PointDistance(benchmark::State &state)
    {
        const auto world = preparedWorld(MeshBvhType::Exact);
        std::mt19937 rng(8);
        std::uniform_real_distribution<double> x(-80, 680), y(-80, 530), z(-80, 230);
        double sum = 0;
        for (auto _ : state)
            sum += world->closest(Eigen::Vector3d(x(rng), y(rng), z(rng))).distance;
        benchmark::DoNotOptimize(sum);
        state.counters["queries_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    }
    BENCHMARK(BM_PointDistance)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
