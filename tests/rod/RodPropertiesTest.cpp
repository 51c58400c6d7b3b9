// Units and defaults: the rod's SI properties, its defaults and caps, and millimetre results.

#include <gtest/gtest.h>

#include "RodTestSupport.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"
#include "flexroute/common/Errors.h"

using namespace flexroute;

namespace
{
    /** The EPDM coolant hose of the paper's Fig. 7 in SI units: r 17.2 mm, EI 0.48 N m², 0.49 kg/m. */
    RodProperties hoseProperties()
    {
        RodProperties properties;
        properties.radius = 0.0172;  // m
        properties.bendingStiffness = 0.48;
        properties.torsionalStiffness = 0.0;  // absent: EI / 1.3
        properties.massPerLength = 0.49;
        return properties;
    }
}  // namespace

TEST(RodProperties, BadInputIsRejectedWithTheOffendingValue)
{
    RodProperties properties = hoseProperties();
    properties.bendingStiffness = -1.0;
    try
    {
        properties.validate();
        FAIL() << "negative EI accepted";
    }
    catch (const InvalidArgument &error)
    {
        EXPECT_NE(std::string(error.what()).find("-1"), std::string::npos) << error.what();
    }
    properties = hoseProperties();
    properties.massPerLength = std::nan("");
    EXPECT_THROW(properties.validate(), InvalidArgument);
    CosseratRod rod(test::straightLine(500.0, 10), hoseProperties(), true);
    EXPECT_THROW(rod.setLengthScale(0.0), InvalidArgument);
    EXPECT_THROW(rod.setTwist(CosseratRod::End::Start, std::nan("")), InvalidArgument);
    RodState state = rod.state();
    state.positions.pop_back();
    EXPECT_THROW(rod.setState(state), InvalidArgument);
    EXPECT_THROW(CenterLine::fromPolyline({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}),
                 InvalidArgument);
}

TEST(RodProperties, DefaultsAndCapsFollowTheDocumentedRule)
{
    RodProperties properties = hoseProperties();
    CosseratRod rod(test::straightLine(500.0, 50), properties, true);
    const double h = 0.01;  // m
    EXPECT_NEAR(rod.axialStiffness(), 1e3 * 0.48 / (h * h), 1e-6 * rod.axialStiffness());
    EXPECT_DOUBLE_EQ(rod.shearStiffness(), rod.axialStiffness());
    properties.axialStiffness = 4.0e3;  // softer than the cap: used as given
    properties.shearStiffness = 1.0e12;  // stiffer than the cap: capped
    CosseratRod soft(test::straightLine(500.0, 50), properties, true);
    EXPECT_DOUBLE_EQ(soft.axialStiffness(), 4.0e3);
    EXPECT_NEAR(soft.shearStiffness(), 1e3 * 0.48 / (h * h), 1e-6 * soft.shearStiffness());
    // Contact stiffness: the weight per length gives a penetration of 1 % of the radius.
    const double q = 0.49 * 9.81;
    EXPECT_NEAR(std::pow(q / (2.5 * rod.contactStiffness()), 2.0 / 3.0), 0.01 * 0.0172, 1e-12);
}

TEST(RodProperties, MillimetreResultsOfACantileverMatchTheSIFormula)
{
    // 400 mm cantilever of the hose: tip deflection q L⁴ / (8 EI) with L in m, reported in mm.
    RodProperties properties = hoseProperties();
    properties.massPerLength = 0.002;  // light enough for the linear formula (α = qL³/EI ≈ 2.6e-3)
    CosseratRod rod(test::straightLine(400.0, 100), properties, false);
    rod.setClamped(CosseratRod::End::Goal, false);
    EXPECT_NEAR(rod.restLength(), 0.4, 1e-15);
    EXPECT_NEAR(rod.mass(), 0.002 * 0.4, 1e-15);
    EquilibriumSolver solver;
    ASSERT_TRUE(solver.solve(rod).converged());
    const RodResults results = rod.results();
    const double q = 0.002 * 9.81;
    const double expected = q * std::pow(0.4, 4) / (8.0 * 0.48) * 1000.0;  // mm
    EXPECT_NEAR(-results.nodes.back().position.z(), expected, 0.01 * expected);
    EXPECT_NEAR(results.nodes.back().position.x(), 400.0, 1e-3);
    // Clamp reaction: the weight (N) and the moment q L² / 2 (N m).
    EXPECT_NEAR(results.start.force.z(), q * 0.4, 1e-6 * q * 0.4);
    EXPECT_NEAR(results.start.moment.norm(), q * 0.4 * 0.4 / 2.0, 1e-3 * q * 0.08);
    // Length scale: rest lengths scale, the clamp stays.
    rod.setLengthScale(1.1);
    EXPECT_NEAR(rod.restLength(), 0.44, 1e-15);
    ASSERT_TRUE(solver.solveWarm(rod).converged());
    EXPECT_EQ(rod.state().positions.front(), Eigen::Vector3d::Zero());
    EXPECT_NEAR(rod.results().nodes.back().position.x(), 440.0, 0.5);
}
