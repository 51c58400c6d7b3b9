// Equilibrium of a 200-element hose route under gravity (issue 5): cold solves, warm solves after a
// small change of a design variable, trust-region iterations per solve, and how the time splits
// between assembly, factorisation, trial evaluations and contact queries. Then the issue-16 case: a
// 200-element 3D clamped span (clamps 30° out of plane) of real materials, cold and warm.
//
//   bench_rod --benchmark_counters_tabular=true

#include <cmath>
#include <memory>

#include <benchmark/benchmark.h>

#include "flexroute/materials/MaterialPresets.h"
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

    /** The 3D span: 600 mm between clamps 480 mm apart, tangents ±30° out of the vertical
        plane, straight rest shape, 200 elements, material range(0): 0 EPDM hose (solid r 5 mm),
        1 aluminium tube 12.7 × 1, 2 steel brake line 4.76 × 0.7. */
    CosseratRod spanRod(int material)
    {
        const char *presets[] = {"epdm-hose", "aluminium-tube", "steel-brake-line"};
        const CircularSection sections[] = {{5.0, 0.0}, {6.35, 5.35}, {2.38, 1.68}};
        const RodProperties p = RodProperties::fromMaterial(materialPreset(presets[material]).material, sections[material]);
        const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
        return CosseratRod(CenterLine::between(Eigen::Vector3d::Zero(), Eigen::Vector3d(c, s, 0.0),
                                               Eigen::Vector3d(480.0, 0.0, 0.0), Eigen::Vector3d(c, -s, 0.0), 600.0, 200),
                           p, false);
    }

    void BM_SpanColdSolve(benchmark::State &state)
    {
        CosseratRod rod = spanRod(static_cast<int>(state.range(0)));
        EquilibriumSolver solver;
        SolveReport sum;
        int solves = 0;
        for (auto _ : state)
        {
            const SolveReport one = solver.solve(rod);
            if (!one.converged())
                state.SkipWithError(one.message.c_str());
            accumulate(sum, one);
            ++solves;
        }
        report(state, sum, solves);
        const double h = 600.0 / 200.0 * 1e-3;  // element length [m]
        state.counters["EAh2_EI"] = rod.axialStiffness() * h * h / rod.bendingStiffness();
    }
    BENCHMARK(BM_SpanColdSolve)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

    /** Warm solves of the span after the goal twist moves by ± 20 mrad. */
    void BM_SpanWarmSolve(benchmark::State &state)
    {
        CosseratRod rod = spanRod(static_cast<int>(state.range(0)));
        EquilibriumSolver solver;
        if (!solver.solve(rod).converged())
            state.SkipWithError("cold solve failed");
        SolveReport sum;
        int solves = 0;
        for (auto _ : state)
        {
            const double sign = solves % 2 == 0 ? 1.0 : -1.0;
            rod.setTwist(CosseratRod::End::Goal, rod.twist(CosseratRod::End::Goal) + sign * 0.02);
            const SolveReport one = solver.solveWarm(rod);
            if (!one.converged())
                state.SkipWithError(one.message.c_str());
            accumulate(sum, one);
            ++solves;
        }
        report(state, sum, solves);
    }
    BENCHMARK(BM_SpanWarmSolve)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
