// Units and defaults: the rod's properties (section constants as quoted, radius in mm), its physical
// defaults (no cap), and millimetre / N / N mm results.

#include <gtest/gtest.h>

#include "RodTestSupport.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"
#include "flexroute/common/Errors.h"
#include "flexroute/materials/ElasticMaterial.h"

using namespace flexroute;

namespace
{
    /** The EPDM coolant hose of the paper's Fig. 7: r 17.2 mm, EI 0.48 N m², 0.49 kg/m. */
    RodProperties hoseProperties()
    {
        RodProperties properties;
        properties.radius = 17.2;  // mm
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

TEST(RodProperties, AbsentStiffnessesAreThoseOfTheSolidSectionAndGivenOnesAreUsedAsGiven)
{
    // Replaces the test of the former cap EA = GA = 1e3 EI / h² (an unphysical default that set the sag).
    RodProperties properties = hoseProperties();
    CosseratRod rod(test::straightLine(500.0, 50), properties, true);
    // Solid circle of r = 17.2 mm with EI = 0.48 N m²: E = EI / (π r⁴ / 4), EA = E π r² = 4 EI / r².
    const double r = 0.0172;  // m
    const double e = 0.48 / (M_PI * std::pow(r, 4) / 4.0);
    EXPECT_NEAR(rod.axialStiffness(), e * M_PI * r * r, 1e-9 * rod.axialStiffness());
    // GJ = EI / 1.3 means ν = 0.3: G = E / 2.6, GA = κ G A with Cowper's κ = 6 (1 + ν) / (7 + 6ν).
    EXPECT_NEAR(rod.torsionalStiffness(), 0.48 / 1.3, 1e-15);
    EXPECT_NEAR(rod.shearStiffness(), 7.8 / 8.8 * e / 2.6 * M_PI * r * r, 1e-9 * rod.shearStiffness());
    properties.axialStiffness = 4.0e3;   // used as given
    properties.shearStiffness = 1.0e12;  // used as given (no cap: a stiff section is solved as it is)
    CosseratRod given(test::straightLine(500.0, 50), properties, true);
    EXPECT_DOUBLE_EQ(given.axialStiffness(), 4.0e3);
    EXPECT_DOUBLE_EQ(given.shearStiffness(), 1.0e12);
    // Contact stiffness: the weight per length gives a penetration of 1 % of the radius.
    const double q = 0.49 * 9.81;
    EXPECT_NEAR(std::pow(q / (2.5 * rod.contactStiffness()), 2.0 / 3.0), 0.01 * r, 1e-12);
}

TEST(RodProperties, FromMaterialFollowsTheSection)
{
    ElasticMaterial epdm;
    epdm.youngsModulus = 5.0e6;
    epdm.poissonsRatio = 0.49;
    epdm.density = 1200.0;
    const RodProperties properties = RodProperties::fromMaterial(epdm, CircularSection{5.0, 0.0});
    EXPECT_EQ(properties.radius, 5.0);
    EXPECT_NEAR(properties.bendingStiffness, 5.0e6 * M_PI * std::pow(0.005, 4) / 4.0, 1e-15);
    EXPECT_NEAR(*properties.axialStiffness, 5.0e6 * M_PI * 25e-6, 1e-9);
    EXPECT_NEAR(properties.massPerLength, 1200.0 * M_PI * 25e-6, 1e-15);
    // The solid-section defaults of EI and GJ alone reproduce the material's EA and GA.
    RodProperties bare;
    bare.bendingStiffness = properties.bendingStiffness;
    bare.torsionalStiffness = properties.torsionalStiffness;
    bare.radius = 5.0;
    EXPECT_NEAR(bare.effectiveAxialStiffness(), *properties.axialStiffness, 1e-9 * *properties.axialStiffness);
    EXPECT_NEAR(bare.effectiveShearStiffness(), *properties.shearStiffness, 1e-9 * *properties.shearStiffness);
}

TEST(RodProperties, MillimetreResultsOfACantileverMatchTheSIFormula)
{
    // 400 mm cantilever of the hose: tip deflection q L⁴ / (8 EI) with L in m, reported in mm;
    // reactions in N and N mm.
    RodProperties properties = hoseProperties();
    properties.massPerLength = 0.002;  // light enough for the linear formula (α = qL³/EI ≈ 2.6e-3)
    CosseratRod rod(test::straightLine(400.0, 100), properties, false);
    rod.setClamped(CosseratRod::End::Goal, false);
    EXPECT_NEAR(rod.restLength(), 400.0, 1e-12);
    EXPECT_NEAR(rod.mass(), 0.002 * 0.4, 1e-15);
    EquilibriumSolver solver;
    ASSERT_TRUE(solver.solve(rod).converged());
    const RodResults results = rod.results();
    const double q = 0.002 * 9.81;
    const double expected = q * std::pow(0.4, 4) / (8.0 * 0.48) * 1000.0;  // mm
    EXPECT_NEAR(-results.nodes.back().position.z(), expected, 0.01 * expected);
    EXPECT_NEAR(results.nodes.back().position.x(), 400.0, 1e-3);
    // Clamp reaction: the weight (N) and the moment q L² / 2 (N mm).
    EXPECT_NEAR(results.start.force.z(), q * 0.4, 1e-6 * q * 0.4);
    EXPECT_NEAR(results.start.moment.norm(), 1e3 * q * 0.4 * 0.4 / 2.0, 1e-3 * 1e3 * q * 0.08);
    EXPECT_NEAR(rod.state().positions.back().z(), results.nodes.back().position.z(), 0.0);  // the state is in mm too
    // Length scale: rest lengths scale, the clamp stays.
    rod.setLengthScale(1.1);
    EXPECT_NEAR(rod.restLength(), 440.0, 1e-12);
    ASSERT_TRUE(solver.solveWarm(rod).converged());
    EXPECT_EQ(rod.state().positions.front(), Eigen::Vector3d::Zero());
    EXPECT_NEAR(rod.results().nodes.back().position.x(), 440.0, 0.5);
}
