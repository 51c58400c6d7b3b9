#include "flexroute/benchmark/PlannerRegistry.h"

#include <algorithm>
#include <utility>

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "flexroute/planners/GridRouter.h"
#include "flexroute/planners/WorldEnvironment.h"

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        struct ParsedSpecification
        {
            std::string name;
            std::vector<std::pair<std::string, std::string>> parameters;
            std::vector<std::string> options;
        };

        std::string trim(const std::string &text)
        {
            const auto first = text.find_first_not_of(" \t");
            if (first == std::string::npos)
                return "";
            const auto last = text.find_last_not_of(" \t");
            return text.substr(first, last - first + 1);
        }

        ParsedSpecification parse(const std::string &specification)
        {
            ParsedSpecification parsed;
            const auto open = specification.find('[');
            parsed.name = trim(specification.substr(0, open));
            if (open == std::string::npos)
                return parsed;
            if (specification.back() != ']' || specification.find('[', open + 1) != std::string::npos)
                throw InvalidArgument("planner specification '" + specification + "': malformed brackets");
            const std::string inner = specification.substr(open + 1, specification.size() - open - 2);
            std::size_t begin = 0;
            while (begin <= inner.size())
            {
                const auto end = std::min(inner.find(',', begin), inner.size());
                const std::string item = trim(inner.substr(begin, end - begin));
                if (item.empty())
                    throw InvalidArgument("planner specification '" + specification + "': empty option");
                const auto equals = item.find('=');
                if (equals == std::string::npos)
                    parsed.options.push_back(item);
                else
                    parsed.parameters.emplace_back(trim(item.substr(0, equals)), trim(item.substr(equals + 1)));
                begin = end + 1;
            }
            return parsed;
        }

        void rejectOptions(const std::vector<std::string> &options, const std::string &planner)
        {
            if (!options.empty())
                throw InvalidArgument("planner " + planner + " takes no option '" + options.front() + "'");
        }

        template <typename PlannerT>
        PlannerRegistry::Factory samplingPlanner(const std::string &name, bool hasRange, bool hasGoalBias)
        {
            return [name, hasRange, hasGoalBias](const RoutingProblem &problem, const std::vector<std::string> &options) {
                rejectOptions(options, name);
                auto planner = std::make_shared<PlannerT>(problem.setup->getSpaceInformation());
                if (hasRange)
                    planner->params().setParam("range", std::to_string(PlannerRegistry::defaultRange(problem)));
                if (hasGoalBias)
                    planner->params().setParam("goal_bias", std::to_string(PlannerRegistry::kGoalBias));
                return ompl::base::PlannerPtr(planner);
            };
        }

        ompl::base::PlannerPtr gridRouter(const RoutingProblem &problem, const std::vector<std::string> &options)
        {
            RoutingSettings settings = problem.scenario.routing;
            settings.timeLimit = 3600.0;  // the termination condition of the run decides
            if (options.size() > 1)
                throw InvalidArgument("flexroute::GridRouter takes one strategy option, got " +
                                      std::to_string(options.size()));
            if (!options.empty())
            {
                const auto strategy = parseSearchStrategy(options.front());
                if (!strategy)
                    throw InvalidArgument("flexroute::GridRouter: unknown strategy '" + options.front() + "'");
                settings.strategy = *strategy;
            }
            return std::make_shared<GridRouter>(problem.setup->getSpaceInformation(),
                                                makeWorldEnvironment(problem.world, problem.scenario.component),
                                                settings, problem.scenario.component.radius);
        }

        /** LazyPRM* of OMPL 1.5.2 throws ompl::Exception ("Could not find solution path") out of solve()
            when its lazily checked candidate paths all fail. Benchmark's run thread then ends in
            std::terminate (its progress thread is still joinable), killing the whole benchmark; a
            failed search is reported as an aborted run instead. */
        class LazyPRMstarWithoutThrow : public ompl::geometric::LazyPRMstar
        {
        public:
            using ompl::geometric::LazyPRMstar::LazyPRMstar;

            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override
            {
                try
                {
                    return ompl::geometric::LazyPRMstar::solve(ptc);
                }
                catch (const ompl::Exception &error)
                {
                    OMPL_WARN("%s: %s", getName().c_str(), error.what());
                    return ompl::base::PlannerStatus::ABORT;
                }
            }
        };
    }  // namespace

    PlannerRegistry PlannerRegistry::withDefaults()
    {
        namespace og = ompl::geometric;
        PlannerRegistry registry;
        registry.add("RRTConnect", samplingPlanner<og::RRTConnect>("RRTConnect", true, false));
        registry.add("RRT", samplingPlanner<og::RRT>("RRT", true, true));
        registry.add("RRTstar", samplingPlanner<og::RRTstar>("RRTstar", true, true));
        registry.add("InformedRRTstar", samplingPlanner<og::InformedRRTstar>("InformedRRTstar", true, true));
        registry.add("PRM", samplingPlanner<og::PRM>("PRM", false, false));
        registry.add("PRMstar", samplingPlanner<og::PRMstar>("PRMstar", false, false));
        registry.add("LazyPRMstar", samplingPlanner<LazyPRMstarWithoutThrow>("LazyPRMstar", false, false));
        registry.add("BITstar", samplingPlanner<og::BITstar>("BITstar", false, false));
        registry.add("KPIECE1", samplingPlanner<og::KPIECE1>("KPIECE1", true, true));
        registry.add("flexroute::GridRouter", gridRouter);
        return registry;
    }

    void PlannerRegistry::add(const std::string &name, Factory factory)
    {
        if (name.empty() || name.find('[') != std::string::npos || !factory)
            throw InvalidArgument("PlannerRegistry::add: invalid planner name '" + name + "' or empty factory");
        factories_[name] = std::move(factory);
    }

    std::vector<std::string> PlannerRegistry::names() const
    {
        std::vector<std::string> result;
        for (const auto &entry : factories_)
            result.push_back(entry.first);
        return result;
    }

    std::vector<std::string> PlannerRegistry::defaultSpecifications() const
    {
        std::vector<std::string> result;
        for (const std::string &name : names())
            result.push_back(name);
        if (contains("flexroute::GridRouter"))
            result.push_back("flexroute::GridRouter[dijkstra]");
        return result;
    }

    ompl::base::PlannerPtr PlannerRegistry::allocate(const std::string &specification,
                                                     const RoutingProblem &problem) const
    {
        const ParsedSpecification parsed = parse(specification);
        const auto factory = factories_.find(parsed.name);
        if (factory == factories_.end())
            throw InvalidArgument("unknown planner '" + parsed.name + "' in specification '" + specification + "'");
        ompl::base::PlannerPtr planner = factory->second(problem, parsed.options);
        for (const auto &parameter : parsed.parameters)
            if (!planner->params().setParam(parameter.first, parameter.second))
                throw InvalidArgument("planner specification '" + specification + "': parameter '" +
                                      parameter.first + "' is unknown or rejects '" + parameter.second + "'");
        planner->setName(specification);
        return planner;
    }

    double PlannerRegistry::defaultRange(const RoutingProblem &problem)
    {
        const Bounds &bounds = problem.world->bounds();
        const ManufacturingRules &rules = problem.space->rules();
        const double largestRadius =
            rules.bendRadii().empty() ? rules.minBendRadius() : rules.bendRadii().back();
        return std::max(0.2 * (bounds.max - bounds.min).norm(),
                        4.0 * largestRadius + 2.0 * rules.minStraightLength());
    }
}  // namespace flexroute
