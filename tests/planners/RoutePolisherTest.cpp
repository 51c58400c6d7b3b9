// RoutePolisher and CornerPath: the bend table round trip, the moves on hand-computed cases, and the
// guarantees (never dearer, never breaking a rule) on randomized scenes against the exact checks.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/geometry/Steering.h"
#include "flexroute/planners/CornerPath.h"
#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/RoutePolisher.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/scenarios/World.h"

using namespace flexroute;

namespace polishtest
{
    /** The route through the waypoint poses, each pair joined by exact steering. */
    Route steeredThrough(const std::vector<Pose> &poses, const Steering &steering)
    {
        Route route;
        for (std::size_t i = 0; i + 1 < poses.size(); ++i)
        {
            const SteeredPath path = steering.steer(poses[i], poses[i + 1]);
            EXPECT_TRUE(path.connected());
            route.append(path.toRoute());
        }
        return route;
    }

    /** A world without obstacles: every tube is free, nothing is near. */
    RoutingEnvironment freeEnvironment(double tubeRadius)
    {
        RoutingEnvironment environment;
        environment.bounds.min = Eigen::Vector3d(-200, -300, -300);
        environment.bounds.max = Eigen::Vector3d(700, 300, 300);
        environment.isSegmentFree = [](const ConstructionSegment &) { return true; };
        environment.closestBelow = [](const Eigen::Vector3d &, double limit) {
            DistanceResult none;
            none.distance = limit;
            none.normal = Eigen::Vector3d::Zero();
            return none;
        };
        environment.freeDistance = tubeRadius * (1.0 + World::kTubeTolerance);
        return environment;
    }

    RouteRequest requestOf(const Pose &start, const Pose &goal, const ManufacturingRules &rules, double radius)
    {
        RouteRequest request;
        request.start = start;
        request.goal = goal;
        request.rules = rules;
        request.tubeRadius = radius;
        return request;
    }

    RoutingCost lengthCost(double radius)
    {
        return RoutingCost(RoutingWeights{1.0, 0.0, 0.0}, radius, 2.5, nullptr);
    }

    /** The shortest planar S of two arcs of radius r turning by θ and back, joined by a straight of
        s >= l_min, between parallel ports X apart along and Y across: L(θ) = X + 2rθ − 2r·sinθ +
        s·(1 − cosθ) with s = (Y − 2r(1 − cosθ)) / sinθ, minimised by a dense scan and a golden-section
        refinement over θ. */
    double shortestPlanarS(double X, double Y, double r, double lmin)
    {
        const auto length = [&](double theta) {
            const double s = (Y - 2.0 * r * (1.0 - std::cos(theta))) / std::sin(theta);
            if (s < lmin || X - 2.0 * r * std::sin(theta) - s * std::cos(theta) < lmin)
                return kInfinity;
            return X + 2.0 * r * theta - 2.0 * r * std::sin(theta) + s * (1.0 - std::cos(theta));
        };
        double best = 1e-3;
        for (double theta = 1e-3; theta < 0.5 * kPi; theta += 1e-4)
            if (length(theta) < length(best))
                best = theta;
        double a = best - 1e-4, b = best + 1e-4;
        const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
        for (int i = 0; i < 100; ++i)
        {
            const double c = b - ratio * (b - a), d = a + ratio * (b - a);
            (length(c) < length(d) ? b : a) = length(c) < length(d) ? d : c;
        }
        return length(0.5 * (a + b));
    }

    ObstacleSpec sphereAt(const Eigen::Vector3d &center, double radius)
    {
        SphereSpec sphere;
        sphere.center = center;
        sphere.radius = radius;
        return {sphere, "sphere"};
    }

    ObstacleSpec boxAt(const Eigen::Vector3d &center, const Eigen::Vector3d &size)
    {
        BoxSpec box;
        box.center = center;
        box.size = size;
        return {box, "box"};
    }

    Scenario sceneWith(std::vector<ObstacleSpec> obstacles, const Pose &start, const Pose &goal)
    {
        Scenario s;
        s.name = "polish";
        Bounds b;
        b.min = Eigen::Vector3d(-20, -150, -150);
        b.max = Eigen::Vector3d(420, 150, 150);
        s.bounds = b;
        s.obstacles = std::move(obstacles);
        s.component.radius = 5;
        s.component.clearance = 2;
        s.component.minBendRadius = 40;
        s.component.bendRadii = {40};
        s.component.minStraightLength = 10;
        s.start = start;
        s.goal = goal;
        s.routing.gridSpacing = 10;
        return s;
    }

    /** The exact checks of a route of \e scenario in \e world: rules, ports, continuity, bounds and
        the clearance by the World's exact distance on dense samples (radius on the port legs,
        radius + clearance elsewhere). */
    void expectRuleAbidingAndFree(const Route &route, const Scenario &scenario, const World &world)
    {
        for (const RuleViolation &v : route.checkManufacturing(scenario.component.rules()))
            ADD_FAILURE() << v.message();
        EXPECT_LT((route.startPose().position - scenario.start.position).norm(), 1e-9);
        EXPECT_LT((route.startPose().direction - scenario.start.direction).norm(), 1e-9);
        EXPECT_LT((route.endPose().position - scenario.goal.position).norm(), 1e-9);
        EXPECT_LT((route.endPose().direction - scenario.goal.direction).norm(), 1e-9);
        EXPECT_LT(route.maxJointError().first, 1e-9);
        EXPECT_LT(route.maxJointError().second, 1e-9);
        const Component &c = scenario.component;
        EXPECT_TRUE(world.isRouteFree(route, c.radius + c.clearance, c.radius, 0.5 * c.minStraightLength));
        const double portLeg = 0.5 * c.minStraightLength;
        double worst = kInfinity;
        for (const CurveSample &s : route.sample(0.5))
        {
            const bool onPortLeg = s.s < portLeg || s.s > route.length() - portLeg;
            worst = std::min(worst, world.distance(s.position) - (onPortLeg ? c.radius : c.radius + c.clearance));
            EXPECT_TRUE(world.bounds().contains(s.position.cwiseMax(world.bounds().min).cwiseMin(world.bounds().max)));
            EXPECT_LT((s.position - s.position.cwiseMax(world.bounds().min).cwiseMin(world.bounds().max)).norm(), 1e-9);
        }
        EXPECT_GE(worst, 0.0);
    }
}  // namespace polishtest

using namespace polishtest;

TEST(CornerPath, BendTableRoundTripReproducesTheRoute)
{
    const ManufacturingRules rules(40.0, 10.0);
    const Steering steering(rules);
    const Route route = steeredThrough({Pose::make({0, 0, 0}, {1, 0, 0}), Pose::make({150, 60, 20}, {1, 0.2, 0}),
                                        Pose::make({320, -30, 40}, {0, -1, 0.3})},
                                       steering);
    const CornerPath path = CornerPath::of(route);
    EXPECT_EQ(static_cast<int>(path.cornerCount()), route.bendCount());
    const std::optional<Route> rebuilt = path.toRoute();
    ASSERT_TRUE(rebuilt);
    EXPECT_NEAR(rebuilt->length(), route.length(), 1e-9 * route.length());
    EXPECT_NEAR(path.length(), route.length(), 1e-9 * route.length());
    EXPECT_EQ(rebuilt->startPose().position, route.startPose().position);
    EXPECT_EQ(rebuilt->endPose().position, route.endPose().position);
    EXPECT_TRUE(rebuilt->checkManufacturing(rules).empty());
    EXPECT_GE(path.straightSlack(rules.minStraightLength()), -1e-9);
    for (const double s : {0.1, 0.37, 0.5, 0.81, 0.99})
        EXPECT_LT((rebuilt->evaluate(s * route.length()).position - route.evaluate(s * route.length()).position).norm(),
                  1e-7);
}

TEST(CornerPath, NinetyDegreeCornerHandComputed)
{
    // Start (0,0,0) along +x, goal (100,100,0) along +y, corner (100,0,0), radius 40: T = 40, the
    // straight runs 60 and 60, the length 120 + 20π.
    const CornerPath path(Pose::make({0, 0, 0}, {1, 0, 0}), Pose::make({100, 100, 0}, {0, 1, 0}),
                          {Corner{{100, 0, 0}, 40.0}});
    EXPECT_NEAR(path.turningAngle(1), 0.5 * kPi, 1e-15);
    EXPECT_NEAR(path.tangentLength(1), 40.0, 1e-12);
    EXPECT_NEAR(path.straightLength(0), 60.0, 1e-12);
    EXPECT_NEAR(path.straightLength(1), 60.0, 1e-12);
    EXPECT_NEAR(path.requiredStraight(0, 10.0), 5.0, 0.0);
    const std::optional<Route> route = path.toRoute();
    ASSERT_TRUE(route);
    EXPECT_NEAR(route->length(), 120.0 + 20.0 * kPi, 1e-9);
    // A corner off the rays, or tangents that overlap, is no route.
    EXPECT_FALSE(CornerPath(path.start(), path.goal(), {Corner{{100, 1, 0}, 40.0}}).toRoute());
    EXPECT_FALSE(CornerPath(path.start(), Pose::make({100, 30, 0}, {0, 1, 0}), {Corner{{100, 0, 0}, 40.0}}).toRoute());
}

TEST(RoutePolisher, ZigZagInFreeSpaceCollapsesToTheSteeringPath)
{
    const ManufacturingRules rules(40.0, 10.0);
    const Steering steering(rules);
    const Pose start = Pose::make({0, 0, 0}, {1, 0, 0}), goal = Pose::make({400, 60, 0}, {1, 0, 0});
    const Route zigzag = steeredThrough({start, Pose::make({100, 40, 0}, {1, 0, 0}), Pose::make({200, -40, 0}, {1, 0, 0}),
                                         Pose::make({300, 40, 0}, {1, 0, 0}), goal},
                                        steering);
    ASSERT_GE(zigzag.bendCount(), 6);
    const double radius = 5.0;
    const RoutePolisher polisher(freeEnvironment(radius), requestOf(start, goal, rules, radius), lengthCost(radius), 10.0);
    const RoutePolisher::Result result = polisher.polish(zigzag, zigzag.length());

    const SteeredPath direct = steering.steer(start, goal);
    ASSERT_TRUE(direct.connected());
    EXPECT_TRUE(result.stats.improved);
    EXPECT_GE(result.stats.shortcuts, 1);
    EXPECT_EQ(result.route.bendCount(), 2);
    EXPECT_LE(result.route.length(), direct.length + 1e-9);
    const double reference = shortestPlanarS(400.0, 60.0, 40.0, 10.0);
    EXPECT_NEAR(result.route.length(), reference, 1e-4 * reference);
    EXPECT_NEAR(direct.length, reference, 2e-3 * reference);  // the steering's documented local search
    EXPECT_EQ(result.cost, result.route.length());
    EXPECT_TRUE(polisher.isAcceptable(result.route));
    EXPECT_TRUE(result.route.checkManufacturing(rules).empty());
}

TEST(RoutePolisher, CornerPressedAgainstASphereEndsTangentToItsClearanceSurface)
{
    // A sphere of radius 40 on the line between the ports: the tube (radius 5, clearance 2) must
    // pass it at a centre-line distance of 47 from its centre. The polished route presses against
    // that surface and leaves it along its tangent plane.
    const Eigen::Vector3d centre(200, 0, 0);
    const Scenario scenario =
        sceneWith({sphereAt(centre, 40.0)}, Pose::make({0, 0, 0}, {1, 0, 0}), Pose::make({400, 0, 0}, {1, 0, 0}));
    const std::shared_ptr<const World> world = World::build(scenario);
    RoutingSettings settings = scenario.routing;
    settings.polish = false;
    NominalRouter gridRouter(makeWorldEnvironment(world, scenario.component), RouteRequest::fromScenario(scenario),
                             settings);
    const RouterResult grid = gridRouter.solve();
    ASSERT_TRUE(grid.solved()) << grid.message;
    settings.polish = true;
    NominalRouter router(makeWorldEnvironment(world, scenario.component), RouteRequest::fromScenario(scenario), settings);
    const RouterResult polished = router.solve();
    ASSERT_TRUE(polished.solved()) << polished.message;
    ASSERT_TRUE(polished.stats.polish.improved);
    EXPECT_GE(polished.stats.polish.optimizations, 1);
    EXPECT_LT(polished.cost, grid.cost);
    expectRuleAbidingAndFree(polished.route, scenario, *world);

    double closest = kInfinity;
    CurveSample at;
    for (const CurveSample &s : polished.route.sample(0.05))
        if ((s.position - centre).norm() < closest)
        {
            closest = (s.position - centre).norm();
            at = s;
        }
    // Touching: 47 (the clearance surface) plus the tube test's tolerance (1 %) and the sampling
    // margin, far below the grid route's distance.
    EXPECT_GE(closest, 47.0);
    EXPECT_LE(closest, 47.0 + 0.2);
    double gridClosest = kInfinity;
    for (const CurveSample &s : grid.route.sample(0.05))
        gridClosest = std::min(gridClosest, (s.position - centre).norm());
    EXPECT_GT(gridClosest, closest);
    // Tangent to the sphere there.
    EXPECT_LT(std::abs(at.tangent.dot((at.position - centre).normalized())), 2e-3);
}

/** Randomized scenes in shards (each shard its own seed, so that the shards run in parallel): the
    grid route of each case (routing.polish off) polished as NominalRouter's hook does, against the
    exact checks. */
class RandomScenes : public ::testing::TestWithParam<int>
{
};

TEST_P(RandomScenes, PolishingNeverIncreasesTheCostAndNeverBreaksARule)
{
    const int shard = GetParam();
    std::mt19937 random(20240515u + static_cast<unsigned>(shard));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto between = [&](double a, double b) { return a + (b - a) * unit(random); };
    int cases = 0, improved = 0, fewerBends = 0;
    for (int scene = 0; scene < 5; ++scene)
    {
        std::vector<ObstacleSpec> obstacles;
        const int count = 2 + scene % 3;
        for (int k = 0; k < count; ++k)
        {
            const Eigen::Vector3d centre(between(90, 310), between(-60, 60), between(-60, 60));
            if (unit(random) < 0.5)
                obstacles.push_back(sphereAt(centre, between(15, 40)));
            else
                obstacles.push_back(boxAt(centre, Eigen::Vector3d(between(5, 40), between(20, 120), between(20, 120))));
        }
        Scenario scenario =
            sceneWith(obstacles, Pose::make({0, 0, 0}, {1, 0, 0}), Pose::make({400, 0, 0}, {1, 0, 0}));
        scenario.component.clearance = scene % 2 == 0 ? 0.0 : 2.0;
        scenario.component.bendRadii = scene % 4 < 2 ? std::vector<double>{40} : std::vector<double>{40, 55};
        scenario.routing.gridSpacing = 20;
        scenario.routing.directionResolution = 1 + scene % 2;
        std::shared_ptr<const World> world;
        try
        {
            world = World::build(scenario);
        }
        catch (const InvalidArgument &)
        {
            continue;  // an obstacle on a port: not a routing problem
        }
        for (int ports = 0; ports < 5; ++ports)
        {
            scenario.start = Pose::make({0, between(-50, 50), between(-50, 50)},
                                        {1, between(-0.4, 0.4), between(-0.4, 0.4)});
            scenario.goal = Pose::make({400, between(-50, 50), between(-50, 50)},
                                       {1, between(-0.4, 0.4), between(-0.4, 0.4)});
            RoutingSettings settings = scenario.routing;
            settings.weights = RoutingWeights{1.0, ports % 3 == 1 ? 0.01 : 0.0, ports % 3 == 2 ? 20.0 : 0.0};
            settings.polish = false;
            const RouteRequest request = RouteRequest::fromScenario(scenario);
            const RoutingEnvironment environment = makeWorldEnvironment(world, scenario.component);
            const RouterResult grid = NominalRouter(environment, request, settings).solve();
            if (!grid.solved())
                continue;
            ++cases;
            SCOPED_TRACE("shard " + std::to_string(shard) + " scene " + std::to_string(scene) + " ports " +
                         std::to_string(ports));
            // Eq. 12 as the test computes it, independently of the router's objects.
            const RoutingCost eq12(settings.weights, scenario.component.radius, settings.quadratureStep(),
                                   [&world](const Eigen::Vector3d &p) { return world->clearanceCost(p); });
            ASSERT_NEAR(grid.cost, eq12.routeCost(grid.route), 1e-9 * grid.cost);
            const RoutePolisher polisher(environment, request, eq12, settings.gridSpacing);
            const RoutePolisher::Result polished = polisher.polish(grid.route, grid.cost);
            EXPECT_EQ(polished.stats.gridCost, grid.cost);
            EXPECT_EQ(polished.stats.gridLength, grid.route.length());
            EXPECT_LE(polished.cost, grid.cost);
            EXPECT_EQ(polished.stats.improved, polished.cost < grid.cost);
            EXPECT_NEAR(polished.cost, eq12.routeCost(polished.route), 1e-9 * polished.cost);
            expectRuleAbidingAndFree(polished.route, scenario, *world);
            improved += polished.stats.improved ? 1 : 0;
            fewerBends += polished.route.bendCount() < grid.route.bendCount() ? 1 : 0;
        }
    }
    ::testing::Test::RecordProperty("cases", cases);
    ::testing::Test::RecordProperty("improved", improved);
    ::testing::Test::RecordProperty("fewer_bends", fewerBends);
    EXPECT_GE(cases, 15);            // 25 drawn per shard; a few have an obstacle on a port or no route
    EXPECT_GE(improved, cases / 2);  // the polisher does something on most grid routes
}

// 8 shards of 25 cases: 200 randomized cases in all (the first 2 shards in the sanitized build,
// which is 5-7x slower).
#ifdef FLEXROUTE_SANITIZED
INSTANTIATE_TEST_SUITE_P(RoutePolisher, RandomScenes, ::testing::Range(0, 2));
#else
INSTANTIATE_TEST_SUITE_P(RoutePolisher, RandomScenes, ::testing::Range(0, 8));
#endif

TEST(RoutePolisher, IsDeterministicAndOffReproducesTheGridRoute)
{
    const Scenario scenario = sceneWith({sphereAt({200, 10, -5}, 35.0), boxAt({120, -40, 0}, {10, 60, 200})},
                                        Pose::make({0, 0, 0}, {1, 0, 0}), Pose::make({400, 0, 0}, {1, 0, 0}));
    const std::shared_ptr<const World> world = World::build(scenario);
    const auto solve = [&](bool polish) {
        RoutingSettings settings = scenario.routing;
        settings.polish = polish;
        return NominalRouter(makeWorldEnvironment(world, scenario.component), RouteRequest::fromScenario(scenario),
                             settings)
            .solve();
    };
    const RouterResult a = solve(true), b = solve(true), off = solve(false);
    ASSERT_TRUE(a.solved() && b.solved() && off.solved());
    EXPECT_EQ(a.cost, b.cost);
    ASSERT_EQ(a.route.segmentCount(), b.route.segmentCount());
    for (std::size_t i = 0; i < a.route.segmentCount(); ++i)
    {
        EXPECT_EQ(a.route.segments()[i].end(), b.route.segments()[i].end());
        EXPECT_EQ(a.route.segments()[i].corner(), b.route.segments()[i].corner());
    }
    EXPECT_FALSE(off.stats.polish.ran);
    EXPECT_EQ(a.stats.polish.gridCost, off.cost);
    EXPECT_EQ(a.stats.polish.gridBends, off.route.bendCount());
    EXPECT_LE(a.cost, off.cost);
}
