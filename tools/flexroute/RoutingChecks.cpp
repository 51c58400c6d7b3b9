#include "RoutingChecks.h"

#include <algorithm>

#include "flexroute/common/Errors.h"
#include "flexroute/planners/RouteRequest.h"
#include "flexroute/planners/SpatialGrid.h"
#include "flexroute/scenarios/ScenarioError.h"
#include "flexroute/scenarios/ScenarioReader.h"

namespace flexroute::cli
{
    namespace
    {
        /** \e error re-addressed to the option when the command line gave the routing key it names. */
        ScenarioError blamed(const boost::program_options::variables_map *overrides, const ScenarioError &error)
        {
            const std::string routing = "routing.";
            if (overrides != nullptr && error.keyPath().rfind(routing, 0) == 0)
            {
                const std::string option = overrideOption(error.keyPath().substr(routing.size()));
                if (overrides->count(option))
                    return ScenarioError("command line", "--" + option, error.problem());
            }
            return error;
        }
    }  // namespace

    std::string overrideOption(const std::string &key)
    {
        std::string option = key.rfind("weights.", 0) == 0 ? "weight-" + key.substr(8) : key;
        std::replace(option.begin(), option.end(), '_', '-');
        return option;
    }

    void checkRoutingSettings(const boost::program_options::variables_map *overrides, const Scenario &scenario)
    {
        try
        {
            validateRoutingSettings(scenario);
            RouteRequest::fromScenario(scenario).validate();
        }
        catch (const ScenarioError &error)
        {
            throw blamed(overrides, error);
        }
        catch (const InvalidArgument &error)
        {
            throw ScenarioError(scenario.sourceFile, "component.radius", error.what());
        }
    }

    void checkRoutingGrid(const boost::program_options::variables_map *overrides, const Scenario &scenario,
                          const World &world)
    {
        try
        {
            const SpatialGrid grid(world.bounds(), scenario.routing.gridSpacing);
            (void)grid;
        }
        catch (const InvalidArgument &error)
        {
            throw blamed(overrides, ScenarioError(scenario.sourceFile, "routing.grid_spacing",
                                                  std::string(error.what()) + " over the routing bounds"));
        }
    }
}  // namespace flexroute::cli
