// The discrete rod against independent solutions of the continuous Cosserat rod (RodShootingSupport.h:
// RK4 shooting written for these tests): the issue's planar level span of an extensible, shearable
// EPDM hose, and 3D clamped–clamped heavy spans with clamps out of plane and an end twist, with the
// discretisation error's order and the clamp reactions.

#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "RodShootingSupport.h"
#include "RodTestSupport.h"
#include "flexroute/common/Constants.h"
#include "flexroute/materials/MaterialPresets.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"

using namespace flexroute;

namespace
{
    constexpr double kGravity = 9.81;

    /** The issue's hose: EPDM (E 5 MPa, ν 0.49, 1200 kg/m³), solid, r = 5 mm. */
    RodProperties epdmHose()
    {
        return RodProperties::fromMaterial(materialPreset("epdm-hose").material, CircularSection{5.0, 0.0});
    }

    test::ShootingRod shootingRodOf(const RodProperties &p, double lengthMm)
    {
        test::ShootingRod rod;
        rod.length = 1e-3 * lengthMm;
        rod.bending = p.bendingStiffness;
        rod.torsion = p.effectiveTorsionalStiffness();
        rod.axial = p.effectiveAxialStiffness();
        rod.shear = p.effectiveShearStiffness();
        rod.load = Eigen::Vector3d(0.0, 0.0, -p.massPerLength * kGravity);
        return rod;
    }

    /** Sag [mm] of the planar level span (clamps at the same height, span = rest length) by shooting
        from the midspan, where symmetry gives θ = 0 and no vertical force (the half span keeps the
        shooting well conditioned: the bending boundary layer sqrt(EI/T) is 1/10 of the span). The
        unknowns are the tension and the midspan moment; the end must be level and at the half span. */
    double shootingLevelSag(const RodProperties &p, double lengthMm)
    {
        test::ShootingRod rod = shootingRodOf(p, lengthMm);
        rod.length *= 0.5;
        rod.steps /= 2;
        using Vector2 = Eigen::Matrix<double, 2, 1>;
        using State = Eigen::Matrix<double, 6, 1>;
        auto start = [&](const Vector2 &x) {
            State y;
            y << 0.0, 0.0, 0.0, x[0], 0.0, x[1];
            return y;
        };
        auto ends = [&](const Vector2 &x) {
            const State end = test::integratePlanar(rod, start(x)).back();
            return Vector2((end[0] - rod.length) / rod.length, end[2]);
        };
        // Guess: the extensible string's tension T = q D² / (8 δ) with δ³ = 3 q D⁴ / (64 EA), and its
        // midspan curvature q / T as moment EI q / T.
        const double q = p.massPerLength * kGravity;
        const double span = 2.0 * rod.length;
        const double sag = std::cbrt(3.0 * q * std::pow(span, 4) / (64.0 * rod.axial));
        const double tension = q * span * span / (8.0 * sag);
        Vector2 x(tension, rod.bending * q / tension);
        const double residual = test::newtonSolve<2>(ends, x, Vector2(q * span, q * span * span));
        EXPECT_LT(residual, 1e-11);
        return 1e3 * test::integratePlanar(rod, start(x)).back()[1];  // the end's height above midspan
    }

    double rodLevelSag(const RodProperties &p, double lengthMm, int elements)
    {
        CosseratRod rod(test::straightLine(lengthMm, elements), p, false);
        EquilibriumSolver solver;
        const SolveReport report = solver.solve(rod);
        EXPECT_TRUE(report.converged()) << report.message;
        double sag = 0.0;
        for (const Eigen::Vector3d &x : rod.state().positions)
            sag = std::max(sag, -x.z());
        return sag;
    }

    /** A 3D heavy span: clamps 480 mm apart along x, tangents turned ±30° out of the x–z plane (yaw),
        d1 up, the goal frame rolled by \e goalRoll; rest length 600 mm, straight rest shape. */
    struct Span
    {
        double length{600.0};
        Eigen::Vector3d start{Eigen::Vector3d::Zero()};
        Eigen::Vector3d end{480.0, 0.0, 0.0};
        Eigen::Vector3d startTangent{std::cos(kPi / 6.0), std::sin(kPi / 6.0), 0.0};
        Eigen::Vector3d endTangent{std::cos(kPi / 6.0), -std::sin(kPi / 6.0), 0.0};
        double goalRoll{0.0};

        Eigen::Quaterniond startFrame() const { return test::frameAlong(startTangent, Eigen::Vector3d::UnitZ()); }
        Eigen::Quaterniond endFrame() const { return test::frameAlong(endTangent, Eigen::Vector3d::UnitZ(), goalRoll); }
    };

    CosseratRod spanRod(const Span &span, const RodProperties &p, int elements)
    {
        CosseratRod rod(CenterLine::between(span.start, span.startTangent, span.end, span.endTangent, span.length, elements),
                        p, false);
        rod.setClampPose(CosseratRod::End::Start, span.start, span.startFrame());
        rod.setClampPose(CosseratRod::End::Goal, span.end, span.endFrame());
        return rod;
    }

    struct SpanReference
    {
        std::vector<test::SpatialState> path;
        double residual{0.0};
        int steps{0};
    };

    /** The span by shooting, from a guess 20 % off the rod's own clamp reaction (the BVP decides). */
    SpanReference shootSpan(const Span &span, const RodProperties &p)
    {
        CosseratRod guessRod = spanRod(span, p, 50);
        EquilibriumSolver solver;
        EXPECT_TRUE(solver.solve(guessRod).converged());
        const RodResults guessResults = guessRod.results();
        Eigen::Matrix<double, 6, 1> guess;
        guess.head<3>() = -0.8 * guessResults.start.force;               // n(0) = − clamp force [N]
        guess.tail<3>() = -0.8 * 1e-3 * guessResults.start.moment;       // m(0) = − clamp moment [N m]
        SpanReference reference;
        test::ShootingRod rod = shootingRodOf(p, span.length);
        reference.steps = rod.steps;
        reference.path = test::solveClampedSpatial(rod, 1e-3 * span.start, span.startFrame(), 1e-3 * span.end,
                                                   span.endFrame(), guess, reference.residual);
        return reference;
    }

    /** Largest node distance [mm] between the rod with \e elements and the reference, over L. */
    double spanError(const Span &span, const RodProperties &p, const SpanReference &reference, int elements,
                     RodResults *resultsOut = nullptr)
    {
        CosseratRod rod = spanRod(span, p, elements);
        EquilibriumSolver solver;
        const SolveReport report = solver.solve(rod);
        EXPECT_TRUE(report.converged()) << report.message;
        const RodResults results = rod.results();
        if (resultsOut)
            *resultsOut = results;
        double worst = 0.0;
        for (int i = 0; i <= elements; ++i)
        {
            const Eigen::Vector3d exact = 1e3 * reference.path[i * reference.steps / elements].head<3>();
            worst = std::max(worst, (results.nodes[i].position - exact).norm());
        }
        return worst / span.length;
    }
}  // namespace

TEST(RodReference, LevelSpanOfTheIssuesEpdmHoseMatchesThePlanarReissnerShooting)
{
    // 400 mm of solid EPDM hose (EI 2.45e-3 N m², EA 393 N) clamped level 400 mm apart: the issue
    // measured 11.31 mm with its own planar extensible BVP. Extension and shear matter here: with
    // EA → ∞ the span could not sag at all.
    const RodProperties p = epdmHose();
    ASSERT_NEAR(p.bendingStiffness, 2.454e-3, 1e-6);
    ASSERT_NEAR(*p.axialStiffness, 392.7, 0.1);
    const double reference = shootingLevelSag(p, 400.0);
    EXPECT_NEAR(reference, 11.31, 0.015);
    const double s100 = rodLevelSag(p, 400.0, 100);
    const double s200 = rodLevelSag(p, 400.0, 200);
    std::cout << "[level span] shooting " << reference << " mm, rod N=100 " << s100 << ", N=200 " << s200 << " mm"
              << std::endl;
    EXPECT_NEAR(s200, reference, 2e-4 * reference);
    // Second order: the error falls ~4× per halving of h.
    EXPECT_NEAR(std::abs(s100 - reference) / std::abs(s200 - reference), 4.0, 0.6);
}

TEST(RodReference, HeavySpanWithClampsOutOfPlaneMatchesThe3DShooting)
{
    const Span span;
    const RodProperties p = epdmHose();
    const SpanReference reference = shootSpan(span, p);
    ASSERT_LT(reference.residual, 1e-10);
    RodResults results;
    const double e25 = spanError(span, p, reference, 25);
    const double e50 = spanError(span, p, reference, 50);
    const double e100 = spanError(span, p, reference, 100);
    const double e200 = spanError(span, p, reference, 200, &results);
    std::cout << "[heavy 3D span] node error / L at N=25..200: " << e25 << ", " << e50 << ", " << e100 << ", " << e200
              << std::endl;
    EXPECT_LT(e200, 5e-5) << "node error / L";
    EXPECT_NEAR(e25 / e50, 4.0, 0.8);
    EXPECT_NEAR(e50 / e100, 4.0, 0.8);
    EXPECT_NEAR(e100 / e200, 4.0, 0.8);
    // Clamp reactions: n(0) = − force, m(0) = − moment.
    const Eigen::Vector3d n0 = reference.path.front().segment<3>(7);
    const Eigen::Vector3d m0 = 1e3 * reference.path.front().segment<3>(10);
    EXPECT_LT((results.start.force + n0).norm(), 1e-3 * n0.norm());
    EXPECT_LT((results.start.moment + m0).norm(), 1e-3 * m0.norm());
    // The sag is large: a heavy, soft hose (α = qL³/EI ≈ 80).
    double sag = 0.0;
    for (const NodeResult &node : results.nodes)
        sag = std::max(sag, -node.position.z());
    EXPECT_GT(sag, 100.0);
}

TEST(RodReference, TwistedStiffSpanMatchesThe3DShooting)
{
    // Steel brake line 4.76 × 0.7 mm (EI 3.8 N m², EA L²/EI ≈ 6e5) with the goal clamp rolled by 90°.
    Span span;
    span.goalRoll = kPi / 2.0;
    const RodProperties p =
        RodProperties::fromMaterial(materialPreset("steel-brake-line").material, CircularSection{2.38, 1.68});
    const SpanReference reference = shootSpan(span, p);
    ASSERT_LT(reference.residual, 1e-10);
    RodResults results;
    const double e100 = spanError(span, p, reference, 100);
    const double e200 = spanError(span, p, reference, 200, &results);
    std::cout << "[twisted steel span] node error / L at N=100, 200: " << e100 << ", " << e200 << std::endl;
    EXPECT_LT(e200, 3e-5) << "node error / L";
    EXPECT_NEAR(e100 / e200, 4.0, 0.8);
    const Eigen::Vector3d m0 = 1e3 * reference.path.front().segment<3>(10);
    EXPECT_LT((results.start.moment + m0).norm(), 1e-3 * m0.norm());
}
