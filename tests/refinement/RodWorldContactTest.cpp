// The World adapter: a rod resting on a box obstacle of a World behaves as on the analytic box.

#include <gtest/gtest.h>

#include "rod/RodTestSupport.h"
#include "flexroute/rod/BoxContact.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/EquilibriumSolver.h"
#include "flexroute/refinement/WorldContactField.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/common/Errors.h"

using namespace flexroute;

TEST(RodWorldContact, RodOnAWorldBoxMatchesTheAnalyticBox)
{
    Scenario scenario;
    BoxSpec box;
    box.center = Eigen::Vector3d(500.0, 0.0, -50.0);
    box.size = Eigen::Vector3d(1200.0, 100.0, 100.0);  // top face z = 0, x in [-100, 1100]
    scenario.obstacles.push_back(ObstacleSpec{box, "obstacles[0].box"});
    scenario.component.radius = 5.0;
    scenario.component.minBendRadius = 20.0;
    scenario.start = Pose::make(Eigen::Vector3d(0.0, 0.0, 200.0), Eigen::Vector3d::UnitX());
    scenario.goal = Pose::make(Eigen::Vector3d(1000.0, 0.0, 200.0), Eigen::Vector3d::UnitX());
    const WorldContactField worldField(World::build(scenario));
    const BoxContact analytic(Eigen::Vector3d(-100.0, -50.0, -100.0), Eigen::Vector3d(1100.0, 50.0, 0.0));

    const ContactQuery a = worldField.query(Eigen::Vector3d(300.0, 10.0, 4.0));
    EXPECT_NEAR(a.distance, 4.0, 1e-9);
    EXPECT_NEAR((a.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-9);

    CenterLine line = test::straightLine(1000.0, 100);
    for (Eigen::Vector3d &p : line.nodes)
        p.z() = 5.0;
    RodProperties properties;
    properties.bendingStiffness = 0.48;
    properties.massPerLength = 0.49;
    properties.radius = 5.0;  // mm
    EquilibriumSolver solver;
    CosseratRod onWorld(line, properties, false);
    onWorld.setContactField(&worldField);
    ASSERT_TRUE(solver.solve(onWorld).converged());
    CosseratRod onBox(line, properties, false);
    onBox.setContactField(&analytic);
    ASSERT_TRUE(solver.solve(onBox).converged());
    const RodResults w = onWorld.results();
    const RodResults b = onBox.results();
    EXPECT_NEAR((w.totalContactForce - b.totalContactForce).norm(), 0.0, 1e-9);
    for (int i = 0; i <= 100; ++i)
        EXPECT_NEAR((w.nodes[i].position - b.nodes[i].position).norm(), 0.0, 1e-9);
    EXPECT_THROW(WorldContactField(nullptr), InvalidArgument);
}
