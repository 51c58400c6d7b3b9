// Pure bending to a circle and the heavy rod between level clamps (elastica reference values).

#include <gtest/gtest.h>

#include "RodTestSupport.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"

using namespace flexroute;

TEST(RodShapes, StraightRodClampedOnAnArcBendsIntoTheCircleWithMomentEIOverR)
{
    // A straight rod of L = 1 m whose clamps sit on a circle of radius R with the circle's tangents:
    // the equilibrium is the arc (pure bending), curvature 1/R, clamp moment EI/R, no force.
    const double radius = 1000.0 / (M_PI / 2.0);  // mm: a quarter circle
    const CenterLine arc = test::sampledCurve({test::arc(1000.0, radius, Eigen::Vector3d::UnitY())},
                                              Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 100);
    RodProperties properties = test::beamProperties(2.0, 0.0, 1.0);
    CosseratRod rod(arc, properties, false);
    EquilibriumSolver solver;
    const SolveReport report = solver.solve(rod);
    ASSERT_TRUE(report.converged()) << report.message;
    const RodResults results = rod.results();
    const Eigen::Vector3d center = radius * Eigen::Vector3d::UnitZ() * -1.0;  // arc turns about +y: x → −z
    for (int i = 0; i <= 100; ++i)
        EXPECT_NEAR((results.nodes[i].position - center).norm(), radius, 1e-4 * radius) << "node " << i;
    for (int i = 1; i < 100; ++i)
        EXPECT_NEAR(results.nodes[i].curvature, 1.0 / radius, 1e-3 / radius) << "node " << i;
    const double moment = 2.0e6 / radius;  // EI / R [N mm]: EI = 2 N m² = 2e6 N mm²
    EXPECT_NEAR(results.start.moment.norm(), moment, 1e-3 * moment);
    EXPECT_NEAR(results.end.moment.norm(), moment, 1e-3 * moment);
    EXPECT_NEAR(std::abs(results.start.moment.dot(Eigen::Vector3d::UnitY())), moment, 1e-3 * moment);
    // No force but for the O(h²) closure error of the chord polygon (measured: 2.9e-3 EI/L² at
    // N = 100, falling 4× per halving of h).
    EXPECT_LT(results.start.force.norm(), 5e-3 * 2.0);  // EI / L² = 2 N
}

namespace
{
    /** Nodes of z = −a (1 − cos(2πx/D)) / 2 on [0, D] (mm) at equal arc length, a chosen for arc length L. */
    std::vector<Eigen::Vector3d> cosineSag(double span, double length, int elements)
    {
        auto curveLength = [&](double a, std::vector<double> *cumulative) {
            const int samples = 20000;
            double total = 0.0;
            if (cumulative)
                cumulative->assign(1, 0.0);
            for (int k = 0; k < samples; ++k)
            {
                const double x0 = span * k / samples, x1 = span * (k + 1) / samples;
                const double z0 = -a * (1 - std::cos(2 * M_PI * x0 / span)) / 2;
                const double z1 = -a * (1 - std::cos(2 * M_PI * x1 / span)) / 2;
                total += std::hypot(x1 - x0, z1 - z0);
                if (cumulative)
                    cumulative->push_back(total);
            }
            return total;
        };
        double low = 0.0, high = length;
        for (int it = 0; it < 100; ++it)
        {
            const double mid = 0.5 * (low + high);
            (curveLength(mid, nullptr) < length ? low : high) = mid;
        }
        const double a = 0.5 * (low + high);
        std::vector<double> cumulative;
        const double total = curveLength(a, &cumulative);
        std::vector<Eigen::Vector3d> nodes;
        std::size_t k = 0;
        for (int i = 0; i <= elements; ++i)
        {
            const double s = total * i / elements;
            while (k + 1 < cumulative.size() - 1 && cumulative[k + 1] < s)
                ++k;
            const double t = (s - cumulative[k]) / (cumulative[k + 1] - cumulative[k]);
            const double x = span * (k + t) / 20000.0;
            nodes.emplace_back(x, 0.0, -a * (1 - std::cos(2 * M_PI * x / span)) / 2);
        }
        nodes.front() = Eigen::Vector3d::Zero();
        nodes.back() = Eigen::Vector3d(span, 0.0, 0.0);
        return nodes;
    }

    double heavyRodSag(double alpha, int elements)
    {
        const double span = 800.0;  // mm, D/L = 0.8 with L = 1000 mm
        CenterLine line = CenterLine::fromPolyline(cosineSag(span, 1000.0, elements));
        line.startTangent = line.endTangent = Eigen::Vector3d::UnitX();  // level clamps
        CosseratRod rod(line, test::beamProperties(1.0, alpha, 1.0), false);
        rod.setLengthScale(1000.0 / line.length());  // exact rest length L = 1 m
        EXPECT_NEAR(rod.restLength(), 1000.0, 1e-9);
        EquilibriumSolver solver;
        const SolveReport report = solver.solve(rod);
        EXPECT_TRUE(report.converged()) << report.message;
        double sag = 0.0;
        for (const Eigen::Vector3d &p : rod.state().positions)
            sag = std::max(sag, -p.z());
        // Symmetric set-up, symmetric answer.
        EXPECT_NEAR(rod.state().positions[elements / 2].x(), 400.0, 1e-6);
        return sag / rod.restLength();
    }
}  // namespace

TEST(RodShapes, HeavyRodBetweenLevelClampsMatchesTheTabulatedSag)
{
    EXPECT_NEAR(heavyRodSag(10.0, 100), 0.26675, 0.005 * 0.26675);
    EXPECT_NEAR(heavyRodSag(100.0, 100), 0.26882, 0.005 * 0.26882);
}
