#include "flexroute/planners/GridRouter.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <thread>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>

#include "flexroute/common/Errors.h"
#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/RoutingEnvironment.h"
#include "flexroute/statespace/RouteStateSpace.h"

namespace flexroute
{
    namespace
    {
        const RouteStateSpace &routeSpace(const ompl::base::SpaceInformationPtr &si)
        {
            const auto *space = dynamic_cast<const RouteStateSpace *>(si->getStateSpace().get());
            if (!space)
                throw InvalidArgument("GridRouter needs a RouteStateSpace, got state space '" +
                                      si->getStateSpace()->getName() + "'");
            return *space;
        }

        Bounds spaceBounds(const RouteStateSpace &space)
        {
            const ompl::base::RealVectorBounds &b = space.getBounds();
            Bounds bounds;
            for (int axis = 0; axis < 3; ++axis)
            {
                bounds.min[axis] = b.low[static_cast<std::size_t>(axis)];
                bounds.max[axis] = b.high[static_cast<std::size_t>(axis)];
            }
            return bounds;
        }

        /** Each construction segment sampled at the validity resolution of \e si (as RouteMotionValidator
            samples a route without a collision test), each sample checked with si's validity checker. */
        RoutingEnvironment environmentFromValidityChecker(const ompl::base::SpaceInformationPtr &si)
        {
            const RouteStateSpace &space = routeSpace(si);
            RoutingEnvironment environment;
            environment.bounds = spaceBounds(space);
            const double step =
                std::max(1e-6, space.getLongestValidSegmentLength() / std::max(1u, space.getValidSegmentCountFactor()));
            environment.isSegmentFree = [si, step](const ConstructionSegment &segment) {
                ompl::base::State *state = si->allocState();
                const int n = std::max(1, static_cast<int>(std::ceil(segment.length() / step)));
                bool free = true;
                for (int i = 0; i <= n && free; ++i)
                {
                    const CurvePoint p = segment.evaluate(segment.length() * i / n);
                    PoseStateSpace::setPose(state, p.position, p.tangent);
                    free = si->isValid(state);
                }
                si->freeState(state);
                return free;
            };
            return environment;
        }
    }  // namespace

    /** The RoutingEnvironment GridRouter searches with: the constructor's, or one made from the validity
        checker in setup() (own). */
    struct GridRouter::Environment
    {
        RoutingEnvironment environment;
        bool own{false};
    };

    GridRouter::GridRouter(const ompl::base::SpaceInformationPtr &si, const RoutingEnvironment &environment,
                           RoutingSettings settings, double tubeRadius)
      : GridRouter(si, std::make_unique<Environment>(Environment{environment, false}), std::move(settings), tubeRadius)
    {
        if (!environment_->environment.isSegmentFree)
            throw InvalidArgument("GridRouter: the routing environment has no isSegmentFree");
    }

    GridRouter::GridRouter(const ompl::base::SpaceInformationPtr &si, RoutingSettings settings, double tubeRadius)
      : GridRouter(si, std::make_unique<Environment>(Environment{RoutingEnvironment{}, true}), std::move(settings),
                   tubeRadius)
    {
    }

    GridRouter::GridRouter(const ompl::base::SpaceInformationPtr &si, std::unique_ptr<Environment> environment,
                           RoutingSettings settings, double tubeRadius)
      : ompl::base::Planner(si, "GridRouter")
      , environment_(std::move(environment))
      , settings_(std::move(settings))
      , tubeRadius_(tubeRadius)
      , bestCost_(std::numeric_limits<double>::infinity())
    {
        routeSpace(si);
        settings_.validate();
        RouteRequest request;
        request.tubeRadius = tubeRadius_;
        request.validate();
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = true;
        specs_.multithreaded = false;
        declareParameters();
    }

    GridRouter::~GridRouter()
    {
        freeMemory();
    }

    void GridRouter::declareParameters()
    {
        declareParam<double>("grid_spacing", this, &GridRouter::setGridSpacing, &GridRouter::getGridSpacing,
                             "0.5:0.5:100.");
        declareParam<int>("direction_resolution", this, &GridRouter::setDirectionResolution,
                          &GridRouter::getDirectionResolution, "1:1:3");
        declareParam<std::string>("strategy", this, &GridRouter::setStrategyName, &GridRouter::getStrategyName,
                                  searchStrategyNames(","));
        declareParam<bool>("sweep", this, &GridRouter::setSweep, &GridRouter::getSweep, "0,1");
        declareParam<bool>("lazy_edge_tests", this, &GridRouter::setLazyEdgeTests, &GridRouter::getLazyEdgeTests,
                           "0,1");
        declareParam<double>("weight_length", this, &GridRouter::setLengthWeight, &GridRouter::getLengthWeight,
                             "0.:0.1:10.");
        declareParam<double>("weight_clearance", this, &GridRouter::setClearanceWeight,
                             &GridRouter::getClearanceWeight, "0.:0.1:10.");
        declareParam<double>("weight_segments", this, &GridRouter::setSegmentWeight, &GridRouter::getSegmentWeight,
                             "0.:0.1:100.");
        declareParam<double>("exclusion_start", this, &GridRouter::setExclusionStart,
                             &GridRouter::getExclusionStart, "0.:0.1:10.");
        declareParam<double>("exclusion_step", this, &GridRouter::setExclusionStep, &GridRouter::getExclusionStep,
                             "0.01:0.01:1.");
        declareParam<bool>("checker_thread_safe", this, &GridRouter::setCheckerThreadSafe,
                           &GridRouter::getCheckerThreadSafe, "0,1");
        addPlannerProgressProperty("best cost REAL", [this]() { return std::to_string(bestCost_.load()); });
        addPlannerProgressProperty("expansions INTEGER", [this]() { return std::to_string(expansions_.load()); });
    }

    void GridRouter::setStrategyName(const std::string &name)
    {
        const std::optional<SearchStrategy> strategy = parseSearchStrategy(name);
        if (!strategy)
            throw InvalidArgument("GridRouter strategy '" + name + "' is none of " + searchStrategyNames(", "));
        settings_.strategy = *strategy;
    }

    void GridRouter::setup()
    {
        ompl::base::Planner::setup();
        routeSpace(si_);
        RoutingEnvironment &environment = environment_->environment;
        if (environment_->own)
            environment = environmentFromValidityChecker(si_);
        if (!std::isfinite(environment.bounds.min.sum()) || (environment.bounds.max - environment.bounds.min).minCoeff() <= 0.0)
            environment.bounds = spaceBounds(routeSpace(si_));
    }

    void GridRouter::freeMemory()
    {
        for (ompl::base::State *s : exploredStates_)
            si_->freeState(s);
        exploredStates_.clear();
        for (ompl::base::State *s : pathStates_)
            si_->freeState(s);
        pathStates_.clear();
    }

    void GridRouter::clear()
    {
        ompl::base::Planner::clear();
        freeMemory();
        result_ = RouterResult{};
        bestCost_ = std::numeric_limits<double>::infinity();
        expansions_ = 0;
    }

    ompl::base::PlannerStatus GridRouter::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        const ompl::base::State *start = pis_.nextStart();
        if (!start)
            return ompl::base::PlannerStatus::INVALID_START;
        const auto *goal = dynamic_cast<const ompl::base::GoalState *>(pdef_->getGoal().get());
        if (!goal)
            return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        freeMemory();

        std::atomic<bool> cancel{false};
        std::atomic<bool> done{false};
        std::thread watcher([&]() {
            while (!done.load())
            {
                if (ptc())
                {
                    cancel = true;
                    return;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
        });
        RouteRequest request;
        request.start = RouteStateSpace::steeringPose(start);
        request.goal = RouteStateSpace::steeringPose(goal->getState());
        request.rules = routeSpace(si_).rules();
        request.tubeRadius = tubeRadius_;
        RoutingSettings settings = settings_;
        if (!checkerThreadSafe_)
            settings.threads = 1;
        NominalRouter router(environment_->environment, request, settings);
        try
        {
            result_ = router.solve(&cancel, [this](const RouterProgress &p) { expansions_ = p.heapExtractions; });
        }
        catch (...)
        {
            done = true;
            watcher.join();
            throw;
        }
        done = true;
        watcher.join();
        expansions_ = result_.stats.heapExtractions;

        if (const Roadmap *roadmap = router.roadmap())
            for (std::size_t slot = 2; slot < roadmap->slotCount(); ++slot)
            {
                const std::uint64_t node = roadmap->nodeOfSlot(static_cast<std::uint32_t>(slot));
                ompl::base::State *state = si_->allocState();
                PoseStateSpace::setPose(state, roadmap->grid().position(roadmap->grid().coordinates(roadmap->pointOf(node))),
                                        roadmap->directions().unit(roadmap->directionOf(node)));
                exploredStates_.push_back(state);
            }

        if (!result_.solved())
        {
            OMPL_INFORM("%s: %s (%s)", getName().c_str(), toString(result_.status), result_.message.c_str());
            return result_.status == RouterStatus::NoRoute ? ompl::base::PlannerStatus::ABORT
                                                           : ompl::base::PlannerStatus::TIMEOUT;
        }
        bestCost_ = result_.cost;
        return addCheckedSolution() ? ompl::base::PlannerStatus::EXACT_SOLUTION : ompl::base::PlannerStatus::ABORT;
    }

    bool GridRouter::addCheckedSolution()
    {
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        const auto addPose = [&](const Pose &pose) {
            ompl::base::State *state = si_->allocState();
            PoseStateSpace::setPose(state, pose);
            pathStates_.push_back(state);
            path->append(state);
        };
        addPose(result_.route.startPose());
        for (const ConstructionSegment &segment : result_.route.segments())
            addPose(segment.endPose());
        if (!path->check())
        {
            OMPL_ERROR("%s: the router's route (%.6g mm) fails PathGeometric::check(): the routing environment "
                       "accepts what the SpaceInformation's validity checker or motion validator rejects",
                       getName().c_str(), result_.route.length());
            return false;
        }
        pdef_->addSolutionPath(path, false, 0.0, getName());
        return true;
    }

    void GridRouter::getPlannerData(ompl::base::PlannerData &data) const
    {
        ompl::base::Planner::getPlannerData(data);
        data.properties["best cost REAL"] = std::to_string(bestCost_.load());
        data.properties["expansions INTEGER"] = std::to_string(result_.stats.heapExtractions);
        data.properties["heap size INTEGER"] = std::to_string(result_.stats.heapSize);
        data.properties["edges checked INTEGER"] = std::to_string(result_.stats.edgesChecked);
        data.properties["sweep time REAL"] = std::to_string(result_.stats.sweepTime);
        data.properties["search time REAL"] = std::to_string(result_.stats.searchTime);
        for (const ompl::base::State *s : exploredStates_)
            data.addVertex(ompl::base::PlannerDataVertex(s));
        if (pathStates_.empty())
            return;
        data.addStartVertex(ompl::base::PlannerDataVertex(pathStates_.front()));
        for (std::size_t i = 1; i < pathStates_.size(); ++i)
        {
            const ompl::base::PlannerDataVertex vertex(pathStates_[i]);
            if (i + 1 == pathStates_.size())
                data.addGoalVertex(vertex);
            data.addEdge(ompl::base::PlannerDataVertex(pathStates_[i - 1]), vertex);
        }
    }
}  // namespace flexroute
