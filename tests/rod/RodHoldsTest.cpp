// Holds: an interior clamp splits a rod into two independent spans (against two separate rods and the
// small-deflection formula), a pivot transmits no torsion while a clamp does, and absolute clamp frames
// are the twist design variable's frames.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "RodTestSupport.h"
#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"

using namespace flexroute;

namespace
{
    /** A horizontal clamped–clamped beam along +x of \e length mm (EI = 1 N m², α = qL³/EI for 1 m). */
    CosseratRod horizontalBeam(double length, int elements, double alpha)
    {
        return CosseratRod(test::straightLine(length, elements), test::beamProperties(1.0, alpha, 1.0), false);
    }

    RodResults solved(CosseratRod &rod)
    {
        EquilibriumSolver solver;
        const SolveReport report = solver.solve(rod);
        EXPECT_TRUE(report.converged()) << report.message;
        return rod.results();
    }
}  // namespace

TEST(RodHolds, InteriorClampSplitsTheRodIntoTwoIndependentSpans)
{
    // 1 m clamped at both ends and held level at its middle = two 0.5 m clamped–clamped spans.
    const double alpha = 5e-3;
    CosseratRod held = horizontalBeam(1000.0, 100, alpha);
    const int index = held.addNodeClamp(50, Eigen::Vector3d(500.0, 0.0, 0.0), Eigen::Vector3d::UnitX());
    EXPECT_EQ(index, 0);
    const RodResults two = solved(held);
    CosseratRod half = horizontalBeam(500.0, 50, alpha);  // the same mass per length and cells
    const RodResults one = solved(half);
    for (int i = 0; i <= 50; ++i)
    {
        EXPECT_NEAR((two.nodes[i].position - one.nodes[i].position).norm(), 0.0, 1e-9) << "node " << i;
        const Eigen::Vector3d mirrored = one.nodes[i].position + Eigen::Vector3d(500.0, 0.0, 0.0);
        EXPECT_NEAR((two.nodes[50 + i].position - mirrored).norm(), 0.0, 1e-9) << "node " << 50 + i;
    }
    // Small deflection of each span: q (L/2)⁴ / (384 EI).
    const double q = alpha * 1.0 / 1.0;  // N/m for EI = 1, L = 1 m
    const double expected = q * std::pow(0.5, 4) / 384.0 * 1000.0;  // mm
    EXPECT_NEAR(-two.nodes[25].position.z(), expected, 0.01 * expected);
    // The hold carries one half span from each side: q L / 2; the ends a quarter each.
    ASSERT_EQ(two.nodeClamps.size(), 1u);
    EXPECT_NEAR(two.nodeClamps[0].force.z(), q * 0.5, 1e-6 * q);
    EXPECT_NEAR(two.start.force.z(), q * 0.25, 1e-6 * q);
    EXPECT_NEAR(two.nodeClamps[0].moment.norm(), 0.0, 1e-6 * q * 1e3);  // symmetric: the moments cancel
    EXPECT_TRUE(two.nodes[50].frame.col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
}

TEST(RodHolds, APivotTakesNoTorqueAndAClampTakesItAll)
{
    // No gravity, the goal clamp twisted by τ. A clamp at the middle holds the rotation: only the second
    // half twists (torque GJ τ / (L/2)), none reaches the start. A pivot (a clip the rod turns in)
    // exerts no torque: the rod twists uniformly (GJ τ / L at both ends) and the pivot turns by τ/2.
    const double tau = 0.6;
    for (ClampHold hold : {ClampHold::Clamp, ClampHold::Pivot})
    {
        CosseratRod rod = horizontalBeam(1000.0, 100, 0.0);
        rod.setGravity(Eigen::Vector3d::Zero());
        rod.addNodeClamp(50, Eigen::Vector3d(500.0, 0.0, 0.0), Eigen::Vector3d::UnitX(), hold);
        rod.setTwist(CosseratRod::End::Goal, tau);
        const RodResults results = solved(rod);
        const double gj = rod.torsionalStiffness() * 1e6;  // N mm²
        const double torque = gj * tau / 500.0;            // N mm over the second half
        const double startTorque = std::abs(results.start.moment.x());
        const double goalTorque = std::abs(results.end.moment.x());
        if (hold == ClampHold::Clamp)
        {
            // The sin-form twist carries (GJ/h) sin θ: within θ²/6 = 1e-5 of GJ τ/L at 100 elements.
            EXPECT_NEAR(goalTorque, torque, 1e-3 * torque);
            EXPECT_LT(startTorque, 1e-9 * torque);
            EXPECT_NEAR(std::abs(results.nodeClamps[0].moment.x()), torque, 1e-3 * torque);
        }
        else
        {
            EXPECT_NEAR(goalTorque, 0.5 * torque, 1e-3 * torque);
            EXPECT_NEAR(startTorque, 0.5 * torque, 1e-3 * torque);
            EXPECT_LT(std::abs(results.nodeClamps[0].moment.x()), 1e-9 * torque);
            ASSERT_EQ(rod.state().pivotAngles.size(), 1u);
            const Eigen::Vector3d d1 = results.nodes[50].frame.col(0);
            const Eigen::Vector3d portD1 = rod.portFrame(CosseratRod::End::Start).toRotationMatrix().col(0);
            EXPECT_NEAR(std::acos(std::clamp(d1.dot(portD1), -1.0, 1.0)), 0.5 * tau, 1e-6);
            EXPECT_NEAR(results.nodes[50].frame.col(2).dot(Eigen::Vector3d::UnitX()), 1.0, 1e-12);
            // The cold start spreads the twist uniformly, which is already the answer: turned away, the
            // pivot comes back by itself.
            RodState turned = rod.state();
            const double solvedAngle = turned.pivotAngles[0];
            turned.pivotAngles[0] += 0.7;
            rod.setState(turned);
            EquilibriumSolver solver;
            const SolveReport again = solver.solveWarm(rod);
            ASSERT_TRUE(again.converged()) << again.message;
            EXPECT_GT(again.iterations, 0);
            EXPECT_NEAR(rod.state().pivotAngles[0], solvedAngle, 1e-6);
        }
    }
}

TEST(RodHolds, AbsoluteClampFramesAreTheTwistedPortFrames)
{
    // A bent 3D preformed hose under gravity with the goal twisted: by the design variable, and by
    // giving the same frame absolutely.
    const CenterLine line = test::sampledCurve({test::line(200.0), test::arc(150.0, 100.0, Eigen::Vector3d(0.0, -0.6, 0.8)),
                                                test::line(250.0)},
                                               Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 60);
    CosseratRod byTwist(line, test::hose(5.0), true);
    byTwist.setTwist(CosseratRod::End::Goal, 0.8);
    byTwist.setTwist(CosseratRod::End::Start, -0.3);
    const RodResults a = solved(byTwist);
    CosseratRod byFrame(line, test::hose(5.0), true);
    const auto turn = [](double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); };
    byFrame.setClampPose(CosseratRod::End::Goal, line.nodes.back(), byFrame.portFrame(CosseratRod::End::Goal) * turn(0.8));
    byFrame.setClampPose(CosseratRod::End::Start, line.nodes.front(),
                         byFrame.portFrame(CosseratRod::End::Start) * turn(-0.3));
    EXPECT_EQ(byFrame.twist(CosseratRod::End::Goal), 0.0);
    const RodResults b = solved(byFrame);
    for (std::size_t i = 0; i < a.nodes.size(); ++i)
        EXPECT_NEAR((a.nodes[i].position - b.nodes[i].position).norm(), 0.0, 1e-6) << "node " << i;
    EXPECT_NEAR((a.end.moment - b.end.moment).norm(), 0.0, 1e-6 * a.end.moment.norm());
    // Moving a clamp: the node follows the pose.
    byFrame.setClampPose(CosseratRod::End::Goal, line.nodes.back() + Eigen::Vector3d(0.0, 0.0, 20.0),
                         byFrame.portFrame(CosseratRod::End::Goal));
    EXPECT_EQ(byFrame.state().positions.back(), line.nodes.back() + Eigen::Vector3d(0.0, 0.0, 20.0));
    const RodResults moved = solved(byFrame);
    EXPECT_NEAR((moved.nodes.back().position - (line.nodes.back() + Eigen::Vector3d(0.0, 0.0, 20.0))).norm(), 0.0, 1e-12);
}

TEST(RodHolds, BadHoldsAreRejected)
{
    CosseratRod rod = horizontalBeam(1000.0, 20, 1.0);
    EXPECT_THROW(rod.addNodeClamp(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), InvalidArgument);
    EXPECT_THROW(rod.addNodeClamp(20, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), InvalidArgument);
    EXPECT_THROW(rod.addNodeClamp(5, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), InvalidArgument);
    const int pivot = rod.addNodeClamp(5, Eigen::Vector3d(250.0, 0.0, 0.0), Eigen::Vector3d::UnitX(), ClampHold::Pivot);
    EXPECT_THROW(rod.addNodeClamp(5, Eigen::Vector3d(250.0, 0.0, 0.0), Eigen::Vector3d::UnitX()), InvalidArgument);
    EXPECT_THROW(rod.setNodeClampTwist(pivot, 0.1), InvalidArgument);
    EXPECT_THROW(rod.setNodeClampTwist(7, 0.1), InvalidArgument);
    EXPECT_THROW(rod.setClampPose(CosseratRod::End::Start, Eigen::Vector3d::Zero(), Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0)),
                 InvalidArgument);
    rod.clearNodeClamps();
    EXPECT_TRUE(rod.nodeClamps().empty());
    EXPECT_TRUE(rod.state().pivotAngles.empty());
    // A rod held nowhere has no equilibrium: the solver says so instead of wandering off.
    rod.setClamped(CosseratRod::End::Start, false);
    rod.setClamped(CosseratRod::End::Goal, false);
    EquilibriumSolver solver;
    const SolveReport report = solver.solve(rod);
    EXPECT_FALSE(report.converged());
    EXPECT_NE(report.message.find("held nowhere"), std::string::npos) << report.message;
}
