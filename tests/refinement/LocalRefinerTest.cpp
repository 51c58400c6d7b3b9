// LocalRefiner (paper §4.2–4.3) on an analytic set-up: a straight EPDM-like hose clamped at both
// ends over a box whose top lies just below the unloaded hose, so that sagging rests on it.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "flexroute/rod/BoxContact.h"
#include "flexroute/rod/CenterLine.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"
#include "flexroute/optimizers/IpoptMinimizer.h"
#include "flexroute/refinement/LocalRefiner.h"
#include "flexroute/optimizers/NelderMead.h"
#include "flexroute/common/Errors.h"

#include "RefinementTestSupport.h"
#include "rod/RodTestSupport.h"

namespace flexroute
{
    namespace
    {

        struct HoseOverBox
        {
            CosseratRod rod;
            explicit HoseOverBox(RodProperties properties = test::hose(test::kHoseRadius))
              : rod(test::straightSpan(40), properties, true)
            {
                rod.setContactField(&test::boxBelow());
            }
        };

        /** The hose with a steel-braid reinforcement: EA = 1.2e6 N (GA follows), so that a 4.5 %
            shorter rest length tensions it (54 kN) straight; with the solid section's default EA of
            6.5 kN the same stretch sags 1 mm and would touch the box. */
        RodProperties braidedHose()
        {
            RodProperties properties = test::hose(test::kHoseRadius);
            properties.axialStiffness = 1.2e6;
            return properties;
        }

        void expectRefined(const RefinementResult &result)
        {
            // q rests on the box: sagging made contact.
            ASSERT_TRUE(result.before.converged);
            EXPECT_LT(result.before.minClearance, 0.0);
            EXPECT_GT(result.before.contactEnergy, 0.0);
            EXPECT_FALSE(result.before.feasible);
            // q* is clear of it.
            ASSERT_TRUE(result.after.converged);
            EXPECT_TRUE(result.after.feasible) << "min clearance " << result.after.minClearance;
            EXPECT_GE(result.after.minClearance, 0.0);
            EXPECT_EQ(result.after.contactEnergy, 0.0);
            EXPECT_LE(result.after.parts.clearanceIntegral, result.before.parts.clearanceIntegral);
            ASSERT_EQ(result.stages.size(), 3u);
            EXPECT_DOUBLE_EQ(result.stages.back().gravityFactor, 1.0);
            EXPECT_GT(result.innerSolves, 0);
            // Cached repeats are not solved again; Ipopt may ask for g alone at a point.
            EXPECT_LE(result.innerSolves, 2 * result.evaluations + 1);
            EXPECT_LT(result.after.x[0], 1.0);  // tension lifts the hose: λ < 1
        }
    }  // namespace

    TEST(LocalRefinerTest, ObjectivePartsMatchHandValuesOnAnUnloadedArc)
    {
        // A preformed quarter circle of radius 100 mm without gravity stays at rest: length π/2·100,
        // curvature 1/100 everywhere, so with r_min = 150 the violation is (100 − 150)² · length.
        std::vector<Eigen::Vector3d> nodes;
        const int n = 60;
        for (int i = 0; i <= n; ++i)
        {
            const double a = 0.5 * M_PI * i / n;
            nodes.emplace_back(100.0 * std::sin(a), 100.0 * (1.0 - std::cos(a)), 0.0);
        }
        CenterLine line = CenterLine::fromPolyline(nodes);
        line.startTangent = Eigen::Vector3d::UnitX();
        line.endTangent = Eigen::Vector3d::UnitY();
        CosseratRod rod(line, test::hose(test::kHoseRadius), true);
        rod.setGravity(Eigen::Vector3d::Zero());
        EquilibriumSolver solver;
        ASSERT_TRUE(solver.solve(rod).converged());
        LocalRefinerOptions options;
        options.minBendRadius = 150.0;
        LocalRefiner refiner(rod, [](const Eigen::Vector3d &) { return 0.5; }, options);
        const ObjectiveParts parts = refiner.objectiveParts(rod.results());
        const double length = 0.5 * M_PI * 100.0;
        EXPECT_NEAR(parts.length, length, 1e-3 * length);
        EXPECT_NEAR(parts.clearanceIntegral, 0.5 * length, 1e-3 * length);
        EXPECT_NEAR(parts.bendViolation, 2500.0 * length, 0.02 * 2500.0 * length);
    }

    TEST(LocalRefinerTest, NelderMeadLiftsTheHoseOffTheBox)
    {
        HoseOverBox setup;
        LocalRefinerOptions options;
        LocalRefiner refiner(setup.rod, test::boxClearanceCost, options);
        NelderMeadOptions nm;
        nm.xTolerance = 1e-3;
        nm.fTolerance = 1e-6;
        nm.maxEvaluations = 150;
        NelderMead minimizer(nm);
        const RefinementResult result = refiner.refine(minimizer, RefinementWeights{1.0, 1.0, 1.0});
        expectRefined(result);
        EXPECT_EQ(result.optimizer, "nelder-mead");
        // q, one solve per new point, q* at full g, and for each later gravity stage the comparison
        // of the previous optimum with the start design (at most two solves outside the optimiser).
        EXPECT_LE(result.innerSolves, result.evaluations + 2 + 2 * (options.gravityStages - 1));
        EXPECT_LT(result.after.f, result.before.f);
        // The rod is left in q(x*).
        EXPECT_DOUBLE_EQ(setup.rod.lengthScale(), result.after.x[0]);
        EXPECT_DOUBLE_EQ(setup.rod.results().minClearance, result.after.minClearance);
        EXPECT_TRUE(setup.rod.gravity().isApprox(Eigen::Vector3d(0.0, 0.0, -9.81)));
        EXPECT_DOUBLE_EQ(result.stages[0].gravityFactor, 1.0 / 3.0);
        EXPECT_DOUBLE_EQ(result.stages[1].gravityFactor, 2.0 / 3.0);
        // The same refinement again gives the same answer bit for bit.
        HoseOverBox again;
        LocalRefiner second(again.rod, test::boxClearanceCost, options);
        const RefinementResult repeat = second.refine(minimizer, RefinementWeights{1.0, 1.0, 1.0});
        EXPECT_TRUE(repeat.after.x == result.after.x);
        EXPECT_EQ(repeat.after.f, result.after.f);
        EXPECT_EQ(repeat.innerSolves, result.innerSolves);
    }

    TEST(LocalRefinerTest, IpoptLiftsTheHoseOffTheBoxWithConstraints)
    {
        HoseOverBox setup;
        LocalRefinerOptions options;
        LocalRefiner refiner(setup.rod, test::boxClearanceCost, options);
        IpoptOptions ip;
        ip.finiteDifferenceStep = 1e-4;
        ip.tolerance = 1e-5;
        ip.acceptableTolerance = 1e-3;
        ip.maxIterations = 40;
        ip.maxEvaluations = 400;
        IpoptMinimizer minimizer(ip);
        const RefinementResult result = refiner.refine(minimizer, RefinementWeights{1.0, 1.0, 1.0});
        expectRefined(result);
        EXPECT_EQ(result.optimizer, "ipopt");
        // One bend and one clearance constraint per node (41 nodes); every clearance one holds.
        const Eigen::VectorXd &g = result.stages.back().minimizer.g;
        ASSERT_EQ(g.size(), 2 * 41);
        EXPECT_GE(g.tail(41).minCoeff(), -1e-6);
        EXPECT_NEAR(g.tail(41).minCoeff() * test::kHoseRadius,
                    std::min(10.0 * test::kHoseRadius, result.after.minClearance), 1e-9);
    }

    TEST(LocalRefinerTest, IpoptDerivativeTestPassesOnTheRefinementObjective)
    {
        // Ipopt's checker (forward differences of warm-started solves) against our central
        // differences, for f and both KS constraints, at the start design with the hose on the box.
        // φ without the clamp at d = 0 keeps f smooth through the contact (the clamped φ has a kink
        // where a node starts to penetrate, which the checker rightly flags).
        HoseOverBox setup;
        LocalRefinerOptions options;
        options.gravityStages = 1;
        options.aggregateConstraints = true;
        const auto smoothCost = [](const Eigen::Vector3d &p) {
            const double d = test::boxBelow().query(p).distance - test::kHoseRadius;
            return 1.0 / (1.0 + d * d);
        };
        LocalRefiner refiner(setup.rod, smoothCost, options);
        IpoptOptions ip;
        ip.finiteDifferenceStep = 1e-4;
        ip.derivativeTest = true;
        ip.derivativeTestPerturbation = 1e-6;
        ip.derivativeTestTolerance = 1e-3;
        ip.maxIterations = 0;
        IpoptMinimizer minimizer(ip);
        const RefinementResult result = refiner.refine(minimizer, RefinementWeights{1.0, 1.0, 1.0});
        ASSERT_EQ(result.stages.size(), 1u);
        EXPECT_EQ(result.stages[0].minimizer.derivativeTestErrors, 0) << result.stages[0].minimizer.message;
    }

    TEST(LocalRefinerTest, IpoptDerivativeTestPassesOnTheNodeConstraintsOfAClearHose)
    {
        // One bend and one clearance constraint per node: smooth wherever no node is in contact (the
        // contact penalty bends the node clearances sharply, see docs/refinement.md). At λ = 0.955
        // the tensioned (braided) hose hangs clear of the box; the checker compares f and all 82 constraints.
        HoseOverBox setup(braidedHose());
        setup.rod.setLengthScale(0.955);
        LocalRefinerOptions options;
        options.gravityStages = 1;
        options.minBendRadius = 100.0;
        options.clearanceMargin = 0.25;
        LocalRefiner refiner(setup.rod, test::boxClearanceCost, options);
        IpoptOptions ip;
        ip.finiteDifferenceStep = 1e-4;
        ip.derivativeTest = true;
        ip.derivativeTestPerturbation = 1e-6;
        ip.derivativeTestTolerance = 1e-3;
        ip.maxIterations = 0;
        IpoptMinimizer minimizer(ip);
        const RefinementResult result = refiner.refine(minimizer, RefinementWeights{1.0, 1.0, 1.0});
        ASSERT_TRUE(result.before.converged);
        EXPECT_GT(result.before.minClearance, options.clearanceMargin);
        EXPECT_EQ(result.before.contactEnergy, 0.0);
        ASSERT_EQ(result.stages.size(), 1u);
        EXPECT_EQ(result.stages[0].minimizer.g.size(), 2 * 41);
        EXPECT_EQ(result.stages[0].minimizer.derivativeTestErrors, 0) << result.stages[0].minimizer.message;
    }

    TEST(LocalRefinerTest, TwistsTiltAnLShapedHoseOffABoxWithBothOptimizers)
    {
        // A preformed horizontal L (300 mm along +x, a 90° arc of radius 150 mm about +z, 300 mm along
        // +y) sags at its corner onto a box 3 mm below it. Here the twists matter: turning the clamps
        // tilts the preformed L; both optimisers must end feasible (r_min = 60 mm) and agree.
        std::vector<Eigen::Vector3d> nodes;
        const int perLine = 15, perArc = 12;
        for (int i = 0; i < perLine; ++i)
            nodes.emplace_back(300.0 * i / perLine, 0.0, 0.0);
        for (int i = 0; i < perArc; ++i)
        {
            const double a = 0.5 * M_PI * i / perArc;
            nodes.emplace_back(300.0 + 150.0 * std::sin(a), 150.0 * (1.0 - std::cos(a)), 0.0);
        }
        for (int i = 0; i <= perLine; ++i)
            nodes.emplace_back(450.0, 150.0 + 300.0 * i / perLine, 0.0);
        CenterLine line = CenterLine::fromPolyline(nodes);
        line.startTangent = Eigen::Vector3d::UnitX();
        line.endTangent = Eigen::Vector3d::UnitY();
        static const BoxContact corner(Eigen::Vector3d(330.0, 20.0, -300.0),
                                       Eigen::Vector3d(440.0, 130.0, -test::kHoseRadius - 3.0));
        const auto phi = [](const Eigen::Vector3d &p) {
            const double d = std::max(0.0, corner.query(p).distance - test::kHoseRadius);
            return 1.0 / (1.0 + d * d);
        };
        LocalRefinerOptions options;
        options.minBendRadius = 60.0;
        options.twistLimit = 0.5 * M_PI;

        NelderMeadOptions nm;
        nm.xTolerance = 1e-3;
        nm.fTolerance = 1e-6;
        nm.maxEvaluations = 150;
        NelderMead nelderMead(nm);
        IpoptOptions ip;
        ip.finiteDifferenceStep = 1e-4;
        ip.tolerance = 1e-5;
        ip.acceptableTolerance = 1e-3;
        ip.maxIterations = 40;
        ip.maxEvaluations = 400;
        IpoptMinimizer ipopt(ip);

        std::vector<RefinementResult> results;
        for (Minimizer *minimizer : {static_cast<Minimizer *>(&nelderMead), static_cast<Minimizer *>(&ipopt)})
        {
            CosseratRod rod(line, test::hose(test::kHoseRadius), true);
            rod.setContactField(&corner);
            LocalRefiner refiner(rod, phi, options);
            results.push_back(refiner.refine(*minimizer, RefinementWeights{1.0, 1.0, 1.0}));
        }
        for (const RefinementResult &r : results)
        {
            SCOPED_TRACE(r.optimizer);
            EXPECT_LT(r.before.minClearance, 0.0);
            EXPECT_FALSE(r.before.feasible);
            EXPECT_TRUE(r.after.feasible) << "clearance " << r.after.minClearance << " bend radius "
                                          << r.after.minBendRadius;
            EXPECT_GT(r.after.minClearance, 0.0);
            EXPECT_GE(r.after.minBendRadius, 60.0);
            EXPECT_GT(std::abs(r.after.x[1]), 0.1);  // the twists were used
            EXPECT_GT(std::abs(r.after.x[2]), 0.1);
            EXPECT_LT(r.after.f, r.before.f);
            EXPECT_EQ(r.failedSolves, 0);
            for (const RefinementStage &stage : r.stages)
                EXPECT_EQ(stage.minimizer.termination, Termination::Converged) << stage.minimizer.message;
        }
        EXPECT_NEAR(results[0].after.f, results[1].after.f, 1e-3 * results[0].after.f);
    }

    TEST(LocalRefinerTest, RejectsInvalidSettings)
    {
        HoseOverBox setup;
        LocalRefinerOptions options;
        options.lengthScaleLower = 0.3;
        EXPECT_THROW(LocalRefiner(setup.rod, test::boxClearanceCost, options), InvalidArgument);
        options = LocalRefinerOptions{};
        options.gravityStages = 0;
        EXPECT_THROW(LocalRefiner(setup.rod, test::boxClearanceCost, options), InvalidArgument);
        options = LocalRefinerOptions{};
        options.clearanceMargin = -0.1;
        EXPECT_THROW(LocalRefiner(setup.rod, test::boxClearanceCost, options), InvalidArgument);
        options = LocalRefinerOptions{};
        options.bendRadiusSlack = 1.0;
        EXPECT_THROW(LocalRefiner(setup.rod, test::boxClearanceCost, options), InvalidArgument);
        LocalRefiner refiner(setup.rod, test::boxClearanceCost);
        NelderMead minimizer;
        EXPECT_THROW(refiner.refine(minimizer, RefinementWeights{-1.0, 0.0, 0.0}), InvalidArgument);
        HoseOverBox loose;
        loose.rod.setClamped(CosseratRod::End::Goal, false);
        EXPECT_THROW(LocalRefiner(loose.rod, test::boxClearanceCost), InvalidArgument);
        EXPECT_THROW(refiner.addVariable(LocalRefiner::Variable{"bad", 1.0, 0.0, 1.0, nullptr, nullptr}),
                     InvalidArgument);
    }
}  // namespace flexroute
