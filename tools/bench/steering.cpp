// Steering throughput: calls per second for random pose pairs, split by the kind of route produced.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "flexroute/geometry/Steering.h"

namespace
{
    using flexroute::ManufacturingRules;
    using flexroute::Pose;
    using flexroute::SteeredPath;
    using flexroute::Steering;

    Eigen::Vector3d randomUnit(std::mt19937_64 &rng)
    {
        std::normal_distribution<double> normal(0.0, 1.0);
        Eigen::Vector3d v;
        do
            v = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
        while (v.norm() < 1e-3);
        return v.normalized();
    }

    Eigen::Vector3d randomPoint(std::mt19937_64 &rng, double halfSide)
    {
        std::uniform_real_distribution<double> u(-halfSide, halfSide);
        return {u(rng), u(rng), u(rng)};
    }

    const ManufacturingRules &rules()
    {
        static const ManufacturingRules instance(40.0, 10.0);
        return instance;
    }

    /** Coplanar pairs whose tangent lines meet with long legs: steering returns one bend. */
    std::vector<std::pair<Pose, Pose>> singleBendPairs(std::size_t count)
    {
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> legs(150.0, 500.0);
        std::vector<std::pair<Pose, Pose>> pairs;
        while (pairs.size() < count)
        {
            const Eigen::Vector3d corner = randomPoint(rng, 300.0);
            const Eigen::Vector3d da = randomUnit(rng), db = randomUnit(rng);
            const double theta = std::acos(da.dot(db));
            if (theta < 0.05 || theta > 2.0)
                continue;
            pairs.emplace_back(Pose::make(corner - legs(rng) * da, da), Pose::make(corner + legs(rng) * db, db));
        }
        return pairs;
    }

    /** Random pairs in a 500 mm cube with random directions: almost all need two bends. */
    std::vector<std::pair<Pose, Pose>> generalPairs(std::size_t count)
    {
        std::mt19937_64 rng(2);
        std::vector<std::pair<Pose, Pose>> pairs;
        pairs.reserve(count);
        for (std::size_t i = 0; i < count; ++i)
            pairs.emplace_back(Pose::make(randomPoint(rng, 250.0), randomUnit(rng)),
                               Pose::make(randomPoint(rng, 250.0), randomUnit(rng)));
        return pairs;
    }

    void runSteering(benchmark::State &state, const std::vector<std::pair<Pose, Pose>> &pairs,
                     SteeredPath::Kind expected)
    {
        const Steering steering(rules());
        std::size_t i = 0, matching = 0, calls = 0;
        for (auto _ : state)
        {
            const auto &pair = pairs[i];
            const SteeredPath path = steering.steer(pair.first, pair.second);
            benchmark::DoNotOptimize(path.length);
            matching += path.kind == expected ? 1 : 0;
            ++calls;
            i = i + 1 == pairs.size() ? 0 : i + 1;
        }
        state.SetItemsProcessed(static_cast<int64_t>(calls));
        state.counters["expected_kind_fraction"] =
            calls ? static_cast<double>(matching) / static_cast<double>(calls) : 0.0;
    }

    void BM_SteerSingleBend(benchmark::State &state)
    {
        static const auto pairs = singleBendPairs(4096);
        runSteering(state, pairs, SteeredPath::Kind::OneBend);
    }

    void BM_SteerGeneral(benchmark::State &state)
    {
        static const auto pairs = generalPairs(4096);
        runSteering(state, pairs, SteeredPath::Kind::TwoBend);
    }

    void BM_DistanceGeneral(benchmark::State &state)
    {
        static const auto pairs = generalPairs(4096);
        const Steering steering(rules());
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(steering.distance(pairs[i].first, pairs[i].second));
            i = i + 1 == pairs.size() ? 0 : i + 1;
        }
        state.SetItemsProcessed(state.iterations());
    }
}  // namespace

BENCHMARK(BM_SteerSingleBend);
BENCHMARK(BM_SteerGeneral);
BENCHMARK(BM_DistanceGeneral);

BENCHMARK_MAIN();
