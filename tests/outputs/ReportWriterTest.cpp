// report.md and the bundle of engineer outputs built from a route.json.
#include <gtest/gtest.h>

#include "result/ResultTestSupport.h"
#include "flexroute/outputs/ReportWriter.h"

using namespace flexroute;

TEST(Report, HoldsConstraintsFiguresBendTableRuleCheckAndTimings)
{
    const Scenario scenario = test::threeBendScenario();
    const auto world = World::build(scenario);
    const nlohmann::json json = test::routeJson(test::threeBendRoute(), scenario, *world);
    const VerificationReport verification = verifyRoute(scenario, *world, json);
    const std::string md = reportMarkdown(scenario, json, &verification);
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
    const nlohmann::json json{{"format", "flexroute-route/1"}, {"status", "no_route"}, {"message", "time limit reached"}};
    const std::string md = reportMarkdown(scenario, json);
    EXPECT_NE(md.find("**no_route** — time limit reached"), std::string::npos) << md;
    EXPECT_EQ(md.find("Bend table"), std::string::npos);
}

TEST(Report, EngineerOutputsBundleEveryFile)
{
    const Scenario scenario = test::threeBendScenario();
    const auto world = World::build(scenario);
    const nlohmann::json json = test::routeJson(test::threeBendRoute(), scenario, *world);
    const auto files = engineerOutputs(scenario, *world, json);
    std::vector<std::string> names;
    for (const auto &[name, contents] : files)
    {
        names.push_back(name);
        EXPECT_FALSE(contents.empty()) << name;
    }
    EXPECT_EQ(names, (std::vector<std::string>{"bends.csv", "clearance.csv", "clearance.svg", "component.stl", "component.glb",
                                               "route.vtp", "viewer.html", "report.md"}));
    // Deterministic: the same input gives the same bytes.
    const auto again = engineerOutputs(scenario, *world, json);
    for (std::size_t i = 0; i < files.size(); ++i)
        EXPECT_EQ(files[i].second, again[i].second) << files[i].first;
}
