// Beams under their own weight: small-deflection formulas, the large-deflection elastica table,
// O(h²) convergence (reference values: docs of the issue, shared/notes/rod-mechanics.md).

#include <gtest/gtest.h>

#include "RodTestSupport.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"

using namespace flexroute;

namespace
{
    constexpr double kLength = 1.0;  // m

    /** Tip (cantilever) or midspan (clamped–clamped) deflection / L of a horizontal rod at α = qL³/EI. */
    double deflection(double alpha, int elements, bool cantilever, SolveReport *reportOut = nullptr)
    {
        CosseratRod rod(test::straightLine(1000.0 * kLength, elements), test::beamProperties(1.0, alpha, kLength), false);
        if (cantilever)
            rod.setClamped(CosseratRod::End::Goal, false);
        EquilibriumSolver solver;
        const SolveReport report = solver.solve(rod);
        EXPECT_TRUE(report.converged()) << report.message;
        if (reportOut)
            *reportOut = report;
        const int node = cantilever ? elements : elements / 2;
        return -rod.state().positions[node].z() / (1000.0 * kLength);
    }
}  // namespace

TEST(RodBeam, CantileverUnderOwnWeightSmallDeflection)
{
    const double alpha = 1e-3;
    EXPECT_NEAR(deflection(alpha, 100, true), alpha / 8.0, 0.01 * alpha / 8.0);
}

TEST(RodBeam, ClampedClampedUnderOwnWeightSmallDeflection)
{
    // Valid while the midspan deflection is below 0.4 sqrt(EI/EA): with the solid section's EA
    // (r = 5 mm) that is 0.4 r / 2 = 1e-3 L; α = 5e-3 gives 1.3e-5 L.
    const double alpha = 5e-3;
    EXPECT_NEAR(deflection(alpha, 100, false), alpha / 384.0, 0.01 * alpha / 384.0);
}

TEST(RodBeam, LargeDeflectionCantileverMatchesTheElasticaTable)
{
    const std::pair<double, double> table[] = {{1.0, 0.12347}, {5.0, 0.49591}, {10.0, 0.70020}, {20.0, 0.82988}};
    for (const auto &[alpha, expected] : table)
    {
        SolveReport report;
        const double value = deflection(alpha, 100, true, &report);
        EXPECT_NEAR(value, expected, 0.005 * expected) << "alpha = " << alpha;
        EXPECT_LT(report.iterations, 40);
    }
}

TEST(RodBeam, DiscretisationErrorIsSecondOrder)
{
    const double alpha = 1e-3;
    const double exact = alpha / 8.0;
    const double e10 = std::abs(deflection(alpha, 10, true) - exact);
    const double e20 = std::abs(deflection(alpha, 20, true) - exact);
    const double e40 = std::abs(deflection(alpha, 40, true) - exact);
    EXPECT_NEAR(e10 / e20, 4.0, 0.4);
    EXPECT_NEAR(e20 / e40, 4.0, 0.4);
}
