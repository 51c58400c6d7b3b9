// Rest state of a preformed rod: exact zero energy and gradient; a clamped preformed rod stays put.

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "RodTestSupport.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"
#include "flexroute/geometry/ConstructionSegment.h"
#include "flexroute/geometry/Route.h"

using namespace flexroute;

namespace
{
    CenterLine bentRoute(int elements)
    {
        // Line, 90° planar bend (r = 50), line, out-of-plane 90° bend (r = 80), line: 3D with bends.
        return test::sampledCurve({test::line(100.0),
                                   test::arc(50.0 * M_PI / 2.0, 50.0, Eigen::Vector3d::UnitZ()),
                                   test::line(120.0),
                                   test::arc(80.0 * M_PI / 2.0, 80.0, Eigen::Vector3d::UnitX()),
                                   test::line(60.0)},
                                  Eigen::Vector3d(10.0, -20.0, 300.0), Eigen::Vector3d::UnitX(), elements);
    }
}  // namespace

TEST(RodRestState, PreformedRouteWithBendsHasZeroEnergyAndGradient)
{
    CosseratRod rod(bentRoute(60), test::hose(17.2), true);
    EnergyParts parts;
    Eigen::VectorXd gradient;
    BandedHessian hessian(rod.freeBlockCount());
    rod.assemble(rod.initialState(), 0.0, gradient, &hessian, &parts);
    EXPECT_EQ(parts.stretchShear, 0.0);
    EXPECT_EQ(parts.bendTwist, 0.0);
    EXPECT_EQ(gradient.lpNorm<Eigen::Infinity>(), 0.0);
    // The rest state is a strict minimum of the elastic energy once clamped: the Hessian is PD.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(hessian.toDense());
    EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
}

TEST(RodRestState, RestCurvatureOfAnArcIsOneOverRadius)
{
    CosseratRod rod(bentRoute(60), test::hose(17.2), true);
    const RodResults results = rod.results(0.0);
    // Node 20 lies inside the first arc (s = 100 .. 178.5 mm with cells of 8.18 mm): κ = 1/50 per mm.
    const double cell = rod.restLength() / 60.0;
    const int node = static_cast<int>(std::ceil(100.0 / cell)) + 2;
    ASSERT_LT(node * cell, 100.0 + 50.0 * M_PI / 2.0 - cell);
    // The discrete form (2/ĥ) sin(θ/2) with θ = ĥ/R is within (ĥ/R)²/24 of 1/R.
    EXPECT_NEAR(results.nodes[node].curvature, 1.0 / 50.0, 1.0 / 50.0 * 2e-3);
    EXPECT_NEAR(results.nodes[node].bendRadius, 50.0, 0.1);
    // On the straight legs the rod is straight.
    EXPECT_LT(results.nodes[3].curvature, 1e-12);
}

TEST(RodRestState, ClampedPreformedRodWithoutGravityStaysAtRest)
{
    CosseratRod rod(bentRoute(60), test::hose(17.2), true);
    rod.setGravity(Eigen::Vector3d::Zero());
    EquilibriumSolver solver;
    const SolveReport report = solver.solve(rod);
    ASSERT_TRUE(report.converged()) << report.message;
    EXPECT_EQ(report.iterations, 0);
    EXPECT_LT(std::abs(report.energy.total()), 1e-20);  // renormalising the quaternions costs round-off
    const RodResults results = rod.results();
    const CenterLine line = bentRoute(60);
    for (int i = 0; i <= 60; ++i)
        EXPECT_NEAR((results.nodes[i].position - line.nodes[i]).norm(), 0.0, 1e-9);
}

TEST(RodRestState, RodFromARouteStartsOnTheRouteAtRest)
{
    // Line 100 mm, 90° bend of radius 50 mm, line 80 mm (a flexroute::Route).
    const Route route({ConstructionSegment::bend(Eigen::Vector3d(0.0, 0.0, 100.0), Eigen::Vector3d::UnitX(),
                                                 Eigen::Vector3d::UnitY(), 50.0, 100.0, 80.0)});
    const double length = 100.0 + 80.0 + 50.0 * M_PI / 2.0;
    ASSERT_NEAR(route.length(), length, 1e-9);
    const CenterLine line = CenterLine::fromRoute(route, 46);
    ASSERT_EQ(line.nodes.size(), 47u);
    EXPECT_EQ(line.arcLength.back(), route.length());
    for (int i = 0; i <= 46; ++i)
        EXPECT_NEAR((line.nodes[i] - route.evaluate(length * i / 46.0).position).norm(), 0.0, 1e-9);
    EXPECT_NEAR((line.endTangent - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
    CosseratRod rod(line, test::hose(17.2), true);
    EXPECT_NEAR(rod.restLength(), length, 1e-12);
    EXPECT_EQ(rod.energy(rod.initialState(), 0.0), 0.0);
    // Mid-arc node (s = 100 + 39.3 mm = node 23.2 → node 23): κ = 1/50 mm⁻¹ to the discrete form's (ĥ/R)²/24.
    EXPECT_NEAR(rod.results(0.0).nodes[23].curvature, 1.0 / 50.0, 1e-3 / 50.0);
}
