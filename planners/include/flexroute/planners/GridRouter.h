#ifndef FLEXROUTE_PLANNERS_GRIDROUTER_H
#define FLEXROUTE_PLANNERS_GRIDROUTER_H

#include <atomic>
#include <memory>
#include <vector>

#include <ompl/base/Planner.h>

#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/RouterSettings.h"
#include "flexroute/planners/RoutingEnvironment.h"

namespace flexroute
{
    /** \brief The NominalRouter of Hermansson et al., "Automatic routing of flexible 1D components
        with functional and manufacturing constraints", Computer-Aided Design 79 (2016), as an OMPL
        planner on RouteStateSpace.

        A resolution-complete search of a grid roadmap over R³×S² (spatial grid × primitive integer
        directions, edges = straight steps and constant-radius bends from a precomputed stencil),
        optionally restricted and guided by a Dijkstra sweep of the 26-connected spatial grid
        (Algorithm 1). Solutions are exact on the roadmap for Dijkstra and admissible A*; "no
        solution" after an exhaustive search means none exists at this resolution.

        Works in SimpleSetup with one start state and a goal that is a single state (GoalState).
        The solution is a PathGeometric whose states are the poses at the joints of the route's
        construction segments, so RouteStateSpace's steering between consecutive states reproduces
        each segment (exactly when the rules allow a single bend radius; with several radii the
        steering may choose another allowed radius for a bend).

        Collision: the RoutingEnvironment given at construction (e.g. makeWorldEnvironment), or,
        without one, construction segments sampled at the space's validity resolution and checked
        with the SpaceInformation's state validity checker.

        Every routing parameter is a declared parameter (grid_spacing, direction_resolution,
        strategy 0–4 = dijkstra, bidijkstra, astar-euclid, astar-sweep, bi-astar, sweep, the three
        weights, exclusion_start, exclusion_step); progress properties "best cost REAL" and
        "expansions INTEGER". */
    class GridRouter : public ompl::base::Planner
    {
    public:
        /** \brief A planner testing segments with \e environment.
            \throws InvalidArgument if the space is not a RouteStateSpace or the settings are invalid. */
        GridRouter(const ompl::base::SpaceInformationPtr &si, RoutingEnvironment environment, RouterSettings settings);

        /** \brief A planner testing segments with the SpaceInformation's state validity checker. */
        GridRouter(const ompl::base::SpaceInformationPtr &si, RouterSettings settings);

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
        /** \brief Strategy 0–4 (see the class comment); 3 (A* with π_G) is the fastest. */
        void setStrategy(int s);
        int getStrategy() const { return static_cast<int>(settings_.strategy); }
        /** \brief Exclusion by the R³ sweep (Eq. 13) on or off. */
        void setSweep(bool on) { settings_.sweep = on; }
        bool getSweep() const { return settings_.sweep; }
        /** \brief RouterSettings::lazyEdgeTests. */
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
        const RouterSettings &settings() const { return settings_; }
        /** \brief The result of the last solve (status NoRoute before any). */
        const RouterResult &lastResult() const { return result_; }

    private:
        void declareParameters();
        RoutingEnvironment environmentFromValidityChecker() const;
        void freeMemory();

        RoutingEnvironment environment_;
        bool ownEnvironment_{false};
        RouterSettings settings_;
        RouterResult result_;
        std::vector<ompl::base::State *> exploredStates_;
        std::vector<ompl::base::State *> pathStates_;
        std::atomic<double> bestCost_;
        std::atomic<unsigned long long> expansions_{0};
    };
}  // namespace flexroute

#endif
