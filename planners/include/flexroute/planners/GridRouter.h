#ifndef FLEXROUTE_PLANNERS_GRIDROUTER_H
#define FLEXROUTE_PLANNERS_GRIDROUTER_H

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "flexroute/planners/RouterResult.h"
#include "flexroute/scenarios/RoutingSettings.h"

namespace flexroute
{
    struct RoutingEnvironment;

    /** \brief The NominalRouter of Hermansson et al., "Automatic routing of flexible 1D components
        with functional and manufacturing constraints", Computer-Aided Design 79 (2016), as an OMPL
        planner on RouteStateSpace.

        A resolution-complete search of a grid roadmap over R³×S² (spatial grid × primitive integer
        directions, edges = straight steps and constant-radius bends from a precomputed stencil),
        optionally restricted and guided by a Dijkstra sweep of the 26-connected spatial grid
        (Algorithm 1). Solutions are exact on the roadmap for Dijkstra and admissible A*; "no
        solution" after an exhaustive search means none exists at this resolution.

        Works in SimpleSetup with one start state and a goal that is a single state (GoalState).
        The solution is a PathGeometric whose states are the poses at every joint of the route's
        construction segments (collinear straight steps included), so RouteStateSpace's steering
        between consecutive states reproduces each segment (exactly when the rules allow a single
        bend radius; with several radii the steering may choose another allowed radius for a bend)
        and a RoutingObjective with the router's weights, radius and quadrature step gives the path
        the router's cost (Simpson per construction segment, as the router sums it).

        One source for the problem: the ports are the problem definition's start and goal states,
        the manufacturing rules the RouteStateSpace's (RouteStateSpace::rules(); the settings carry
        none), so the route always obeys the space's rules.

        What it checks. The search tests construction segments with the RoutingEnvironment given at
        construction (e.g. makeWorldEnvironment: swept tubes against a World), or, without one,
        samples each segment at the space's validity resolution (longest valid segment / count
        factor, as RouteMotionValidator's default) and checks the samples with the
        SpaceInformation's state validity checker. Before it reports a solution, the path is
        checked as OMPL sees it: PathGeometric::check() with the SpaceInformation's validity checker
        and motion validator. A route that fails it (an environment that disagrees with the
        SpaceInformation, or a bend the steering reproduces with another radius) is reported as
        ABORT with an error message, never as an exact solution.

        Threads. Unless told that the checker is thread safe (setCheckerThreadSafe(true), parameter
        checker_thread_safe), GridRouter calls the validity checker or the environment's functions
        from one thread, the one that calls solve(). Thread safe, the R³ sweep computes its two
        fields on RoutingSettings::threads threads (2 by default); the result is the same either
        way. makeWorldEnvironment's functions and WorldValidityChecker are thread safe.

        The routing parameters are declared OMPL parameters, each mapped onto a RoutingSettings
        field: grid_spacing, direction_resolution, strategy (by name: dijkstra, bidijkstra,
        astar-euclid, astar-sweep, bi-astar — OMPL's enum convention, a string parameter whose range
        lists the names), sweep, lazy_edge_tests, weight_length, weight_clearance, weight_segments,
        exclusion_start, exclusion_step; and checker_thread_safe. Progress properties:
        "best cost REAL" (the route's Eq. 12 cost from the moment the router has it, +inf before)
        and "expansions INTEGER". */
    class GridRouter : public ompl::base::Planner
    {
    public:
        /** \brief A planner testing segments with \e environment, searching with \e settings, for a
            component of radius \e tubeRadius [mm] (the cross-section of the clearance term).
            \throws InvalidArgument if the space is not a RouteStateSpace, the settings are invalid
            (RoutingSettingError), the radius is not finite and > 0 or the environment has no
            isSegmentFree. */
        GridRouter(const ompl::base::SpaceInformationPtr &si, const RoutingEnvironment &environment,
                   RoutingSettings settings, double tubeRadius);

        /** \brief A planner testing segments with the SpaceInformation's state validity checker (see
            the class comment), searching with \e settings. The tube radius only enters the clearance
            term, which needs an environment with a clearance field: with the validity checker the
            clearance weight must be 0. \throws InvalidArgument as above. */
        explicit GridRouter(const ompl::base::SpaceInformationPtr &si, RoutingSettings settings = RoutingSettings(),
                            double tubeRadius = 1.0);

        ~GridRouter() override;

        /** \brief Runs the NominalRouter from the first start to the goal state; \e ptc cancels it.
            EXACT_SOLUTION, ABORT (no route at this resolution), TIMEOUT (time or memory limit),
            INVALID_START or UNRECOGNIZED_GOAL_TYPE (the goal is not a GoalState). */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /** \brief Forgets the last solve (frees its states). */
        void clear() override;
        /** \brief Checks the space and, without an environment, builds one from the validity checker. */
        void setup() override;
        /** \brief Explored roadmap nodes as vertices, the solution as start/goal vertices and edges,
            and the statistics as properties. */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief Grid spacing h [mm] (> 0): finer grids find shorter routes, at cubic cost. */
        void setGridSpacing(double h) { settings_.gridSpacing = h; }
        double getGridSpacing() const { return settings_.gridSpacing; }
        /** \brief N_D (1–3 sensible): 26, 98 or 290 directions. */
        void setDirectionResolution(int n) { settings_.directionResolution = n; }
        int getDirectionResolution() const { return settings_.directionResolution; }
        /** \brief The search strategy; AStarSweep (A* with π_G) is the fastest. */
        void setStrategy(SearchStrategy strategy) { settings_.strategy = strategy; }
        SearchStrategy getStrategy() const { return settings_.strategy; }
        /** \brief The strategy by its name (the `strategy` parameter).
            \throws InvalidArgument naming the known strategies when \e name is none of them. */
        void setStrategyName(const std::string &name);
        std::string getStrategyName() const { return toString(settings_.strategy); }
        /** \brief Declares the validity checker (or the environment's functions) safe to call from
            several threads at once; false (the default): GridRouter calls them from one thread. */
        void setCheckerThreadSafe(bool threadSafe) { checkerThreadSafe_ = threadSafe; }
        bool getCheckerThreadSafe() const { return checkerThreadSafe_; }
        /** \brief Exclusion by the R³ sweep (Eq. 13) on or off. */
        void setSweep(bool on) { settings_.sweep = on; }
        bool getSweep() const { return settings_.sweep; }
        /** \brief RoutingSettings::lazyEdgeTests. */
        void setLazyEdgeTests(bool on) { settings_.lazyEdgeTests = on; }
        bool getLazyEdgeTests() const { return settings_.lazyEdgeTests; }
        /** \brief w_L >= 0. */
        void setLengthWeight(double w) { settings_.weights.length = w; }
        double getLengthWeight() const { return settings_.weights.length; }
        /** \brief w_φ >= 0 (needs an environment with clearanceCost). */
        void setClearanceWeight(double w) { settings_.weights.clearance = w; }
        double getClearanceWeight() const { return settings_.weights.clearance; }
        /** \brief w_N >= 0 per bend (a straight step costs no w_N; docs/router.md). */
        void setSegmentWeight(double w) { settings_.weights.segments = w; }
        double getSegmentWeight() const { return settings_.weights.segments; }
        /** \brief First μ of Algorithm 1 (>= 0). */
        void setExclusionStart(double mu) { settings_.exclusionStart = mu; }
        double getExclusionStart() const { return settings_.exclusionStart; }
        /** \brief μ increment of Algorithm 1 (> 0). */
        void setExclusionStep(double step) { settings_.exclusionStep = step; }
        double getExclusionStep() const { return settings_.exclusionStep; }

        /** \brief The current settings (changed by the parameter setters). */
        const RoutingSettings &settings() const { return settings_; }
        /** \brief The component radius [mm] (the cross-section of the clearance term). */
        double tubeRadius() const { return tubeRadius_; }
        /** \brief The result of the last solve (status NoRoute before any). */
        const RouterResult &lastResult() const { return result_; }

    private:
        struct Environment;

        GridRouter(const ompl::base::SpaceInformationPtr &si, std::unique_ptr<Environment> environment,
                   RoutingSettings settings, double tubeRadius);
        void declareParameters();
        void freeMemory();
        /** Stores the router's route as the solution path when PathGeometric::check() accepts it. */
        bool addCheckedSolution();

        std::unique_ptr<Environment> environment_;
        RoutingSettings settings_;
        bool checkerThreadSafe_{false};
        double tubeRadius_;
        RouterResult result_;
        std::vector<ompl::base::State *> exploredStates_;
        std::vector<ompl::base::State *> pathStates_;
        std::atomic<double> bestCost_;
        std::atomic<unsigned long long> expansions_{0};
    };
}  // namespace flexroute

#endif
