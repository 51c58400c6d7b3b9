// buildRouteResult: the typed result of a run from the stages' results — the nominal part against
// the first-principles fixture, status and message rules, statistics and timings, the refined part
// of a hand-made loop result, and a built result equal to the same result read back from its file.
#include <gtest/gtest.h>

#include "result/ResultTestSupport.h"
#include "flexroute/common/Errors.h"
#include "flexroute/result/RouteJsonReader.h"
#include "flexroute/result/RouteJsonWriter.h"
#include "flexroute/result/RouteResultBuilder.h"

using namespace flexroute;

namespace
{
    struct BuilderFixture
    {
        Scenario scenario = test::threeBendScenario();
        std::shared_ptr<const World> world = World::build(scenario);
        Route route = test::threeBendRoute();

        RouterResult solved() const
        {
            RouterResult router;
            router.status = RouterStatus::Solved;
            router.route = route;
            router.cost = route.length() + 12.5;
            router.stats.heapExtractions = 341;
            router.stats.heapSize = 6170;
            router.stats.roadmapNodes = 51234;
            router.stats.edgesChecked = 80321;
            router.stats.collidingExtractions = 4;
            router.stats.routeNodes = 5;
            router.stats.exclusionFactor = 1.25;
            router.stats.prepareTime = 0.5;
            router.stats.sweepTime = 0.25;
            router.stats.searchTime = 2.0;
            return router;
        }
    };

    /** A loop result in which refinement ran: q* straight (bend radius +inf), objective NaN. */
    RoutingLoopResult refinedLoop(const RouterResult &router, LoopStatus status)
    {
        RoutingLoopResult loop;
        loop.status = status;
        loop.message = "a weight passed its limit";
        loop.optimizer = "ipopt";
        loop.router = router;
        loop.refined = true;
        loop.finalWeights = {0.5, 0.25, 0.0, 2.0};
        loop.after.lengthScale = 0.995;
        loop.after.twistStart = 0.1;
        loop.after.twistGoal = -0.2;
        loop.after.length = 373.0;
        loop.after.minBendRadius = kInfinity;
        loop.after.minClearance = 0.75;
        loop.after.contactEnergy = 0.0;
        loop.after.objective = std::nan("");
        loop.after.feasible = true;
        loop.after.samples = {{0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.0, 3.0},
                              {1.0, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX(), 0.02, -kInfinity}};
        loop.before.length = 374.0;
        loop.before.minBendRadius = 30.0;
        loop.before.minClearance = -0.5;
        loop.before.contactEnergy = 2.5;
        LoopIteration it;
        it.index = 0;
        it.routerStatus = RouterStatus::Solved;
        it.action = FeedbackAction::ContactUpdate;
        it.minBendRadius = kInfinity;
        it.evaluations = 12;
        loop.iterations = {it};
        loop.feedbackIterations = 0;
        loop.timings.refine = 3.5;
        return loop;
    }
}  // namespace

TEST(RouteResultBuilder, NominalPartMatchesTheFirstPrinciplesFixture)
{
    BuilderFixture f;
    const NominalResult built = buildNominalResult(f.route, 400.0, f.scenario.component, *f.world);
    RouteResult reference = test::routeResult(f.route, f.scenario, *f.world);
    const NominalResult &expected = test::nominalOf(reference);
    EXPECT_EQ(built.length, expected.length);
    EXPECT_EQ(built.cost, 400.0);
    EXPECT_EQ(built.minBendRadius, 20.0);
    EXPECT_DOUBLE_EQ(built.minStraightLength, 60.0);  // interior 60, ends 2 × 80
    EXPECT_EQ(built.minClearance, expected.minClearance);
    EXPECT_EQ(built.bends, 3);
    ASSERT_EQ(built.segments.size(), expected.segments.size());
    for (std::size_t i = 0; i < built.segments.size(); ++i)
    {
        EXPECT_EQ(built.segments[i].type, expected.segments[i].type);
        EXPECT_EQ(built.segments[i].start, expected.segments[i].start);
        EXPECT_EQ(built.segments[i].end, expected.segments[i].end);
        EXPECT_LT((built.segments[i].endTangent - expected.segments[i].endTangent).norm(), 1e-12);
    }
    ASSERT_EQ(built.samples.size(), expected.samples.size());
    EXPECT_GE(built.samples.size(), static_cast<std::size_t>(std::ceil(built.length / kSampleSpacing)) + 1);
    for (std::size_t i = 0; i < built.samples.size(); ++i)
    {
        EXPECT_EQ(built.samples[i].position, expected.samples[i].position);
        EXPECT_EQ(built.samples[i].clearance, expected.samples[i].clearance);
    }
    EXPECT_DOUBLE_EQ(built.samples[100].curvature, 1.0 / 20.0);  // s = 100 lies on the first arc (R 20)
    EXPECT_DOUBLE_EQ(built.samples[50].curvature, 0.0);

    // A straight route has no arc: min bend radius and min straight are +inf (null in route.json).
    Route straight;
    straight.append(ConstructionSegment::line(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 50.0));
    const NominalResult line = buildNominalResult(straight, 50.0, f.scenario.component, *f.world);
    EXPECT_TRUE(std::isinf(line.minBendRadius));
    EXPECT_TRUE(std::isinf(line.minStraightLength));
    EXPECT_EQ(line.bends, 0);
}

TEST(RouteResultBuilder, SolvedNominalOnlyRunHasNoRefinedPartAndTheCallersTimes)
{
    BuilderFixture f;
    f.scenario.routing.strategy = SearchStrategy::BiDijkstra;
    f.scenario.routing.sweep = false;
    const RouteResult result = buildRouteResult(f.scenario, *f.world, f.solved(), nullptr, RunTimes{1.5, 9.0});
    EXPECT_EQ(result.format, "flexroute-route/1");
    EXPECT_EQ(result.scenario, "three-bends");
    EXPECT_EQ(result.status, ResultStatus::Solved);
    EXPECT_EQ(result.message, "");
    ASSERT_EQ(result.components.size(), 1u);
    const ComponentResult &c = result.components.front();
    EXPECT_EQ(c.name, "three-bends");
    EXPECT_EQ(c.status, result.status);
    ASSERT_TRUE(c.nominal);
    EXPECT_EQ(c.nominal->cost, f.route.length() + 12.5);
    EXPECT_FALSE(c.refined);
    EXPECT_EQ(c.stats.strategy, SearchStrategy::BiDijkstra);
    EXPECT_FALSE(c.stats.sweep);
    EXPECT_EQ(c.stats.heapExtractions, 341u);
    EXPECT_EQ(c.stats.heapSize, 6170u);
    EXPECT_EQ(c.stats.roadmapNodes, 51234u);
    EXPECT_EQ(c.stats.edgesChecked, 80321u);
    EXPECT_EQ(c.stats.collidingExtractions, 4u);
    EXPECT_EQ(c.stats.routeNodes, 5u);
    EXPECT_EQ(c.stats.exclusionFactor, 1.25);
    EXPECT_EQ(c.stats.time.prepare, 2.0);  // the world's 1.5 s and the router's own 0.5 s
    EXPECT_EQ(c.stats.time.sweep, 0.25);
    EXPECT_EQ(c.stats.time.search, 2.0);
    EXPECT_EQ(c.stats.time.refine, 0.0);
    EXPECT_EQ(c.stats.time.total, 9.0);
}

TEST(RouteResultBuilder, NoRouteCarriesTheRouterStatusInTheMessage)
{
    BuilderFixture f;
    RouterResult router;
    router.status = RouterStatus::TimeLimit;
    router.message = "routing.time_limit of 60 s ran out";
    const RouteResult result = buildRouteResult(f.scenario, *f.world, router, nullptr, {});
    EXPECT_EQ(result.status, ResultStatus::NoRoute);
    EXPECT_EQ(result.message, "time_limit: routing.time_limit of 60 s ran out");
    EXPECT_FALSE(result.components.front().nominal);
    EXPECT_EQ(writeRouteJson(result).find("\"nominal\""), std::string::npos);
}

TEST(RouteResultBuilder, NoRouteCarriesTheRoutersProofIntoStatsAndTheFile)
{
    BuilderFixture f;
    for (NoRouteProof proof : {NoRouteProof::NoFreeTube, NoRouteProof::RoadmapExhausted, NoRouteProof::TimeLimit,
                               NoRouteProof::MemoryLimit})
    {
        RouterResult router;
        router.status = proof == NoRouteProof::TimeLimit     ? RouterStatus::TimeLimit
                        : proof == NoRouteProof::MemoryLimit ? RouterStatus::MemoryLimit
                                                             : RouterStatus::NoRoute;
        router.stats.proof = proof;
        router.message = "no route";
        const RouteResult result = buildRouteResult(f.scenario, *f.world, router, nullptr, {});
        EXPECT_EQ(result.components.front().stats.proof, proof);
        EXPECT_NE(writeRouteJson(result).find(std::string("\"proof\": \"") + toString(proof) + "\""), std::string::npos)
            << toString(proof);
        EXPECT_EQ(readRouteJson(writeRouteJson(result)).components.front().stats.proof, proof);
    }
    // A solved route rests on no proof: the key is absent.
    const RouteResult solved = buildRouteResult(f.scenario, *f.world, f.solved(), nullptr, {});
    EXPECT_EQ(solved.components.front().stats.proof, NoRouteProof::None);
    EXPECT_EQ(writeRouteJson(solved).find("\"proof\""), std::string::npos);
}

TEST(RouteResultBuilder, RefinedPartAndMessageComeFromTheLoop)
{
    BuilderFixture f;
    const RouterResult router = f.solved();
    const RoutingLoopResult loop = refinedLoop(router, LoopStatus::NotAccepted);
    const RouteResult result = buildRouteResult(f.scenario, *f.world, router, &loop, {});
    EXPECT_EQ(result.message, "a weight passed its limit");  // not accepted: the loop says why
    const ComponentResult &c = result.components.front();
    ASSERT_TRUE(c.refined);
    const RefinedResult &r = *c.refined;
    EXPECT_EQ(r.design.lengthScale, 0.995);
    EXPECT_EQ(r.design.twistGoal, -0.2);
    EXPECT_EQ(r.figures.length, 373.0);
    EXPECT_TRUE(std::isinf(r.figures.minBendRadius));
    EXPECT_EQ(r.figures.minClearance, 0.75);
    EXPECT_TRUE(r.figures.feasible);
    EXPECT_TRUE(std::isinf(r.objective) && r.objective > 0);  // NaN is null in route.json, +inf here
    ASSERT_EQ(r.samples.size(), 2u);
    EXPECT_EQ(r.samples[1].curvature, 0.02);
    EXPECT_TRUE(std::isinf(r.samples[1].clearance) && r.samples[1].clearance > 0);
    EXPECT_EQ(r.status, "not_accepted");
    EXPECT_EQ(r.optimizer, "ipopt");
    ASSERT_TRUE(r.weights);
    EXPECT_EQ(r.weights->bend, 2.0);
    EXPECT_EQ(r.before.minBendRadius, 30.0);
    EXPECT_EQ(r.before.contactEnergy, 2.5);
    ASSERT_EQ(r.iterations.size(), 1u);
    EXPECT_EQ(r.iterations[0].routerStatus, "solved");
    EXPECT_EQ(r.iterations[0].action, "contact");
    EXPECT_EQ(r.iterations[0].evaluations, 12);
    EXPECT_EQ(c.stats.time.refine, 3.5);

    const RoutingLoopResult accepted = refinedLoop(router, LoopStatus::Accepted);
    EXPECT_EQ(buildRouteResult(f.scenario, *f.world, router, &accepted, {}).message, "");
    RoutingLoopResult nominalOnly = refinedLoop(router, LoopStatus::NominalOnly);
    nominalOnly.refined = false;
    nominalOnly.message = "no material: nominal route only";
    const RouteResult unrefined = buildRouteResult(f.scenario, *f.world, router, &nominalOnly, {});
    EXPECT_EQ(unrefined.message, "no material: nominal route only");
    EXPECT_FALSE(unrefined.components.front().refined);
    EXPECT_THROW(buildRefinedResult(nominalOnly), InvalidArgument);
}

TEST(RouteResultBuilder, BuiltResultEqualsItsFileReadBack)
{
    BuilderFixture f;
    const RouterResult router = f.solved();
    const RoutingLoopResult loop = refinedLoop(router, LoopStatus::TimeLimit);
    const RouteResult built = buildRouteResult(f.scenario, *f.world, router, &loop, RunTimes{0.125, 4.0});
    const std::string text = writeRouteJson(built);
    const RouteResult read = readRouteJson(text);
    EXPECT_EQ(writeRouteJson(read), text);
    // What the file does not hold explicitly is derived the same way on both sides.
    const NominalResult &a = *built.components.front().nominal, &b = *read.components.front().nominal;
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (std::size_t i = 0; i < a.segments.size(); ++i)
    {
        EXPECT_EQ(a.segments[i].startTangent, b.segments[i].startTangent) << i;
        EXPECT_EQ(a.segments[i].endTangent, b.segments[i].endTangent) << i;
        EXPECT_EQ(a.segments[i].radius, b.segments[i].radius) << i;
    }
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (std::size_t i = 0; i < a.samples.size(); ++i)
        EXPECT_EQ(a.samples[i].curvature, b.samples[i].curvature) << i;
}
