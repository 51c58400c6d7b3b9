// verifyRoute's nominal.cost check: Eq. 12 recomputed from route.json's pieces (RoutingCost) equals
// the router's cost, exactly without the clearance term and within the stated quadrature bound
// with it; a cost off by more is caught.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "result/ResultTestSupport.h"
#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/RoutingCost.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/result/RouteVerifier.h"
#include "flexroute/scenarios/ScenarioReader.h"

using namespace flexroute;

namespace
{
    const RouteViolation *costViolation(const VerificationReport &report)
    {
        for (const RouteViolation &v : report.violations)
            if (v.where == "nominal.cost")
                return &v;
        return nullptr;
    }

    /** The router's Eq. 12 of \e route: per construction segment, at the scenario's quadrature step. */
    double routerCost(const Scenario &scenario, const World &world, const Route &route)
    {
        const RoutingCost cost(scenario.routing.weights, scenario.component.radius, scenario.routing.quadratureStep(),
                               [&world](const Eigen::Vector3d &p) { return world.clearanceCost(p); });
        return cost.routeCost(route);
    }
}  // namespace

TEST(VerifyCost, WithoutClearanceTermTheCostMustBeEq12Exactly)
{
    Scenario scenario = test::threeBendScenario();
    scenario.routing.weights = RoutingWeights{1.5, 0.0, 10.0};
    const auto world = World::build(scenario);
    const Route route = test::threeBendRoute();
    RouteResult result = test::routeResult(route, scenario, *world);
    const double expected = 1.5 * route.length() + 30.0;  // three bends
    test::nominalOf(result).cost = expected;
    EXPECT_EQ(costViolation(verifyRoute(scenario, *world, result)), nullptr);
    for (double lie : {expected + 0.5, expected - 0.5, 1.5 * route.length()})
    {
        test::nominalOf(result).cost = lie;
        const VerificationReport report = verifyRoute(scenario, *world, result);
        const RouteViolation *v = costViolation(report);
        ASSERT_NE(v, nullptr) << lie;
        EXPECT_EQ(v->check, "figures");
        EXPECT_NEAR(v->required, expected, 1e-9);
        EXPECT_EQ(v->actual, lie);
    }
}

TEST(VerifyCost, ClearanceTermIsRecomputedWithinTheQuadratureBound)
{
    // The hand-made route past the sphere, costed as the router costs it (Simpson per construction
    // segment at h/4): route.json merges the first line with the first bend's leg, so the verifier's
    // per-piece sum differs by quadrature error only (0.04 of 265 here), inside the bound (7.4: it
    // holds for kinked φ, so it is loose for smooth ones); a clearance term 10 % off is outside it.
    // Spheres close to the first straight run and to the second bend, so that φ varies along it.
    Scenario scenario = test::threeBendScenario({{SphereSpec{Eigen::Vector3d(50, 12, 0), 4.0}, "obstacles[0].sphere"},
                                                 {SphereSpec{Eigen::Vector3d(112, 100, 50), 4.0}, "obstacles[1].sphere"}});
    scenario.routing.weights = RoutingWeights{1.0, 20.0, 10.0};
    const auto world = World::build(scenario);
    const Route route = test::threeBendRoute();
    RouteResult result = test::routeResult(route, scenario, *world);
    const double cost = routerCost(scenario, *world, route);
    const double withoutClearance = route.length() + 30.0;
    const double clearanceTerm = cost - withoutClearance;
    ASSERT_GT(clearanceTerm, 0.05 * cost);  // the clearance term matters
    test::nominalOf(result).cost = cost;
    const VerificationReport report = verifyRoute(scenario, *world, result);
    EXPECT_EQ(costViolation(report), nullptr) << report.text();
    for (double factor : {1.1, 0.9})
    {
        test::nominalOf(result).cost = withoutClearance + factor * clearanceTerm;
        const VerificationReport lie = verifyRoute(scenario, *world, result);  // the violation points into it
        const RouteViolation *v = costViolation(lie);
        ASSERT_NE(v, nullptr) << factor;
        EXPECT_NEAR(v->required, cost, 1e-3 * clearanceTerm);
    }
}

TEST(VerifyCost, RoutersCostWithClearanceWeightPasses)
{
    // End to end: the router's own route and cost on wall-hole with w_phi > 0 and w_N > 0.
    Scenario scenario = readScenario(std::string(FLEXROUTE_SOURCE_DIR) + "/scenarios/wall-hole.yaml");
    scenario.routing.weights = RoutingWeights{1.0, 0.5, 20.0};
    const auto world = World::build(scenario);
    NominalRouter router(makeWorldEnvironment(world, scenario.component), RouteRequest::fromScenario(scenario),
                         scenario.routing);
    const RouterResult result = router.solve();
    ASSERT_TRUE(result.solved()) << result.message;
    RouteResult document = test::routeResult(result.route, scenario, *world);
    test::nominalOf(document).cost = result.cost;
    const VerificationReport report = verifyRoute(scenario, *world, document);
    EXPECT_EQ(costViolation(report), nullptr) << report.text();
    EXPECT_GT(result.cost, result.route.length() + 20.0 * result.route.bendCount());
}
