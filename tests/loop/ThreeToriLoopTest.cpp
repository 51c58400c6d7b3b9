// The routing loop on scenarios/three-tori.yaml (EPDM-like hose, EI 0.48 N m², 0.49 kg/m, under gravity).

#include <gtest/gtest.h>

#include "flexroute/loop/FeedbackLoop.h"
#include "flexroute/scenarios/ScenarioReader.h"

namespace flexroute
{
    TEST(ThreeToriLoop, NelderMeadEndsWithAFeasibleSaggingHose)
    {
        const Scenario scenario = readScenario(FLEXROUTE_SOURCE_DIR "/scenarios/three-tori.yaml");
        ASSERT_EQ(scenario.refinement->optimizer, RefinementOptimizer::NelderMead);
        const std::shared_ptr<const World> world = World::build(scenario);
        const RoutingLoopResult result = runRoutingLoop(scenario, *world);
        ASSERT_EQ(result.status, LoopStatus::Accepted) << result.message;
        EXPECT_EQ(result.optimizer, "nelder-mead");
        ASSERT_TRUE(result.refined);
        EXPECT_TRUE(result.after.converged);
        EXPECT_GE(result.after.minClearance, 0.0);
        EXPECT_EQ(result.after.contactEnergy, 0.0);
        EXPECT_GE(result.after.minBendRadius, 40.0 * (1.0 - 1e-3));
        // The hose passes through the three torus holes (inner radius 10, hose radius 5): the nominal
        // route's clearance can be at most 5 mm, and the sagging hose keeps less than that.
        EXPECT_LE(result.after.minClearance, 5.0);
        // Every sample really is clear, by the world's own exact distance.
        for (const RefinedSample &s : result.after.samples)
            EXPECT_GE(world->distance(s.position) - 5.0, -1e-6);
        ASSERT_FALSE(result.iterations.empty());
        EXPECT_EQ(result.iterations.size(), static_cast<std::size_t>(result.feedbackIterations) + 1);
    }
}  // namespace flexroute
