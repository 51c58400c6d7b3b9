// Contact: a rod resting on a box carries its weight in contact with the Hertz penetration;
// global force balance (reactions + contact + weight = 0).

#include <gtest/gtest.h>

#include "RodTestSupport.h"
#include "flexroute/rod/BoxContact.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"
#include "flexroute/rod/HalfSpaceContact.h"

using namespace flexroute;

namespace
{
    void expectForceBalance(const RodResults &results)
    {
        const Eigen::Vector3d imbalance = results.start.force + results.end.force + results.totalContactForce + results.weight;
        EXPECT_LT(imbalance.norm(), 1e-6 * results.weight.norm())
            << "reactions " << (results.start.force + results.end.force).transpose() << " contact "
            << results.totalContactForce.transpose() << " weight " << results.weight.transpose();
    }
}  // namespace

TEST(RodContact, RodRestingOnABoxCarriesItsWeightWithTheHertzPenetration)
{
    // A straight 1 m hose clamped at both ends with its surface touching the top of a long box.
    CenterLine line = test::straightLine(1000.0, 100);
    for (Eigen::Vector3d &p : line.nodes)
        p.z() = 5.0;  // centre-line one radius above the top face z = 0
    const BoxContact box(Eigen::Vector3d(-100.0, -50.0, -100.0), Eigen::Vector3d(1100.0, 50.0, 0.0));
    CosseratRod rod(line, test::hose(5.0), false);
    rod.setContactField(&box);
    EquilibriumSolver solver;
    const SolveReport report = solver.solve(rod);
    ASSERT_TRUE(report.converged()) << report.message;
    const RodResults results = rod.results();
    expectForceBalance(results);
    const double weight = results.weight.norm();
    EXPECT_NEAR(weight, 0.49 * 1.0 * 9.81, 1e-12);
    // Away from the clamps the box carries the weight; the clamps only the end cells.
    // (A clamp held one penetration depth above the contact level lifts a bending boundary layer of
    // length ~ (EI/k)^{1/4} ≈ 6 cm: about 10 % of the weight here.)
    EXPECT_GT(results.totalContactForce.z(), 0.8 * weight);
    EXPECT_LT(results.totalContactForce.head<2>().norm(), 1e-9 * weight);
    // Per unit length: (5/2) K^C d^{3/2} = q, so d = (q / (2.5 K^C))^{2/3} (1 % of the radius by default).
    const double q = 0.49 * 9.81;
    const double depth = std::pow(q / (2.5 * rod.contactStiffness()), 2.0 / 3.0) * 1000.0;  // mm
    EXPECT_NEAR(depth, 0.05, 1e-9);
    EXPECT_NEAR(results.nodes[50].clearance, -depth, 0.01 * depth);
    EXPECT_NEAR(results.nodes[50].contactForce.z(), q * 0.01, 1e-3 * q * 0.01);
    EXPECT_GT(results.contactEnergy, 0.0);
    EXPECT_NEAR(results.contactEnergy, report.energy.contact, 1e-15);
}

TEST(RodContact, ForceBalanceHoldsForASaggingRodTouchingAnInclinedFloor)
{
    // A 3D preformed hose (line, bend up and sideways, line) sagging onto an inclined floor 15 mm
    // below its start: reactions + contact balance the weight.
    const CenterLine line = test::sampledCurve({test::line(200.0), test::arc(150.0, 100.0, Eigen::Vector3d(0.0, -0.6, 0.8)),
                                                test::line(250.0)},
                                               Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 80);
    const HalfSpaceContact floor(Eigen::Vector3d(0.0, 0.0, -15.0), Eigen::Vector3d(0.0, 0.1, 1.0));
    RodProperties properties = test::hose(5.0);
    properties.bendingStiffness = 0.01;  // α = qL³/EI ≈ 100: it sags onto the floor
    CosseratRod rod(line, properties, true);
    rod.setContactField(&floor);
    EquilibriumSolver solver;
    const SolveReport report = solver.solve(rod);
    ASSERT_TRUE(report.converged()) << report.message;
    const RodResults results = rod.results();
    ASSERT_GT(results.totalContactForce.norm(), 0.1 * results.weight.norm());  // it does touch
    expectForceBalance(results);
    // The floor pushes along its normal only (frictionless).
    EXPECT_LT(results.totalContactForce.cross(Eigen::Vector3d(0.0, 0.1, 1.0)).norm(), 1e-9 * results.weight.norm());
}

TEST(RodContact, ForceBalanceHoldsWithoutContact)
{
    CosseratRod rod(test::straightLine(600.0, 60), test::hose(5.0), false);
    rod.setTwist(CosseratRod::End::Goal, 0.7);
    EquilibriumSolver solver;
    const SolveReport report = solver.solve(rod);
    ASSERT_TRUE(report.converged()) << report.message;
    const RodResults results = rod.results();
    expectForceBalance(results);
    // Symmetric clamps share the weight equally.
    EXPECT_NEAR(results.start.force.z(), -0.5 * results.weight.z(), 1e-6 * results.weight.norm());
}
