// The routing loop's limits: the refinement time limit, Ctrl-C during refinement, the refinement
// memory cap, and the thread count (which must not change the answer). On scenarios/three-tori.yaml;
// with 400 rod elements its refinement takes several seconds, long enough to be cut short.

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "flexroute/loop/FeedbackLoop.h"
#include "flexroute/scenarios/ScenarioReader.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        using Clock = std::chrono::steady_clock;
        // The sanitized build (FLEXROUTE_SANITIZED) runs about 5x slower; the slack that covers the
        // work around a limit (world, routing, writing the result) is 5x wider there.
#ifdef FLEXROUTE_SANITIZED
        constexpr double kSlowdown = 5.0;
#else
        constexpr double kSlowdown = 1.0;
#endif

        double secondsSince(Clock::time_point start)
        {
            return std::chrono::duration<double>(Clock::now() - start).count();
        }

        Scenario tori(int elements)
        {
            Scenario scenario = readScenario(FLEXROUTE_SOURCE_DIR "/scenarios/three-tori.yaml");
            scenario.refinement->elements = elements;
            return scenario;
        }

        const World &toriWorld()
        {
            static const std::shared_ptr<const World> world = World::build(tori(100));
            return *world;
        }

        bool contains(const std::string &text, const std::string &part)
        {
            return text.find(part) != std::string::npos;
        }
    }  // namespace

    TEST(LoopLimits, RefineTimeLimitReportsTheBestConfigurationSoFar)
    {
        // On an idle machine the cold solve of q takes under 0.1 s in Release and about 0.15 s
        // sanitized, the whole refinement about 4 s in Release and over 10 s sanitized: the limit
        // (2.5 s sanitized) falls in between with room for a loaded machine (a sanitized CI run
        // beside a browser test once needed more than 0.5 s for q).
        const double limit = 0.5 * kSlowdown;
        LoopOptions options;
        options.refineTimeLimit = limit;
        const Clock::time_point start = Clock::now();
        const RoutingLoopResult result = runRoutingLoop(tori(400), toriWorld(), options);
        const double elapsed = secondsSince(start);
        std::printf("[loop limits] refine time limit %g s: refinement %.3f s, loop %.3f s: %s\n", limit,
                    result.timings.refine, elapsed, result.message.c_str());
        EXPECT_EQ(result.status, LoopStatus::TimeLimit) << result.message;
        char expected[64];
        std::snprintf(expected, sizeof expected, "refinement time limit of %g s ran out in pass 0", limit);
        EXPECT_TRUE(contains(result.message, expected)) << result.message;
        EXPECT_LT(result.timings.refine, limit + 0.25 * kSlowdown);
        EXPECT_LT(elapsed, result.timings.route + limit + 0.5 * kSlowdown);
        ASSERT_TRUE(result.router.solved());
        ASSERT_EQ(result.iterations.size(), 1u);
        EXPECT_EQ(result.feedbackIterations, 0);
        // The cold solve of q fits in the limit: a converged configuration is reported, with
        // samples, judged by the same strict test as always.
        ASSERT_TRUE(result.refined);
        ASSERT_TRUE(result.after.converged);
        ASSERT_FALSE(result.after.samples.empty());
        double minClearance = result.after.samples.front().clearance;
        for (const RefinedSample &s : result.after.samples)
            minClearance = std::min(minClearance, s.clearance);
        EXPECT_EQ(result.after.minClearance, minClearance);
        const bool strict = result.after.minClearance >= 0.0 && result.after.minBendRadius >= result.minBendRadiusLimit;
        EXPECT_EQ(result.after.feasible, strict);
        const LoopIteration &pass = result.iterations.front();
        EXPECT_EQ(pass.acceptable, contains(result.message, "(acceptable)")) << result.message;
        EXPECT_EQ(pass.action, pass.acceptable ? FeedbackAction::Accept : FeedbackAction::Stop);
    }

    TEST(LoopLimits, CancelDuringRefinementEndsPromptly)
    {
        std::atomic<bool> cancel{false};
        std::thread raiser;
        Clock::time_point raisedAt;
        const auto progress = [&](const LoopProgress &update) {
            if (std::string(update.phase) == "refine" && !raiser.joinable())
                raiser = std::thread([&] {
                    std::this_thread::sleep_for(std::chrono::milliseconds(300));
                    raisedAt = Clock::now();
                    cancel = true;
                });
        };
        const RoutingLoopResult result = runRoutingLoop(tori(400), toriWorld(), LoopOptions{}, &cancel, progress);
        const Clock::time_point returned = Clock::now();
        ASSERT_TRUE(raiser.joinable()) << "the refine phase was never reported";
        raiser.join();
        const double latency = std::chrono::duration<double>(returned - raisedAt).count();
        std::printf("[loop limits] cancelled during refinement: returned %.1f ms after the flag\n", 1e3 * latency);
        EXPECT_EQ(result.status, LoopStatus::Cancelled) << result.message;
        EXPECT_EQ(result.message, "cancelled during refinement");
        EXPECT_LT(latency, 0.5);
    }

    TEST(LoopLimits, RodAboveTheMemoryCapIsNotRefined)
    {
        LoopOptions options;
        options.refineMemoryLimit = std::size_t(8) << 20;  // 8 MiB: about 480 elements
        const RoutingLoopResult small = runRoutingLoop(tori(100), toriWorld(), options);
        EXPECT_NE(small.status, LoopStatus::NominalOnly) << small.message;
        const RoutingLoopResult large = runRoutingLoop(tori(2000), toriWorld(), options);
        EXPECT_EQ(large.status, LoopStatus::NominalOnly);
        EXPECT_FALSE(large.refined);
        EXPECT_TRUE(large.router.solved());
        EXPECT_TRUE(contains(large.message, "refinement.elements = 2000 needs about")) << large.message;
        EXPECT_TRUE(contains(large.message, "cap of 8 MiB")) << large.message;
        // The estimate covers at least the warm-start archive (64 states of 56 bytes per element)
        // and grows linearly.
        EXPECT_GE(refinementMemoryEstimate(1000, 64), std::size_t(1001) * 64 * 56);
        EXPECT_EQ(refinementMemoryEstimate(2001, 64), 2 * refinementMemoryEstimate(1000, 64));
        // The scenario format bounds elements only below: INT_MAX elements is refused, not allocated.
        EXPECT_GT(refinementMemoryEstimate(2147483647, 64), LoopOptions{}.refineMemoryLimit);
        EXPECT_THROW(refinementMemoryEstimate(0, 64), InvalidArgument);
    }

    TEST(LoopLimits, OneAndTwoThreadsGiveTheSameLoopResult)
    {
        LoopOptions one, two;
        one.threads = 1;
        two.threads = 2;
        const Scenario scenario = tori(100);
        const RoutingLoopResult a = runRoutingLoop(scenario, toriWorld(), one);
        const RoutingLoopResult b = runRoutingLoop(scenario, toriWorld(), two);
        ASSERT_EQ(a.status, LoopStatus::Accepted) << a.message;
        EXPECT_EQ(a.status, b.status);
        EXPECT_EQ(a.message, b.message);
        EXPECT_EQ(a.router.cost, b.router.cost);
        EXPECT_EQ(a.router.stats.heapExtractions, b.router.stats.heapExtractions);
        EXPECT_EQ(a.after.lengthScale, b.after.lengthScale);
        EXPECT_EQ(a.after.twistStart, b.after.twistStart);
        EXPECT_EQ(a.after.twistGoal, b.after.twistGoal);
        ASSERT_EQ(a.after.samples.size(), b.after.samples.size());
        for (std::size_t i = 0; i < a.after.samples.size(); ++i)
            EXPECT_EQ(a.after.samples[i].position, b.after.samples[i].position) << i;
    }

    TEST(LoopLimits, RejectsInvalidLimits)
    {
        LoopOptions options;
        options.refineTimeLimit = 0.0;
        EXPECT_THROW(options.validate(), InvalidArgument);
        options = LoopOptions{};
        options.threads = 0;
        EXPECT_THROW(options.validate(), InvalidArgument);
        options = LoopOptions{};
        options.refineMemoryLimit = 0;
        EXPECT_THROW(options.validate(), InvalidArgument);
    }
}  // namespace flexroute
