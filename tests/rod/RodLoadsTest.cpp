// Node loads: a tip force on a cantilever (small deflection and the Bisshopp–Drucker elastica table), a
// tip moment bending it into a circle, and global force and moment balance of a 3D rod with gravity,
// forces, moments and a node hold.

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
    /** A weightless horizontal cantilever of 1 m along +x (EI = 1 N m², r = 5 mm) with a tip load. */
    CosseratRod tipLoadedCantilever(int elements, const Eigen::Vector3d &force, const Eigen::Vector3d &moment)
    {
        CosseratRod rod(test::straightLine(1000.0, elements), test::beamProperties(1.0, 0.0, 1.0), false);
        rod.setClamped(CosseratRod::End::Goal, false);
        rod.addNodeLoad(NodeLoad{elements, force, moment});
        return rod;
    }

    /** Tip deflection / L of the cantilever under a downward tip force P = α EI / L². */
    double tipDeflection(double alpha, int elements, SolveReport *reportOut = nullptr)
    {
        CosseratRod rod = tipLoadedCantilever(elements, Eigen::Vector3d(0.0, 0.0, -alpha), Eigen::Vector3d::Zero());
        EquilibriumSolver solver;
        const SolveReport report = solver.solve(rod);
        EXPECT_TRUE(report.converged()) << report.message;
        if (reportOut)
            *reportOut = report;
        return -rod.state().positions.back().z() / 1000.0;
    }

    /** Forces: holds + weight + contact + node forces = 0. Moments about the origin: the holds' forces
        and moments, the lumped weights m_i g at the nodes (m_i = ρA ĥ_i, half cells at the ends; equal
        cells of \e cell mm), contact forces and the node loads. */
    void expectBalance(const RodResults &r, const std::vector<Eigen::Vector3d> &holdPositions, double massPerLength,
                       double cell, const Eigen::Vector3d &gravity)
    {
        Eigen::Vector3d force = r.start.force + r.end.force + r.weight + r.totalContactForce + r.appliedForce;
        Eigen::Vector3d moment = holdPositions[0].cross(r.start.force) + r.start.moment +
                                 holdPositions[1].cross(r.end.force) + r.end.moment + r.appliedMoment;
        for (std::size_t k = 0; k < r.nodeClamps.size(); ++k)
        {
            force += r.nodeClamps[k].force;
            moment += holdPositions[2 + k].cross(r.nodeClamps[k].force) + r.nodeClamps[k].moment;
        }
        const std::size_t last = r.nodes.size() - 1;
        for (std::size_t i = 0; i <= last; ++i)
        {
            const double share = (i == 0 || i == last) ? 0.5 : 1.0;
            const Eigen::Vector3d weight = massPerLength * 1e-3 * cell * share * gravity;
            moment += r.nodes[i].position.cross(weight + r.nodes[i].contactForce);
        }
        const double scale = r.weight.norm() + r.appliedForce.norm();
        EXPECT_LT(force.norm(), 1e-9 * scale) << force.transpose();
        EXPECT_LT(moment.norm(), 1e-9 * scale * 1000.0) << moment.transpose();
    }
}  // namespace

TEST(RodLoads, TipForceOnACantileverSmallDeflection)
{
    const double alpha = 1e-3;  // P L² / EI
    EXPECT_NEAR(tipDeflection(alpha, 100), alpha / 3.0, 0.01 * alpha / 3.0);
}

TEST(RodLoads, TipForceOnACantileverMatchesTheBisshoppDruckerTable)
{
    const std::pair<double, double> table[] = {{0.5, 0.16214}, {1.0, 0.30172}, {2.0, 0.49346},
                                               {3.0, 0.60325}, {5.0, 0.71379}, {10.0, 0.81061}};
    for (const auto &[alpha, expected] : table)
    {
        SolveReport report;
        EXPECT_NEAR(tipDeflection(alpha, 100, &report), expected, 1e-3 * expected) << "alpha = " << alpha;
        EXPECT_LT(report.iterations, 30) << "alpha = " << alpha;
    }
}

TEST(RodLoads, TipMomentBendsACantileverIntoACircle)
{
    // M = (π/2) EI / L about +y: a quarter circle of radius EI / M (+y turns +x towards −z).
    const double moment = kPi / 2.0 * 1.0e6 / 1000.0;  // EI [N mm²] / L [mm] · π/2 → N mm
    CosseratRod rod = tipLoadedCantilever(100, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, moment, 0.0));
    EquilibriumSolver solver;
    const SolveReport report = solver.solve(rod);
    ASSERT_TRUE(report.converged()) << report.message;
    const RodResults results = rod.results();
    const double radius = 1.0e6 / moment;  // mm
    const Eigen::Vector3d center(0.0, 0.0, -radius);
    for (const NodeResult &node : results.nodes)
        EXPECT_NEAR((node.position - center).norm(), radius, 1e-4 * radius);
    EXPECT_NEAR(results.nodes.back().position.x(), radius, 1e-3 * radius);
    EXPECT_NEAR(results.nodes.back().position.z(), -radius, 1e-3 * radius);
    for (int i = 1; i < 100; ++i)
        EXPECT_NEAR(results.nodes[i].curvature, 1.0 / radius, 1e-3 / radius);
    // The clamp takes the moment back; about a fixed axis the applied moment is exactly M.
    EXPECT_NEAR((results.start.moment + Eigen::Vector3d(0.0, moment, 0.0)).norm(), 0.0, 1e-3 * moment);
    EXPECT_NEAR((results.appliedMoment - Eigen::Vector3d(0.0, moment, 0.0)).norm(), 0.0, 1e-9 * moment);
}

TEST(RodLoads, ForcesAndMomentsBalanceWithGravityLoadsAndANodeHold)
{
    // A 3D preformed hose: gravity, a force and a moment at interior nodes, a hold at node 30.
    const CenterLine line = test::sampledCurve({test::line(200.0), test::arc(150.0, 100.0, Eigen::Vector3d(0.0, -0.6, 0.8)),
                                                test::line(250.0)},
                                               Eigen::Vector3d(10.0, 20.0, 30.0), Eigen::Vector3d::UnitX(), 80);
    CosseratRod rod(line, test::hose(5.0), true);
    rod.setGravity(Eigen::Vector3d(1.0, 2.0, -9.81));
    rod.addNodeLoad(NodeLoad{20, Eigen::Vector3d(0.5, -1.0, 2.0), Eigen::Vector3d(100.0, -50.0, 30.0)});
    rod.addNodeLoad(NodeLoad{60, Eigen::Vector3d(-1.0, 0.3, 0.0), Eigen::Vector3d(0.0, 0.0, -80.0)});
    rod.addNodeLoad(NodeLoad{80, Eigen::Vector3d::Zero(), Eigen::Vector3d(20.0, 0.0, 0.0)});
    rod.addNodeClamp(30, line.nodes[30] + Eigen::Vector3d(0.0, 5.0, -3.0), Eigen::Vector3d(1.0, 0.2, 0.1));
    EquilibriumSolver solver;
    const SolveReport report = solver.solve(rod);
    ASSERT_TRUE(report.converged()) << report.message;
    const RodResults results = rod.results();
    ASSERT_GT(results.appliedMoment.norm(), 0.0);
    expectBalance(results,
                  {rod.clampPosition(CosseratRod::End::Start), rod.clampPosition(CosseratRod::End::Goal),
                   rod.nodeClamps()[0].position},
                  0.49, rod.restLength() / 80.0, rod.gravity());
}

TEST(RodLoads, BadNodeLoadsAreRejected)
{
    CosseratRod rod(test::straightLine(500.0, 10), test::hose(5.0), false);
    EXPECT_THROW(rod.addNodeLoad(NodeLoad{11, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()}), InvalidArgument);
    EXPECT_THROW(rod.addNodeLoad(NodeLoad{-1, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()}), InvalidArgument);
    EXPECT_THROW(rod.addNodeLoad(NodeLoad{3, Eigen::Vector3d(std::nan(""), 0.0, 0.0), Eigen::Vector3d::Zero()}),
                 InvalidArgument);
    rod.addNodeLoad(NodeLoad{3, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()});
    EXPECT_EQ(rod.nodeLoads().size(), 1u);
    rod.clearNodeLoads();
    EXPECT_TRUE(rod.nodeLoads().empty());
}
