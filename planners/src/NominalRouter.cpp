#include "flexroute/planners/NominalRouter.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "flexroute/planners/RoadmapSearch.h"
#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        using Clock = std::chrono::steady_clock;
        /** Headroom of the exclusion refinement: the grid metric of the sweep overestimates straight
            runs by up to about 8 %, so a route of cost C keeps its nodes within π_SG <= 1.1·C. */
        constexpr double kRefinementSlack = 1.1;

        double seconds(Clock::time_point from, Clock::time_point to)
        {
            return std::chrono::duration<double>(to - from).count();
        }

        bool needsFields(SearchStrategy strategy)
        {
            return strategy == SearchStrategy::AStarSweep || strategy == SearchStrategy::BiAStar;
        }

        std::string megabytes(std::size_t bytes)
        {
            std::ostringstream out;
            out << static_cast<double>(bytes) / (1024.0 * 1024.0) << " MiB";
            return out.str();
        }

        void report(const RouterProgressCallback &progress, const char *phase, std::uint64_t extractions, double mu,
                    Clock::time_point started)
        {
            if (!progress)
                return;
            RouterProgress p;
            p.phase = phase;
            p.heapExtractions = extractions;
            p.exclusionFactor = mu;
            p.elapsed = seconds(started, Clock::now());
            progress(p);
        }
    }  // namespace

    NominalRouter::NominalRouter(RoutingEnvironment environment, RouteRequest request, RoutingSettings settings)
      : environment_(std::move(environment)), request_(std::move(request)), settings_(std::move(settings))
    {
        request_.start = Pose::make(request_.start.position, request_.start.direction);
        request_.goal = Pose::make(request_.goal.position, request_.goal.direction);
        settings_.validate();
        request_.validate();
        if (!environment_.isSegmentFree)
            throw InvalidArgument("routing environment: isSegmentFree is required");
    }

    RouterResult NominalRouter::solve(const std::atomic<bool> *cancel, const RouterProgressCallback &progress)
    {
        RouterResult result;
        RouterStats &stats = result.stats;
        const Clock::time_point started = Clock::now();
        const Clock::time_point deadline =
            started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(settings_.timeLimit));
        const auto finish = [&](RouterStatus status, std::string message) {
            result.status = status;
            result.message = std::move(message);
            stats.totalTime = seconds(started, Clock::now());
            if (roadmap_)
            {
                stats.edgesChecked = roadmap_->edgesChecked();
                stats.roadmapNodes = roadmap_->slotCount() - 2;
                stats.roadmapBytes = roadmap_->memoryBytes();
            }
            report(progress, "done", stats.heapExtractions, stats.exclusionFactor, started);
            return result;
        };

        // 1. Preparation.
        report(progress, "prepare", 0, 0.0, started);
        roadmap_ = std::make_unique<Roadmap>(environment_, request_, settings_);
        sweep_.reset();
        roadmap_->connectPorts();
        stats.prepareTime = seconds(started, Clock::now());
        if (roadmap_->startConnections().empty() && !roadmap_->directConnection())
            return finish(RouterStatus::NoRoute, "the start port cannot be joined to any roadmap node inside the "
                                                 "bounds (no steerable connection)");
        if (roadmap_->goalConnections().empty() && !roadmap_->directConnection())
            return finish(RouterStatus::NoRoute, "the goal port cannot be joined to any roadmap node inside the "
                                                 "bounds (no steerable connection)");

        // 2. The R³ sweep.
        const bool useSweep = settings_.sweep || needsFields(settings_.strategy);
        if (useSweep)
        {
            const std::size_t estimate = Sweep::memoryEstimate(roadmap_->grid());
            if (estimate > settings_.memoryLimit)
                return finish(RouterStatus::MemoryLimit,
                              "the R3 sweep over " + std::to_string(roadmap_->grid().pointCount()) +
                                  " grid points needs about " + megabytes(estimate) + ", above the memory cap of " +
                                  megabytes(settings_.memoryLimit) + "; increase grid_spacing");
            report(progress, "sweep", 0, 0.0, started);
            const Clock::time_point sweepStart = Clock::now();
            Sweep sweep(roadmap_->grid(), roadmap_->environment(), roadmap_->cost());
            sweep_ = std::make_unique<SweepResult>(sweep.run(request_.start.position, request_.goal.position, deadline,
                                                             cancel, settings_.threads));
            stats.sweepTime = seconds(sweepStart, Clock::now());
            stats.sweepEdgesChecked = sweep_->edgesChecked;
            stats.sweepOptimum = sweep_->optimum;
            if (sweep_->status == SweepResult::Status::Cancelled)
                return finish(RouterStatus::Cancelled, "cancelled during the R3 sweep");
            if (sweep_->status == SweepResult::Status::TimeLimit)
                return finish(RouterStatus::TimeLimit, "time limit of " + formatNumber(settings_.timeLimit) +
                                                           " s reached during the R3 sweep");
        }

        // 3. Algorithm 1's searches.
        SearchControl control;
        control.deadline = deadline;
        control.cancel = cancel;
        control.memoryLimit = settings_.memoryLimit;
        control.progress = progress;
        control.started = started;
        const Clock::time_point searchStart = Clock::now();
        SearchOutcome outcome;
        const auto runSearch = [&](SearchStrategy strategy, double threshold, double mu) {
            SearchSpec spec;
            spec.strategy = strategy;
            spec.sweep = sweep_.get();
            spec.threshold = threshold;
            spec.lazyEdgeTests = settings_.lazyEdgeTests;
            control.exclusionFactor = mu;
            RoadmapSearch search(*roadmap_, spec);
            outcome = search.run(control);
            ++stats.searches;
            stats.heapExtractions += outcome.extractions;
            stats.collidingExtractions += outcome.collidingExtractions;
            stats.heapSize = outcome.heapSize;
            stats.nodesTouched += outcome.nodesTouched;
            stats.exclusionFactor = mu;
            return outcome.status;
        };
        bool excludedSomething = false;
        if (settings_.sweep && std::isfinite(sweep_->optimum))
        {
            for (double mu = settings_.exclusionStart;; mu += settings_.exclusionStep)
            {
                report(progress, "search", stats.heapExtractions, mu, started);
                const SearchOutcome::Status status = runSearch(settings_.strategy, (1.0 + mu) * sweep_->optimum, mu);
                excludedSomething = outcome.excludedInfinite > 0;
                // The sweep's costs have no w_N (its grid steps are straight): compare the route's
                // cost without the w_N of its bends.
                const double comparable =
                    status == SearchOutcome::Status::Found
                        ? outcome.cost - settings_.weights.segments *
                                             static_cast<double>(roadmap_->buildRoute(outcome.steps).bendCount())
                        : 0.0;
                if (status == SearchOutcome::Status::Found && settings_.exclusionRefinement &&
                    outcome.excludedFinite > 0 && comparable > (1.0 + mu) * sweep_->optimum)
                {
                    // The route found costs more than the exclusion budget, so the budget was binding:
                    // search once more with room for every route up to kRefinementSlack times as dear.
                    const SearchOutcome first = outcome;
                    const double refined = kRefinementSlack * comparable / sweep_->optimum - 1.0;
                    runSearch(settings_.strategy, (1.0 + refined) * sweep_->optimum, refined);
                    if (outcome.status != SearchOutcome::Status::Found || outcome.cost > first.cost)
                    {
                        outcome = first;
                        stats.exclusionFactor = mu;
                    }
                }
                if (status != SearchOutcome::Status::Exhausted || outcome.excludedFinite == 0)
                    break;
            }
        }
        else if (useSweep && !std::isfinite(sweep_->optimum) && settings_.completenessPass)
            excludedSomething = true;  // p_G unreachable on G_p: go straight to the bidirectional pass
        else if (settings_.sweep)
            excludedSomething = true;  // completeness pass disabled: nothing to search on an empty V_μ
        else
            runSearch(settings_.strategy, kInfinity, 0.0);

        if (outcome.status == SearchOutcome::Status::Exhausted && excludedSomething && settings_.completenessPass)
            runSearch(SearchStrategy::BiDijkstra, kInfinity, 0.0);
        stats.searchTime = seconds(searchStart, Clock::now());

        switch (outcome.status)
        {
            case SearchOutcome::Status::Found:
                break;
            case SearchOutcome::Status::Exhausted:
            {
                std::string message = "no route at this resolution (grid spacing " +
                                      formatNumber(settings_.gridSpacing) + " mm, N_D " +
                                      std::to_string(settings_.directionResolution) + "): the reachable roadmap is exhausted";
                if (settings_.sweep && !std::isfinite(sweep_->optimum))
                    message += "; the R3 sweep found the goal unreachable from the start";
                if (!settings_.completenessPass && excludedSomething)
                    message = "no route on the roadmap restricted by the R3 sweep (completeness pass disabled)";
                return finish(RouterStatus::NoRoute, message);
            }
            case SearchOutcome::Status::TimeLimit:
                return finish(RouterStatus::TimeLimit, "time limit of " + formatNumber(settings_.timeLimit) +
                                                           " s reached during the roadmap search");
            case SearchOutcome::Status::MemoryLimit:
                return finish(RouterStatus::MemoryLimit,
                              "roadmap memory cap of " + megabytes(settings_.memoryLimit) + " reached after " +
                                  std::to_string(roadmap_->slotCount() - 2) +
                                  " nodes; increase grid_spacing or lower direction_resolution");
            case SearchOutcome::Status::Cancelled:
                return finish(RouterStatus::Cancelled, "cancelled during the roadmap search");
        }

        result.route = roadmap_->buildRoute(outcome.steps);
        result.cost = outcome.cost;
        std::uint64_t routeNodes = 0;
        for (const RouteStep &step : outcome.steps)
            routeNodes += step.kind == RouteStep::Kind::Edge ? 1 : 0;
        stats.routeNodes = routeNodes + (routeNodes > 0 ? 1 : 0);
        return finish(RouterStatus::Solved, "");
    }
}  // namespace flexroute
