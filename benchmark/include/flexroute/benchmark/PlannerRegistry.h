#ifndef FLEXROUTE_BENCHMARK_PLANNERREGISTRY_H
#define FLEXROUTE_BENCHMARK_PLANNERREGISTRY_H

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "flexroute/benchmark/RoutingProblem.h"

namespace flexroute
{
    /** \brief Allocates OMPL planners for a RoutingProblem from configuration strings.

        A specification is `Name` or `Name[option,...]`: each option `key=value` sets the declared
        planner parameter \e key (ompl::base::ParamSet::setParam); an option without `=` is handed to
        the planner's factory (flexroute::GridRouter takes a search strategy name: dijkstra,
        bidijkstra, astar-euclid, astar-sweep, bi-astar). The planner is named after the whole
        specification, so that two configurations of one planner stay apart in a benchmark.

        The default registry (withDefaults()) holds RRTConnect, RRT, RRTstar, InformedRRTstar, PRM,
        PRMstar, LazyPRMstar, BITstar, KPIECE1 and, when the planners library is built,
        flexroute::GridRouter. Sampling planners get OMPL's defaults plus the range of
        defaultRange() where they have one and goal bias 0.05; GridRouter gets the scenario's routing
        settings. */
    class PlannerRegistry
    {
    public:
        /** \brief Makes a planner for \e problem; \e options are the bracket options without `=`. */
        using Factory = std::function<ompl::base::PlannerPtr(const RoutingProblem &problem,
                                                             const std::vector<std::string> &options)>;

        /** \brief The registry of the planners listed in the class comment. */
        static PlannerRegistry withDefaults();

        /** \brief Registers (or replaces) \e name. \throws InvalidArgument if name is empty or holds '['. */
        void add(const std::string &name, Factory factory);

        /** \brief The registered names, sorted. */
        std::vector<std::string> names() const;

        /** \brief The recommended benchmark list: every registered name plus GridRouter[dijkstra]. */
        std::vector<std::string> defaultSpecifications() const;

        bool contains(const std::string &name) const { return factories_.count(name) > 0; }

        /** \brief The planner of \e specification for \e problem (see the class comment).
            \throws InvalidArgument naming the specification if the name is unknown, the brackets are
            malformed, a parameter is unknown or its value is rejected, or the factory rejects an option. */
        ompl::base::PlannerPtr allocate(const std::string &specification, const RoutingProblem &problem) const;

        /** \brief The range given to the sampling planners: 0.2 × the bounds diagonal, but at least
            4 × the largest bend radius + 2 × l_min (room for two bends per step). */
        static double defaultRange(const RoutingProblem &problem);

        /** \brief The goal bias given to the planners that have one. */
        static constexpr double kGoalBias = 0.05;

    private:
        std::map<std::string, Factory> factories_;
    };
}  // namespace flexroute

#endif
