// Equilibrium of a 200-element hose route under gravity (issue 5): cold solves with gravity
// continuation, warm solves after a small change of a design variable, Newton iterations per
// solve, and how the time splits between assembly, factorisation, line search and contact queries.
//
//   bench_rod --benchmark_counters_tabular=true

#include <memory>

#include <benchmark/benchmark.h>

#include "flexroute/rod/CenterLine.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"
#include "flexroute/refinement/WorldContactField.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/geometry/ConstructionSegment.h"
#include "flexroute/geometry/Route.h"

using namespace flexroute;

namespace
{
    /** A 3D coolant-hose route (~840 mm): straight, bend to +y, bend up, bend to −x, straight. */
    Route hoseRoute()
    {
        std::vector<ConstructionSegment> segments;
        segments.push_back(ConstructionSegment::bend(Eigen::Vector3d(0.0, 0.0, 300.0), Eigen::Vector3d::UnitX(),
                                                     Eigen::Vector3d::UnitY(), 80.0, 250.0, 0.0));
        segments.push_back(ConstructionSegment::bend(segments.back().end(), Eigen::Vector3d::UnitY(),
                                                     Eigen::Vector3d::UnitZ(), 80.0, 120.0, 0.0));
        segments.push_back(ConstructionSegment::bend(segments.back().end(), Eigen::Vector3d::UnitZ(),
                                                     -Eigen::Vector3d::UnitX(), 80.0, 60.0, 80.0));
        return Route(segments);
    }

    /** A box the hose sags onto (top face 8 mm below the first leg's surface). */
    std::shared_ptr<const World> hoseWorld()
    {
        Scenario scenario;
        BoxSpec box;
        box.center = Eigen::Vector3d(120.0, 0.0, 300.0 - 17.2 - 8.0 - 50.0);
        box.size = Eigen::Vector3d(160.0, 120.0, 100.0);
        scenario.obstacles.push_back(ObstacleSpec{box, "obstacles[0].box"});
        scenario.component.radius = 17.2;
        scenario.component.minBendRadius = 60.0;
        const Route route = hoseRoute();
        scenario.start = route.startPose();
        scenario.goal = route.endPose();
        return World::build(scenario);
    }

    struct HoseSetup
    {
        std::shared_ptr<const World> world{hoseWorld()};
        WorldContactField field{world};
        CosseratRod rod{CenterLine::fromRoute(hoseRoute(), 200), properties(), true};

        HoseSetup() { rod.setContactField(&field); }

        static RodProperties properties()
        {
            RodProperties p;
            p.bendingStiffness = 0.48;  // EPDM coolant hose 34.4 × 4.5 mm
            p.massPerLength = 1.03;     // filled
            p.radius = 17.2;  // mm
            return p;
        }
    };

    void report(benchmark::State &state, const SolveReport &sum, int solves)
    {
        const double n = solves;
        state.counters["iterations"] = sum.iterations / n;
        state.counters["assembly_ms"] = 1e3 * sum.assemblySeconds / n;
        state.counters["factor_ms"] = 1e3 * sum.factorSeconds / n;
        state.counters["linesearch_ms"] = 1e3 * sum.lineSearchSeconds / n;
        state.counters["contact_ms"] = 1e3 * sum.contactSeconds / n;
        state.counters["total_ms"] = 1e3 * sum.totalSeconds / n;
    }

    void accumulate(SolveReport &sum, const SolveReport &one)
    {
        sum.iterations += one.iterations;
        sum.assemblySeconds += one.assemblySeconds;
        sum.factorSeconds += one.factorSeconds;
        sum.lineSearchSeconds += one.lineSearchSeconds;
        sum.contactSeconds += one.contactSeconds;
        sum.totalSeconds += one.totalSeconds;
    }

    void BM_HoseColdSolve(benchmark::State &state)
    {
        HoseSetup setup;
        EquilibriumSolver solver;
        SolveReport sum;
        int solves = 0;
        for (auto _ : state)
        {
            const SolveReport one = solver.solve(setup.rod);
            if (!one.converged())
                state.SkipWithError(one.message.c_str());
            accumulate(sum, one);
            ++solves;
        }
        report(state, sum, solves);
        state.counters["contact_N"] = setup.rod.results().totalContactForce.norm();
    }
    BENCHMARK(BM_HoseColdSolve)->Unit(benchmark::kMillisecond);

    /** Warm solves after a design-variable change: goal twist ± \e range(0) mrad or λ ± range(1) ppm. */
    void BM_HoseWarmSolve(benchmark::State &state)
    {
        HoseSetup setup;
        EquilibriumSolver solver;
        if (!solver.solve(setup.rod).converged())
            state.SkipWithError("cold solve failed");
        const double twistStep = 1e-3 * state.range(0);
        const double scaleStep = 1e-6 * state.range(1);
        SolveReport sum;
        int solves = 0;
        int maxIterations = 0;
        for (auto _ : state)
        {
            const double sign = solves % 2 == 0 ? 1.0 : -1.0;
            setup.rod.setTwist(CosseratRod::End::Goal, setup.rod.twist(CosseratRod::End::Goal) + sign * twistStep);
            setup.rod.setLengthScale(setup.rod.lengthScale() + sign * scaleStep);
            const SolveReport one = solver.solveWarm(setup.rod);
            if (!one.converged())
                state.SkipWithError(one.message.c_str());
            accumulate(sum, one);
            maxIterations = std::max(maxIterations, one.iterations);
            ++solves;
        }
        report(state, sum, solves);
        state.counters["max_iterations"] = maxIterations;
    }
    BENCHMARK(BM_HoseWarmSolve)->Args({5, 0})->Args({20, 0})->Args({0, 1000})->Args({0, 5000})->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
