// report.md and the bundle of engineer outputs built from a route result.
#include <gtest/gtest.h>

#include "result/ResultTestSupport.h"
#include "flexroute/common/Errors.h"
#include "flexroute/outputs/ReportWriter.h"
#include "flexroute/result/RouteJsonReader.h"
#include "flexroute/result/RouteJsonWriter.h"

using namespace flexroute;

TEST(Report, HoldsConstraintsFiguresBendTableRuleCheckAndTimings)
{
    const Scenario scenario = test::threeBendScenario();
    const auto world = World::build(scenario);
    const RouteResult result = test::routeResult(test::threeBendRoute(), scenario, *world);
    const VerificationReport verification = verifyRoute(scenario, *world, result);
    const std::string md = reportMarkdown(scenario, result, &verification);
    for (const char *text : {"# flexroute report: three-bends", "| component radius | 2 mm |", "| clearance | 1 mm",
                             "| min bend radius r_min | 20 mm |", "| allowed bend radii | 20, 30 mm |",
                             "| min straight l_min | 10 mm", "| length | 374.248 mm |", "| bends | 3 |",
                             "| min straight (ends doubled) | 60.000 mm |", "| 2 | 60.000 | 90.000 | 90.000 | 20.000 |",
                             "| 3 | 60.000 | -90.000 | 90.000 | 20.000 |", "| final | 80.000 |", "Cut length: 374.248 mm",
                             "PASS collision", "route verified", "## Timings", "| search | 0.200 |"})
        EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
}

TEST(Report, NoRouteGivesStatusAndMessageOnly)
{
    const Scenario scenario = test::threeBendScenario();
    RouteResult result;
    result.scenario = scenario.name;
    result.status = ResultStatus::NoRoute;
    result.message = "time limit reached";
    result.components.push_back({scenario.name, ResultStatus::NoRoute, result.message, std::nullopt, std::nullopt, {}});
    const std::string md = reportMarkdown(scenario, result);
    EXPECT_NE(md.find("**no_route** — time limit reached"), std::string::npos) << md;
    EXPECT_EQ(md.find("Bend table"), std::string::npos);
}

TEST(Report, EngineerOutputsBundleEveryFile)
{
    const Scenario scenario = test::threeBendScenario();
    const auto world = World::build(scenario);
    const RouteResult result = test::routeResult(test::threeBendRoute(), scenario, *world);
    const auto files = engineerOutputs(scenario, *world, result);
    std::vector<std::string> names;
    for (const auto &[name, contents] : files)
    {
        names.push_back(name);
        EXPECT_FALSE(contents.empty()) << name;
    }
    EXPECT_EQ(names, (std::vector<std::string>{"bends.csv", "clearance.csv", "clearance.svg", "component.stl", "component.glb",
                                               "route.vtp", "viewer.html", "report.md"}));
    // Deterministic: the same input gives the same bytes.
    const auto again = engineerOutputs(scenario, *world, result);
    for (std::size_t i = 0; i < files.size(); ++i)
        EXPECT_EQ(files[i].second, again[i].second) << files[i].first;
}

TEST(Report, RefinedColumnShowsTheRefinedFiguresAndDashesForNull)
{
    const Scenario scenario = test::threeBendScenario();
    const auto world = World::build(scenario);
    RouteResult result = test::routeResult(test::threeBendRoute(), scenario, *world);
    RefinedResult refined;
    refined.figures = {376.5, kInfinity, 0.25, 0.125, true};  // a straight rod: no bend radius (null)
    refined.feedbackIterations = 2;
    refined.samples = test::nominalOf(result).samples;
    result.components.front().refined = refined;
    const std::string md = reportMarkdown(scenario, result);
    for (const char *text : {"| figure | nominal | refined |", "| length | 374.248 mm | 376.500 mm |", "| bends | 3 | — |",
                             "| min bend radius | 20.000 mm | — |", "| min clearance | ", " | 0.250 mm |",
                             "| feasible | — | yes |", "| feedback iterations | — | 2 |", "| contact energy | — | 0.125 |"})
        EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
}

TEST(Report, EngineerOutputsOfTheFileReadBackEqualThoseOfTheResult)
{
    const Scenario scenario = test::threeBendScenario();
    const auto world = World::build(scenario);
    const RouteResult result = test::routeResult(test::threeBendRoute(), scenario, *world);
    const auto files = engineerOutputs(scenario, *world, result);
    const auto fromFile = engineerOutputs(scenario, *world, readRouteJson(writeRouteJson(result)));
    ASSERT_EQ(files.size(), fromFile.size());
    for (std::size_t i = 0; i < files.size(); ++i)
        EXPECT_EQ(files[i].second, fromFile[i].second) << files[i].first;
}

TEST(Report, EngineerOutputsNeedANominalRoute)
{
    const Scenario scenario = test::threeBendScenario();
    const auto world = World::build(scenario);
    RouteResult result = test::routeResult(test::threeBendRoute(), scenario, *world);
    result.status = result.components.front().status = ResultStatus::NoRoute;
    result.components.front().nominal.reset();
    EXPECT_THROW(engineerOutputs(scenario, *world, result), InvalidArgument);
}
