#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "flexroute/common/Constants.h"
#include "flexroute/scenarios/RoutingSettings.h"
#include "flexroute/scenarios/ScenarioError.h"
#include "flexroute/scenarios/ScenarioReader.h"

using namespace flexroute;

namespace
{
    struct BadSetting
    {
        const char *key;
        std::function<void(RoutingSettings &)> spoil;
    };

    /** validate()'s key of the first broken setting, or "" when it accepts the settings. */
    std::string rejectedKey(const RoutingSettings &settings)
    {
        try
        {
            settings.validate();
            return "";
        }
        catch (const RoutingSettingError &error)
        {
            return error.key();
        }
    }
}  // namespace

TEST(RoutingSettings, DefaultsAreTheDocumentedOnesAndValid)
{
    const RoutingSettings settings;
    EXPECT_EQ(settings.gridSpacing, 10.0);
    EXPECT_EQ(settings.directionResolution, 2);
    EXPECT_EQ(settings.strategy, SearchStrategy::AStarSweep);
    EXPECT_TRUE(settings.sweep);
    EXPECT_EQ(settings.weights.length, 1.0);
    EXPECT_EQ(settings.weights.clearance, 0.0);
    EXPECT_EQ(settings.weights.segments, 0.0);
    EXPECT_EQ(settings.timeLimit, 60.0);
    EXPECT_EQ(rejectedKey(settings), "");
    // clearance_step 0 means h/4.
    EXPECT_EQ(settings.quadratureStep(), 2.5);
    RoutingSettings explicitStep;
    explicitStep.clearanceStep = 0.7;
    EXPECT_EQ(explicitStep.quadratureStep(), 0.7);
}

TEST(RoutingSettings, EachRangeCheckNamesItsKey)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<BadSetting> cases = {
        {"grid_spacing", [](RoutingSettings &s) { s.gridSpacing = 0.0; }},
        {"grid_spacing", [nan](RoutingSettings &s) { s.gridSpacing = nan; }},
        {"direction_resolution", [](RoutingSettings &s) { s.directionResolution = 0; }},
        {"direction_resolution", [](RoutingSettings &s) { s.directionResolution = 17; }},
        {"weights.length", [](RoutingSettings &s) { s.weights.length = -1.0; }},
        {"weights.clearance", [](RoutingSettings &s) { s.weights.clearance = kInfinity; }},
        {"weights.segments", [nan](RoutingSettings &s) { s.weights.segments = nan; }},
        {"time_limit", [](RoutingSettings &s) { s.timeLimit = 0.0; }},
        {"exclusion_start", [](RoutingSettings &s) { s.exclusionStart = -0.1; }},
        {"exclusion_step", [](RoutingSettings &s) { s.exclusionStep = 0.0; }},
        {"port_reach", [](RoutingSettings &s) { s.portReach = -1.0; }},
        {"port_angle", [](RoutingSettings &s) { s.portAngle = 3.2; }},
        {"clearance_step", [](RoutingSettings &s) { s.clearanceStep = -0.5; }},
        {"memory_limit", [](RoutingSettings &s) { s.memoryLimit = 0; }},
        {"threads", [](RoutingSettings &s) { s.threads = 0; }},
    };
    for (const BadSetting &c : cases)
    {
        RoutingSettings settings;
        c.spoil(settings);
        EXPECT_EQ(rejectedKey(settings), c.key);
    }
    // The limits themselves are accepted.
    RoutingSettings edge;
    edge.directionResolution = 16;
    edge.portAngle = kPi;
    edge.exclusionStart = 0.0;
    edge.weights = RoutingWeights{0.0, 0.0, 0.0};
    EXPECT_EQ(rejectedKey(edge), "");
}

TEST(RoutingSettings, ErrorSaysKeyValueAndRequirement)
{
    RoutingSettings settings;
    settings.gridSpacing = -2.5;
    try
    {
        settings.validate();
        FAIL() << "grid_spacing = -2.5 accepted";
    }
    catch (const RoutingSettingError &error)
    {
        EXPECT_EQ(std::string(error.what()), "routing setting grid_spacing = -2.5 must be finite and > 0");
        EXPECT_EQ(error.key(), "grid_spacing");
        EXPECT_EQ(error.problem(), "must be finite and > 0, got -2.5");
        const InvalidArgument &base = error;  // callers that only know InvalidArgument still catch it
        EXPECT_NE(std::string(base.what()).find("grid_spacing"), std::string::npos);
    }
}

TEST(SearchStrategy, NamesRoundTrip)
{
    for (SearchStrategy s : {SearchStrategy::Dijkstra, SearchStrategy::BiDijkstra, SearchStrategy::AStarEuclid,
                             SearchStrategy::AStarSweep, SearchStrategy::BiAStar, SearchStrategy::AStarPose})
        EXPECT_EQ(parseSearchStrategy(toString(s)), s) << toString(s);
    EXPECT_EQ(parseSearchStrategy("astar"), std::nullopt);
    EXPECT_EQ(searchStrategyNames(","), "dijkstra,bidijkstra,astar-euclid,astar-sweep,bi-astar,astar-pose");
}

TEST(RoutingSettings, ScenarioCheckNamesTheFileAndTheKeyPath)
{
    // The reader accepts direction_resolution 17 (an integer >= 1, as the format says); the router's
    // range is [1, 16], and validateRoutingSettings reports it like any other scenario error.
    const std::string text = R"(format: flexroute-scenario/1
name: resolution
component: {radius: 5, min_bend_radius: 40, min_straight_length: 10}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [400, 0, 0], direction: [1, 0, 0]}
routing: {direction_resolution: 17}
)";
    const Scenario scenario = parseScenario(text, "resolution.yaml", "");
    EXPECT_EQ(scenario.routing.directionResolution, 17);
    try
    {
        validateRoutingSettings(scenario);
        FAIL() << "direction_resolution 17 accepted";
    }
    catch (const ScenarioError &error)
    {
        EXPECT_EQ(error.file(), "resolution.yaml");
        EXPECT_EQ(error.keyPath(), "routing.direction_resolution");
        EXPECT_EQ(std::string(error.what()), "resolution.yaml: routing.direction_resolution: must be in [1, 16], got 17");
    }
    Scenario fine = scenario;
    fine.routing.directionResolution = 16;
    EXPECT_NO_THROW(validateRoutingSettings(fine));
}

TEST(RoutingSettings, WeightsAreBoundedSoThatNoCostOverflows)
{
    // Issue 20 item 12: w = 1e308 overflowed every cost to +inf ("goal unreachable"). At most
    // RoutingWeights::kMaximum = 1e12; only the ratios matter.
    RoutingSettings settings;
    settings.weights.length = RoutingWeights::kMaximum;
    EXPECT_NO_THROW(settings.validate());
    for (const char *key : {"weights.length", "weights.clearance", "weights.segments"})
    {
        RoutingSettings bad;
        RoutingWeights &w = bad.weights;
        (std::string(key) == "weights.length" ? w.length : std::string(key) == "weights.clearance" ? w.clearance
                                                                                                  : w.segments) = 1e308;
        try
        {
            bad.validate();
            ADD_FAILURE() << key << " = 1e308 accepted";
        }
        catch (const RoutingSettingError &error)
        {
            EXPECT_EQ(error.key(), key);
            EXPECT_NE(error.problem().find("<= 1e+12"), std::string::npos) << error.problem();
        }
    }
}

TEST(RoutingSettings, AnInfiniteTimeLimitIsNone)
{
    RoutingSettings settings;
    settings.timeLimit = std::numeric_limits<double>::infinity();
    EXPECT_NO_THROW(settings.validate());
    settings.timeLimit = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(settings.validate(), RoutingSettingError);
    settings.timeLimit = 0.0;
    EXPECT_THROW(settings.validate(), RoutingSettingError);
}
