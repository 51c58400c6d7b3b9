// LocalRefiner throughput with an EPDM-like hose (EI 0.48 N m², 0.49 kg/m, radius 17.2 mm), refined
// with Nelder–Mead and with Ipopt (3 gravity stages), on two analytic cases:
//  - Straight/<elements>: span 800 mm clamped over a box whose top is 1 mm below the unloaded hose;
//  - LShape: a preformed horizontal L (300 mm, 90° arc of radius 150 mm, 300 mm; 42 elements) whose
//    corner sags onto a box 3 mm below it, r_min = 60 mm, twists in [−π/2, π/2].
// Counters: evaluations, inner solves, objective and minimum clearance [mm] before/after.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "flexroute/rod/BoxContact.h"
#include "flexroute/rod/CenterLine.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/optimizers/IpoptMinimizer.h"
#include "flexroute/refinement/LocalRefiner.h"
#include "flexroute/optimizers/NelderMead.h"

namespace
{
    using namespace flexroute;

    constexpr double kSpan = 800.0;
    constexpr double kRadius = 17.2;

    const BoxContact &box()
    {
        static const BoxContact b(Eigen::Vector3d(300.0, -100.0, -300.0), Eigen::Vector3d(500.0, 100.0, -kRadius - 1.0));
        return b;
    }

    CosseratRod makeRod(int elements)
    {
        std::vector<Eigen::Vector3d> nodes;
        for (int i = 0; i <= elements; ++i)
            nodes.emplace_back(kSpan * i / elements, 0.0, 0.0);
        RodProperties p;
        p.bendingStiffness = 0.48;
        p.massPerLength = 0.49;
        p.radius = kRadius;
        CosseratRod rod(CenterLine::fromPolyline(nodes), p, true);
        rod.setContactField(&box());
        return rod;
    }

    const BoxContact &cornerBox()
    {
        static const BoxContact b(Eigen::Vector3d(330.0, 20.0, -300.0), Eigen::Vector3d(440.0, 130.0, -kRadius - 3.0));
        return b;
    }

    CosseratRod makeLShape()
    {
        std::vector<Eigen::Vector3d> nodes;
        for (int i = 0; i < 15; ++i)
            nodes.emplace_back(20.0 * i, 0.0, 0.0);
        for (int i = 0; i < 12; ++i)
        {
            const double a = 0.5 * M_PI * i / 12;
            nodes.emplace_back(300.0 + 150.0 * std::sin(a), 150.0 * (1.0 - std::cos(a)), 0.0);
        }
        for (int i = 0; i <= 15; ++i)
            nodes.emplace_back(450.0, 150.0 + 20.0 * i, 0.0);
        CenterLine line = CenterLine::fromPolyline(nodes);
        line.startTangent = Eigen::Vector3d::UnitX();
        line.endTangent = Eigen::Vector3d::UnitY();
        RodProperties p;
        p.bendingStiffness = 0.48;
        p.massPerLength = 0.49;
        p.radius = kRadius;
        CosseratRod rod(line, p, true);
        rod.setContactField(&cornerBox());
        return rod;
    }

    double cornerPhi(const Eigen::Vector3d &p)
    {
        const double d = std::max(0.0, cornerBox().query(p).distance - kRadius);
        return 1.0 / (1.0 + d * d);
    }

    NelderMeadOptions nelderMeadOptions()
    {
        NelderMeadOptions options;
        options.xTolerance = 1e-3;
        options.fTolerance = 1e-6;
        options.maxEvaluations = 150;
        return options;
    }

    IpoptOptions ipoptOptions()
    {
        IpoptOptions options;
        options.finiteDifferenceStep = 1e-4;
        options.tolerance = 1e-5;
        options.acceptableTolerance = 1e-3;
        options.maxIterations = 40;
        options.maxEvaluations = 400;
        return options;
    }

    double phi(const Eigen::Vector3d &p)
    {
        const double d = std::max(0.0, box().query(p).distance - kRadius);
        return 1.0 / (1.0 + d * d);
    }

    void report(benchmark::State &state, const RefinementResult &r)
    {
        state.counters["evaluations"] = r.evaluations;
        state.counters["inner_solves"] = r.innerSolves;
        state.counters["f_before"] = r.before.f;
        state.counters["f_after"] = r.after.f;
        state.counters["clearance_before_mm"] = r.before.minClearance;
        state.counters["clearance_after_mm"] = r.after.minClearance;
        state.counters["lambda"] = r.after.x[0];
        state.counters["feasible"] = r.after.feasible ? 1.0 : 0.0;
        state.counters["ms_per_solve"] = 1e3 * r.seconds / std::max(1, r.innerSolves);
        int converged = 0;
        for (const RefinementStage &stage : r.stages)
            converged += stage.minimizer.termination == Termination::Converged ? 1 : 0;
        state.counters["stages_converged"] = converged;
    }

    void BM_RefineNelderMead(benchmark::State &state)
    {
        RefinementResult last;
        for (auto _ : state)
        {
            CosseratRod rod = makeRod(static_cast<int>(state.range(0)));
            LocalRefiner refiner(rod, phi);
            NelderMead minimizer(nelderMeadOptions());
            last = refiner.refine(minimizer, RefinementWeights{1.0, 1.0, 1.0});
        }
        report(state, last);
    }
    BENCHMARK(BM_RefineNelderMead)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);

    void BM_RefineIpopt(benchmark::State &state)
    {
        RefinementResult last;
        for (auto _ : state)
        {
            CosseratRod rod = makeRod(static_cast<int>(state.range(0)));
            LocalRefiner refiner(rod, phi);
            IpoptMinimizer minimizer(ipoptOptions());
            last = refiner.refine(minimizer, RefinementWeights{1.0, 1.0, 1.0});
        }
        report(state, last);
    }
    BENCHMARK(BM_RefineIpopt)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);
    void refineLShape(benchmark::State &state, Minimizer &minimizer)
    {
        RefinementResult last;
        for (auto _ : state)
        {
            CosseratRod rod = makeLShape();
            LocalRefinerOptions options;
            options.minBendRadius = 60.0;
            options.twistLimit = 0.5 * M_PI;
            LocalRefiner refiner(rod, cornerPhi, options);
            last = refiner.refine(minimizer, RefinementWeights{1.0, 1.0, 1.0});
        }
        report(state, last);
        state.counters["twist_start"] = last.after.x[1];
        state.counters["twist_goal"] = last.after.x[2];
    }

    void BM_RefineLShapeNelderMead(benchmark::State &state)
    {
        NelderMead minimizer(nelderMeadOptions());
        refineLShape(state, minimizer);
    }
    BENCHMARK(BM_RefineLShapeNelderMead)->Unit(benchmark::kMillisecond);

    void BM_RefineLShapeIpopt(benchmark::State &state)
    {
        IpoptMinimizer minimizer(ipoptOptions());
        refineLShape(state, minimizer);
    }
    BENCHMARK(BM_RefineLShapeIpopt)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
