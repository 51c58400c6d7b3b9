// simulateRoute (loop/Simulation.h): the equilibrium at a given design without optimisation, checked
// against the clamped-clamped beam's closed form and against the routing loop's own start-design
// equilibrium; routeFromPieces / requireRouteAtPorts against hand-built routes; bad input.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/geometry/ConstructionSegment.h"
#include "flexroute/loop/FeedbackLoop.h"
#include "flexroute/loop/Simulation.h"
#include "flexroute/scenarios/ScenarioReader.h"

namespace flexroute
{
    namespace
    {
        /** A 600 mm straight span along +x, no obstacles; EI 5 N m², 0.1 kg/m, r 3 mm. */
        const std::string kSpanScenario = R"(format: flexroute-scenario/1
name: span
bounds: {min: [-50, -100, -100], max: [650, 100, 100]}
component:
  radius: 3
  min_bend_radius: 30
  min_straight_length: 10
  material: {bending_stiffness: 5.0, mass_per_length: 0.1}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [600, 0, 0], direction: [1, 0, 0]}
refinement: {elements: 100}
)";

        const Scenario &spanScenario()
        {
            static const Scenario scenario = parseScenario(kSpanScenario, "span.yaml", "");
            return scenario;
        }

        const World &spanWorld()
        {
            static const std::shared_ptr<const World> world = World::build(spanScenario());
            return *world;
        }

        RouterResult solvedRoute(Route route)
        {
            RouterResult result;
            result.status = RouterStatus::Solved;
            result.route = std::move(route);
            result.cost = result.route.length();
            return result;
        }

        RouterResult straightSpan()
        {
            return solvedRoute(Route({ConstructionSegment::line({0, 0, 0}, {1, 0, 0}, 600.0)}));
        }

        /** An S through two bends with legs, as the router builds them. */
        Route sRoute()
        {
            const Eigen::Vector3d x(1, 0, 0), y(0, 1, 0);
            const ConstructionSegment first = ConstructionSegment::bend({0, 0, 0}, x, (x + y).normalized(), 40, 20, 15);
            const ConstructionSegment second =
                ConstructionSegment::bend(first.end(), (x + y).normalized(), x, 60, 10, 25);
            return Route({first, second});
        }

        double lowestZ(const RefinedShape &shape)
        {
            double z = 0.0;
            for (const RefinedSample &sample : shape.samples)
                z = std::min(z, sample.position.z());
            return z;
        }
    }  // namespace

    TEST(Simulation, ClampedSpanSagsAsTheBeamFormulaSays)
    {
        const RoutingLoopResult result =
            simulateRoute(spanScenario(), spanWorld(), straightSpan(), SimulationDesign{}, LoopWeights{});
        ASSERT_EQ(result.status, LoopStatus::Simulated) << result.message;
        ASSERT_TRUE(result.refined);
        // Clamped at both ends under its weight: mid-span deflection w L^4 / (384 EI).
        const double w = 0.1 * 9.81, L = 0.6, EI = 5.0;
        const double expectedSagMm = 1e3 * w * std::pow(L, 4) / (384.0 * EI);
        EXPECT_NEAR(-lowestZ(result.after), expectedSagMm, 5e-3 * expectedSagMm);
        EXPECT_TRUE(result.after.feasible);
        EXPECT_EQ(std::string(toString(result.status)), "simulated");
        EXPECT_EQ(result.optimizer, "none");
        EXPECT_EQ(result.feedbackIterations, 0);
        EXPECT_TRUE(result.iterations.empty());
        EXPECT_DOUBLE_EQ(result.after.lengthScale, 1.0);
        EXPECT_EQ(result.before.samples.size(), result.after.samples.size());
        // ends held at the ports
        EXPECT_LT((result.after.samples.front().position - Eigen::Vector3d(0, 0, 0)).norm(), 1e-9);
        EXPECT_LT((result.after.samples.back().position - Eigen::Vector3d(600, 0, 0)).norm(), 1e-9);
    }

    TEST(Simulation, TheDesignActsOnTheRod)
    {
        // A longer rod (λ = 1.02) between the same ports sags far more than the clamped beam.
        SimulationDesign longer;
        longer.lengthScale = 1.02;
        const RoutingLoopResult result =
            simulateRoute(spanScenario(), spanWorld(), straightSpan(), longer, LoopWeights{});
        ASSERT_EQ(result.status, LoopStatus::Simulated) << result.message;
        EXPECT_DOUBLE_EQ(result.after.lengthScale, 1.02);
        // Inextensible approximation: the 12 mm of extra length buckles the span out of the line.
        EXPECT_GT(result.after.length, 611.0);
        EXPECT_LT(result.after.length, 613.0);
    }

    TEST(Simulation, AtTheStartDesignItIsTheLoopsStartEquilibrium)
    {
        const Scenario scenario = readScenario(FLEXROUTE_SOURCE_DIR "/scenarios/three-tori.yaml");
        const std::shared_ptr<const World> world = World::build(scenario);
        const RoutingLoopResult loop = runRoutingLoop(scenario, *world);
        ASSERT_TRUE(loop.refined);
        const SimulationDesign start{loop.before.lengthScale, loop.before.twistStart, loop.before.twistGoal};
        const RoutingLoopResult simulated = simulateRoute(scenario, *world, loop.router, start, loop.finalWeights);
        ASSERT_EQ(simulated.status, LoopStatus::Simulated) << simulated.message;
        ASSERT_EQ(simulated.after.samples.size(), loop.before.samples.size());
        // The same cold solve as the refiner's q: bit for bit.
        for (std::size_t i = 0; i < loop.before.samples.size(); ++i)
            ASSERT_EQ(simulated.after.samples[i].position, loop.before.samples[i].position) << "sample " << i;
        EXPECT_EQ(simulated.after.minClearance, loop.before.minClearance);
        EXPECT_EQ(simulated.after.minBendRadius, loop.before.minBendRadius);
    }

    TEST(Simulation, RouteFromPiecesRebuildsTheRoute)
    {
        const Route original = sRoute();
        const Route rebuilt = routeFromPieces(original.pieces());
        EXPECT_NEAR(rebuilt.length(), original.length(), 1e-9);
        EXPECT_EQ(rebuilt.bendCount(), original.bendCount());
        for (double s = 0.0; s <= original.length(); s += 0.5)
        {
            const CurvePoint a = original.evaluate(s), b = rebuilt.evaluate(s);
            ASSERT_LT((a.position - b.position).norm(), 1e-9) << "s = " << s;
            ASSERT_LT((a.tangent - b.tangent).norm(), 1e-9) << "s = " << s;
        }
        EXPECT_DOUBLE_EQ(rebuilt.minBendRadius(), 40.0);
    }

    TEST(Simulation, RouteFromPiecesNamesTheBrokenPiece)
    {
        std::vector<CurvePiece> pieces = sRoute().pieces();
        ASSERT_GE(pieces.size(), 3u);
        pieces[2].start += Eigen::Vector3d(0, 0, 0.01);
        pieces[2].end += Eigen::Vector3d(0, 0, 0.01);
        try
        {
            routeFromPieces(pieces);
            FAIL() << "a gap of 0.01 mm was accepted";
        }
        catch (const InvalidArgument &error)
        {
            EXPECT_EQ(std::string(error.what()).rfind("segments[2]: ", 0), 0u) << error.what();
        }
        EXPECT_THROW(routeFromPieces({}), InvalidArgument);
    }

    TEST(Simulation, RouteMustEndAtThePorts)
    {
        const Route span = straightSpan().route;
        EXPECT_NO_THROW(requireRouteAtPorts(span, spanScenario()));
        Scenario moved = spanScenario();
        moved.goal.position.z() = 1e-3;
        EXPECT_THROW(requireRouteAtPorts(span, moved), InvalidArgument);
        Scenario turned = spanScenario();
        turned.start.direction = Eigen::Vector3d(1, 1e-4, 0).normalized();
        try
        {
            requireRouteAtPorts(span, turned);
            FAIL() << "a turned start port was accepted";
        }
        catch (const InvalidArgument &error)
        {
            EXPECT_NE(std::string(error.what()).find("start"), std::string::npos) << error.what();
        }
    }

    TEST(Simulation, BadInputIsRejected)
    {
        for (const SimulationDesign design : {SimulationDesign{0.4, 0, 0}, SimulationDesign{2.1, 0, 0},
                                              SimulationDesign{std::nan(""), 0, 0}, SimulationDesign{1, kInfinity, 0},
                                              SimulationDesign{1, 0, std::nan("")}})
        {
            EXPECT_THROW(design.validate(), InvalidArgument);
            EXPECT_THROW(simulateRoute(spanScenario(), spanWorld(), straightSpan(), design, LoopWeights{}),
                         InvalidArgument);
        }
        Scenario noMaterial = spanScenario();
        noMaterial.component.material.reset();
        EXPECT_THROW(simulateRoute(noMaterial, spanWorld(), straightSpan(), SimulationDesign{}, LoopWeights{}),
                     InvalidArgument);
        EXPECT_THROW(simulateRoute(spanScenario(), spanWorld(), RouterResult{}, SimulationDesign{}, LoopWeights{}),
                     InvalidArgument);
        LoopOptions tiny;
        tiny.refineMemoryLimit = 1024;
        EXPECT_THROW(simulateRoute(spanScenario(), spanWorld(), straightSpan(), SimulationDesign{}, LoopWeights{}, tiny),
                     InvalidArgument);
    }

    TEST(Simulation, ARaisedFlagCancels)
    {
        const std::atomic<bool> cancel{true};
        const RoutingLoopResult result =
            simulateRoute(spanScenario(), spanWorld(), straightSpan(), SimulationDesign{}, LoopWeights{}, {}, &cancel);
        EXPECT_EQ(result.status, LoopStatus::Cancelled);
        EXPECT_FALSE(result.refined);
    }
}  // namespace flexroute
