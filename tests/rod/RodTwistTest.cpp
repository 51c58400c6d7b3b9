// Torsional buckling of a clamped–clamped rod: T·L/EI = 8.9868 (root of tan(x/2) = x/2).


#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include "RodTestSupport.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"

using namespace flexroute;

namespace
{
    constexpr double kCritical = 8.9868;

    struct TwistOutcome
    {
        double torqueRatio;        // T L / EI at the clamp of the equilibrium
        double smallestPivot;      // of the straight state's Hessian LDLT (< 0: unstable)
        double lateral;            // largest lateral deviation after a perturbed re-solve [L]
        double energyDrop;         // energy of the straight state − that of the re-solved state [J]
    };

    TwistOutcome twistTo(double ratio)
    {
        // L = 1 m, EI = 1, GJ = EI/1.3, no gravity; a moderate EA (1e4 EI/L²) lets the fixed ends allow
        // a visible post-buckling amplitude without changing the critical twist (no axial force before
        // buckling).
        RodProperties properties = test::beamProperties(1.0, 0.0, 1.0);
        properties.axialStiffness = 1.0e4;
        CosseratRod rod(test::straightLine(1000.0, 100), properties, false);
        const double gj = rod.torsionalStiffness();
        rod.setTwist(CosseratRod::End::Goal, ratio * rod.bendingStiffness() / gj);  // τ = T L / GJ
        TwistOutcome outcome{};
        // The straight, uniformly twisted start: its stability from the inertia of the Hessian.
        const RodState straight = rod.initialState();
        Eigen::VectorXd gradient;
        BandedHessian hessian(rod.freeBlockCount());
        const double straightEnergy = rod.assemble(straight, 1.0, gradient, &hessian);
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt(hessian.lower());
        outcome.smallestPivot = ldlt.vectorD().minCoeff();
        // A cold solve starts there; past the critical twist it must leave the unstable branch.
        EquilibriumSolver solver;
        const SolveReport report = solver.solve(rod);
        EXPECT_TRUE(report.converged()) << report.message;
        outcome.torqueRatio = 1e-3 * rod.results().start.moment.norm() / rod.bendingStiffness();  // T [N m] L [m] / EI
        for (const Eigen::Vector3d &p : rod.state().positions)
            outcome.lateral = std::max(outcome.lateral, 1e-3 * p.tail<2>().norm());  // [L]
        outcome.energyDrop = 1e-3 * (straightEnergy - rod.energy(rod.state()));  // N mm -> J
        return outcome;
    }
}  // namespace

TEST(RodTwist, BelowTheCriticalTwistTheRodStaysStraight)
{
    const TwistOutcome outcome = twistTo(0.97 * kCritical);
    // The sin-form twist carries T = (GJ/h) sin θ, θ²/6 ≈ 0.2 % below GJ τ/L at 100 elements.
    EXPECT_NEAR(outcome.torqueRatio, 0.97 * kCritical, 3e-3 * kCritical);
    EXPECT_GT(outcome.smallestPivot, 0.0);
    EXPECT_LT(outcome.lateral, 1e-7);
    EXPECT_NEAR(outcome.energyDrop, 0.0, 1e-5);  // only the start's O(h²) mismatch at the clamps
}

TEST(RodTwist, AboveTheCriticalTwistTheRodBuckles)
{
    const TwistOutcome outcome = twistTo(1.03 * kCritical);
    EXPECT_LT(outcome.smallestPivot, 0.0);
    EXPECT_GT(outcome.lateral, 2e-3);  // fixed ends: stretching limits the post-buckling amplitude
    EXPECT_GT(outcome.energyDrop, 0.0);
}
