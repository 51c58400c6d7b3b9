#include "flexroute/loop/FeedbackLoop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "flexroute/common/Errors.h"
#include "flexroute/common/StopToken.h"
#include "flexroute/planners/NominalRouter.h"
#include "flexroute/planners/RouteRequest.h"
#include "flexroute/planners/WorldEnvironment.h"
#include "flexroute/rod/CenterLine.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/optimizers/IpoptMinimizer.h"
#include "flexroute/refinement/ComponentRod.h"
#include "flexroute/refinement/LocalRefiner.h"
#include "flexroute/optimizers/NelderMead.h"
#include "flexroute/rod/RodProperties.h"
#include "flexroute/refinement/WorldContactField.h"
#include "RefinedShapes.h"

namespace flexroute
{
    using detail::nominalProfile;
    using detail::shapeOf;

    namespace
    {
        using Clock = std::chrono::steady_clock;

        // A weight counts as past the limit only beyond round-off of the ε increments (10 × 0.1 ≠ 1).
        constexpr double kWeightRoundoff = 1e-9;

        double secondsSince(Clock::time_point start)
        {
            return std::chrono::duration<double>(Clock::now() - start).count();
        }

        bool cancelled(const std::atomic<bool> *cancel)
        {
            return cancel != nullptr && cancel->load();
        }

        /** Why refinement cannot run for this scenario ("" when it can). */
        std::string refinementBlocker(const Scenario &scenario, const LoopOptions &options)
        {
            if (!scenario.refinement)
                return "no refinement block: nominal route only";
            if (!scenario.refinement->enabled)
                return "refinement disabled (refinement.enabled: false): nominal route only";
            if (!scenario.component.material)
                return "refinement needs component.material (bending stiffness, mass per length): nominal route only";
            try
            {
                // The stiffnesses the rod derives (GA from EI and GJ, say) must exist: GJ >= 2^53 EI gives
                // Poisson's ratio -1 exactly, and the rod could not be built after routing.
                const RodProperties rod = rodPropertiesOf(scenario.component);
                rod.validate();
                (void)rod.effectiveAxialStiffness();
                (void)rod.effectiveShearStiffness();
            }
            catch (const InvalidArgument &error)
            {
                return std::string("refinement cannot build the rod of component.material (") + error.what() +
                       "): nominal route only";
            }
            const std::size_t memory =
                refinementMemoryEstimate(scenario.refinement->elements, options.refiner.archiveSize);
            if (memory > options.refineMemoryLimit)
                return "refinement.elements = " + std::to_string(scenario.refinement->elements) + " needs about " +
                       std::to_string(memory >> 20) + " MiB, above the refinement memory cap of " +
                       std::to_string(options.refineMemoryLimit >> 20) + " MiB: nominal route only";
            return "";
        }

        std::string secondsText(double seconds)
        {
            char text[32];
            std::snprintf(text, sizeof text, "%g s", seconds);
            return text;
        }

        std::unique_ptr<Minimizer> makeMinimizer(RefinementOptimizer optimizer, const LoopOptions &options)
        {
            if (optimizer == RefinementOptimizer::Ipopt)
                return std::make_unique<IpoptMinimizer>(options.ipopt);
            return std::make_unique<NelderMead>(options.nelderMead);
        }

        /** One refinement of \e route: the before/after shapes and the refiner's counts. */
        struct Refinement
        {
            RefinedShape before;
            RefinedShape after;
            std::vector<ProfilePoint> nominal;
            std::string optimizer;
            int evaluations{0};
            int innerSolves{0};
            double seconds{0.0};
            StopReason stop{StopReason::None};  ///< why the refiner stopped early (None: it finished)
            int stages{0};                      ///< gravity stages the optimiser ran (the last one maybe cut)
            double timeLimit{0.0};              ///< [s] of the loop's refinement budget left when it started
        };

        /** Refines \e route within \e timeLimit seconds (> 0), stopping early when \e cancel is raised. */
        Refinement refineRoute(const Route &route, const Scenario &scenario, const World &world,
                               const std::shared_ptr<const World> &worldRef, const LoopOptions &options,
                               const LoopWeights &weights, const std::atomic<bool> *cancel, double timeLimit)
        {
            const RefinementSettings &settings = *scenario.refinement;
            const Component &component = scenario.component;
            const CenterLine line = CenterLine::fromRoute(route, settings.elements);
            CosseratRod rod(line, rodPropertiesOf(component), component.preformed);
            rod.setGravity(settings.gravity);
            const WorldContactField field(worldRef);
            rod.setContactField(&field);

            LocalRefinerOptions refinerOptions = options.refiner;
            refinerOptions.minBendRadius = component.minBendRadius;
            refinerOptions.timeLimit = std::min(refinerOptions.timeLimit, timeLimit);
            LocalRefiner refiner(rod, [&world](const Eigen::Vector3d &p) { return world.clearanceCost(p); },
                                 refinerOptions);
            const std::unique_ptr<Minimizer> minimizer = makeMinimizer(settings.optimizer, options);
            const RefinementResult result = refiner.refine(
                *minimizer, RefinementWeights{weights.length, weights.clearance, weights.bend}, cancel);

            Refinement refinement;
            refinement.timeLimit = timeLimit;
            refinement.stop = result.stopReason;
            refinement.stages = static_cast<int>(result.stages.size());
            if (result.stopReason == StopReason::Cancelled)
                return refinement;  // nobody looks at a cancelled refinement
            refinement.before = shapeOf(result.before, world, component.radius, options.sampleSpacing);
            refinement.after = shapeOf(result.after, world, component.radius, options.sampleSpacing);
            refinement.nominal = nominalProfile(line, world, component.radius);
            refinement.optimizer = result.optimizer;
            refinement.evaluations = result.evaluations;
            refinement.innerSolves = result.innerSolves;
            refinement.seconds = result.seconds;
            return refinement;
        }

        /** A shape route.json can hold: at least two samples, every number finite (clearance and bend
            radius may be +inf: no obstacle, straight). */
        bool isFiniteShape(const RefinedShape &shape)
        {
            if (shape.samples.size() < 2 || !std::isfinite(shape.length) || std::isnan(shape.minBendRadius) ||
                std::isnan(shape.minClearance) || !std::isfinite(shape.contactEnergy) ||
                !std::isfinite(shape.lengthScale) || !std::isfinite(shape.twistStart) || !std::isfinite(shape.twistGoal))
                return false;
            for (const RefinedSample &sample : shape.samples)
                if (!std::isfinite(sample.s) || !sample.position.allFinite() || !sample.tangent.allFinite() ||
                    !std::isfinite(sample.curvature) || std::isnan(sample.clearance))
                    return false;
            return true;
        }

        bool bendViolated(const RefinedShape &shape, double minBendRadius, double slack)
        {
            return !(shape.minBendRadius >= minBendRadius * (1.0 - slack));
        }

        bool inContact(const RefinedShape &shape)
        {
            return !(shape.contactEnergy <= 0.0 && shape.minClearance >= 0.0);
        }

        bool acceptable(const RefinedShape &shape, double minBendRadius, double slack)
        {
            return shape.converged && !bendViolated(shape, minBendRadius, slack) && !inContact(shape);
        }

        /** Algorithm 2 on \e shape; revises \e weights unless the shape is acceptable (or did not converge,
            which counts as a bend violation: the configuration is not usable). */
        FeedbackAction reviseWeights(const RefinedShape &shape, double minBendRadius, double slack, double epsilon,
                                     LoopWeights &weights)
        {
            if (!shape.converged || bendViolated(shape, minBendRadius, slack))
            {
                weights.bend += epsilon;
                weights.length = std::max(0.0, weights.length - epsilon);
                return FeedbackAction::BendUpdate;
            }
            if (inContact(shape))
            {
                weights.clearance += epsilon;
                return FeedbackAction::ContactUpdate;
            }
            return FeedbackAction::Accept;
        }

        bool pastLimit(const LoopWeights &before, const LoopWeights &after, double limit)
        {
            const auto past = [limit](double oldValue, double newValue) {
                return newValue > oldValue && newValue > limit + kWeightRoundoff;
            };
            return past(before.bend, after.bend) || past(before.clearance, after.clearance);
        }

        RouterResult route(const Scenario &scenario, const std::shared_ptr<const World> &worldRef,
                           const LoopWeights &weights, int threads, const std::atomic<bool> *cancel)
        {
            RoutingSettings settings = scenario.routing;
            settings.weights = RoutingWeights{weights.length, weights.clearance, weights.segments};
            settings.threads = threads;
            NominalRouter router(makeWorldEnvironment(worldRef, scenario.component),
                                 RouteRequest::fromScenario(scenario), settings);
            return router.solve(cancel);
        }

        /** What follows a pass of the loop. */
        enum class Next
        {
            AnotherPass,  ///< the feedback revised the weights
            Done          ///< the result is complete
        };

        /** One runRoutingLoop call: the passes of Fig. 2 (route, build the rod and refine, judge, feed
            back) and the ways the loop ends. Each end step fills in the result's status and message. */
        class RoutingLoop
        {
        public:
            RoutingLoop(const Scenario &scenario, const World &world, const LoopOptions &options,
                        const std::atomic<bool> *cancel, const LoopProgressCallback &progress)
              : scenario_(scenario)
              , world_(world)
              , options_(options)
              , cancel_(cancel)
              , progress_(progress)
              , start_(Clock::now())
              , worldRef_(std::shared_ptr<const World>(), &world)
              , blocker_(refinementBlocker(scenario, options))
              , epsilon_(scenario.refinement ? scenario.refinement->epsilon : 0.0)
              , budget_(scenario.refinement ? scenario.refinement->feedbackIterations : 0)
              , minBendRadius_(scenario.component.minBendRadius)
              , weights_{scenario.routing.weights.length, scenario.routing.weights.clearance,
                         scenario.routing.weights.segments, options.bendWeight}
            {
                result_.minBendRadiusLimit = minBendRadius_;
            }

            RoutingLoopResult run()
            {
                for (int index = 0;; ++index)
                {
                    LoopIteration pass;
                    pass.index = index;
                    pass.weights = weights_;
                    const Next next = runPass(pass);
                    result_.iterations.push_back(std::move(pass));
                    if (next == Next::Done)
                        break;
                    report("feedback", index);
                }
                result_.timings.total = secondsSince(start_);
                report("done", static_cast<int>(result_.iterations.size()));
                return std::move(result_);
            }

        private:
            /** One pass of Fig. 2, recorded in \e pass: route, build the rod and refine, judge, feed back. */
            Next runPass(LoopIteration &pass)
            {
                RouterResult routed = routeNominal(pass);
                if (!routed.solved())
                    return endWithoutRoute(std::move(routed), pass);
                if (!blocker_.empty())
                    return endNominalOnly(std::move(routed), pass);
                if (cancelled(cancel_))
                    return endCancelled("cancelled before refinement");
                Refinement refinement = refineNominal(routed.route, pass);
                if (refinement.stop == StopReason::Cancelled || cancelled(cancel_))
                    return endCancelled("cancelled during refinement");
                if (refinement.stop == StopReason::TimeLimit && !refinement.after.converged)
                    return endWithoutEquilibrium(std::move(routed), refinement, pass);
                if (!isFiniteShape(refinement.after))
                    return endWithoutFiniteShape(std::move(routed), refinement, pass);
                preferAcceptableStart(refinement, pass);
                recordRefinement(refinement, pass);
                adopt(std::move(routed), refinement, pass.index);
                if (refinement.stop == StopReason::TimeLimit)
                    return endOutOfTime(refinement, pass);
                return feedBack(refinement, pass);
            }

            /** Step 1: the nominal route q0 with the pass's weights. */
            RouterResult routeNominal(LoopIteration &pass)
            {
                report("route", pass.index);
                const Clock::time_point routeStart = Clock::now();
                RouterResult routed = route(scenario_, worldRef_, weights_, options_.threads, cancel_);
                pass.routeSeconds = secondsSince(routeStart);
                result_.timings.route += pass.routeSeconds;
                pass.routerStatus = routed.status;
                if (routed.solved())
                {
                    pass.nominalLength = routed.route.length();
                    pass.nominalCost = routed.cost;
                }
                return routed;
            }

            /** Step 2: the rod built on q0, sagging and refined within what is left of the time budget. */
            Refinement refineNominal(const Route &nominal, const LoopIteration &pass)
            {
                report("refine", pass.index);
                const double budgetLeft = options_.refineTimeLimit - result_.timings.refine;
                return refineRoute(nominal, scenario_, world_, worldRef_, options_, pass.weights, cancel_, budgetLeft);
            }

            bool isAcceptable(const RefinedShape &shape) const
            {
                return acceptable(shape, minBendRadius_, options_.bendRadiusSlack);
            }

            /** Step 3a: the optimiser's own q*, and the start design q instead when only q is acceptable
                (LoopOptions::keepAcceptableStart). */
            void preferAcceptableStart(Refinement &refinement, LoopIteration &pass) const
            {
                pass.optimizerMinClearance = refinement.after.minClearance;
                pass.objectiveBefore = refinement.before.objective;
                pass.optimizerObjective = refinement.after.objective;
                if (options_.keepAcceptableStart && isAcceptable(refinement.before) && !isAcceptable(refinement.after))
                {
                    refinement.after = refinement.before;
                    pass.keptStart = true;
                }
            }

            /** Step 3b: the figures of q* (and of q and q0) the pass reports. */
            void recordRefinement(const Refinement &refinement, LoopIteration &pass)
            {
                result_.timings.refine += refinement.seconds;
                pass.refineSeconds = refinement.seconds;
                pass.evaluations = refinement.evaluations;
                pass.innerSolves = refinement.innerSolves;
                pass.minClearanceBefore = refinement.before.minClearance;
                pass.minClearance = refinement.after.minClearance;
                pass.minBendRadius = refinement.after.minBendRadius;
                pass.contactEnergy = refinement.after.contactEnergy;
                pass.feasible = refinement.after.feasible;
                pass.profile = refinement.after.nodeProfile;
                pass.nominalMinClearance = std::numeric_limits<double>::infinity();
                for (const ProfilePoint &p : refinement.nominal)
                    pass.nominalMinClearance = std::min(pass.nominalMinClearance, p.clearance);
            }

            /** Step 3c: the pass becomes the loop's answer (the last refined pass stands). */
            void adopt(RouterResult routed, const Refinement &refinement, int index)
            {
                result_.router = std::move(routed);
                result_.finalWeights = weights_;
                result_.refined = true;
                result_.optimizer = refinement.optimizer;
                result_.before = refinement.before;
                result_.after = refinement.after;
                result_.nominalProfile = refinement.nominal;
                result_.feedbackIterations = index;
            }

            /** Step 4, Algorithm 2: accept q*, or revise the weights for another pass unless a weight
                passed its limit, the feedback budget is used up, or the loop was cancelled or is out of time. */
            Next feedBack(const Refinement &refinement, LoopIteration &pass)
            {
                const LoopWeights previous = weights_;
                pass.action =
                    reviseWeights(refinement.after, minBendRadius_, options_.bendRadiusSlack, epsilon_, weights_);
                pass.acceptable = pass.action == FeedbackAction::Accept;
                if (pass.acceptable)
                    return endAccepted(pass);
                result_.status = LoopStatus::NotAccepted;
                if (pastLimit(previous, weights_, options_.weightLimit))
                    return end(std::string("feedback stopped: an incremented weight passed ") +
                               std::to_string(options_.weightLimit) + " (" + toString(pass.action) +
                               " update); the last refined configuration is not acceptable");
                if (pass.index >= budget_)
                    return end("feedback budget of " + std::to_string(budget_) +
                               " iteration(s) used up; the last refined configuration is not acceptable");
                if (cancelled(cancel_))
                    return endCancelled("cancelled during feedback");
                if (result_.timings.refine >= options_.refineTimeLimit)
                {
                    result_.status = LoopStatus::TimeLimit;
                    return end("refinement time limit of " + secondsText(options_.refineTimeLimit) +
                               " ran out after pass " + std::to_string(pass.index) +
                               "; the last refined configuration is reported (not acceptable)");
                }
                return Next::AnotherPass;
            }

            Next end(std::string message)
            {
                result_.message = std::move(message);
                return Next::Done;
            }

            Next endAccepted(const LoopIteration &pass)
            {
                result_.status = LoopStatus::Accepted;
                std::string message = pass.index == 0 ? "refined configuration acceptable"
                                                      : "refined configuration acceptable after " +
                                                            std::to_string(pass.index) + " feedback iteration(s)";
                if (pass.keptStart)
                    message += " (the optimiser's design was in contact or too tight; the start design is kept)";
                return end(std::move(message));
            }

            Next endCancelled(const char *message)
            {
                result_.status = LoopStatus::Cancelled;
                return end(message);
            }

            /** The router found no route: a revised route that cannot be found leaves the previous pass standing. */
            Next endWithoutRoute(RouterResult routed, LoopIteration &pass)
            {
                const bool keepPrevious = result_.refined && routed.status != RouterStatus::Cancelled;
                pass.action = FeedbackAction::Stop;
                if (routed.status == RouterStatus::Cancelled)
                    result_.status = LoopStatus::Cancelled;
                else if (!keepPrevious)
                    result_.status = LoopStatus::NoRoute;
                std::string message = std::string("router: ") + toString(routed.status) +
                                      (routed.message.empty() ? "" : " (" + routed.message + ")") +
                                      (keepPrevious ? " with the revised weights; the previous pass stands" : "");
                if (!keepPrevious)
                    result_.router = std::move(routed);
                return end(std::move(message));
            }

            /** The rod gave no finite equilibrium (extreme but legal input: gravity or mass near the
                largest double, a stiffness near 0): the nominal route stands, or the previous pass. */
            Next endWithoutFiniteShape(RouterResult routed, const Refinement &refinement, LoopIteration &pass)
            {
                pass.action = FeedbackAction::Stop;
                result_.timings.refine += refinement.seconds;
                pass.refineSeconds = refinement.seconds;
                const std::string what = "refinement in pass " + std::to_string(pass.index) +
                                         " found no finite equilibrium under gravity (the rod's positions or "
                                         "figures overflow or are not numbers: check refinement.gravity and "
                                         "component.material)";
                if (result_.refined)
                    return end(what + "; the previous pass stands");
                result_.router = std::move(routed);
                result_.finalWeights = weights_;
                result_.status = LoopStatus::NominalOnly;
                return end(what + ": nominal route only");
            }

            Next endNominalOnly(RouterResult routed, LoopIteration &pass)
            {
                pass.action = FeedbackAction::Stop;
                result_.router = std::move(routed);
                result_.finalWeights = weights_;
                result_.status = LoopStatus::NominalOnly;
                return end(blocker_);
            }

            /** "refinement time limit of ... ran out in pass N". */
            std::string limitText(const Refinement &refinement, int index) const
            {
                const bool perRefinementLimit = options_.refiner.timeLimit < refinement.timeLimit;
                return "refinement time limit of " +
                       (perRefinementLimit ? secondsText(options_.refiner.timeLimit) + " per refinement"
                                           : secondsText(options_.refineTimeLimit)) +
                       " ran out in pass " + std::to_string(index);
            }

            /** Out of time before a full-gravity equilibrium (not even q) was found: nothing of this pass
                can be reported. */
            Next endWithoutEquilibrium(RouterResult routed, const Refinement &refinement, LoopIteration &pass)
            {
                result_.timings.refine += refinement.seconds;
                pass.refineSeconds = refinement.seconds;
                pass.action = FeedbackAction::Stop;
                result_.status = LoopStatus::TimeLimit;
                const std::string limit = limitText(refinement, pass.index);
                if (result_.refined)
                    return end(limit + " before an equilibrium at full gravity was found; the previous pass stands");
                result_.router = std::move(routed);
                result_.finalWeights = weights_;
                return end(limit + " before an equilibrium at full gravity was found: nominal route only");
            }

            /** Out of time with a refined configuration: the best one found stands, judged but not fed back. */
            Next endOutOfTime(const Refinement &refinement, LoopIteration &pass)
            {
                pass.acceptable = isAcceptable(refinement.after);
                pass.action = pass.acceptable ? FeedbackAction::Accept : FeedbackAction::Stop;
                result_.status = LoopStatus::TimeLimit;
                const std::string where =
                    refinement.stages > 0 ? " (gravity stage " + std::to_string(refinement.stages) + " of " +
                                                std::to_string(options_.refiner.gravityStages) + ")"
                                          : " (before the first gravity stage)";
                return end(limitText(refinement, pass.index) + where +
                           "; the best configuration found so far is reported (" +
                           (pass.acceptable ? "acceptable" : "not acceptable") + ")");
            }

            void report(const char *phase, int index) const
            {
                if (progress_)
                    progress_(LoopProgress{phase, index, weights_, secondsSince(start_)});
            }

            const Scenario &scenario_;
            const World &world_;
            const LoopOptions &options_;
            const std::atomic<bool> *cancel_;
            const LoopProgressCallback &progress_;
            const Clock::time_point start_;
            // Non-owning handle: the caller keeps the world alive for the duration of the call.
            const std::shared_ptr<const World> worldRef_;
            const std::string blocker_;  // why refinement cannot run ("" when it can)
            const double epsilon_;       // ε of Algorithm 2
            const int budget_;           // feedback updates allowed
            const double minBendRadius_; // r_min
            LoopWeights weights_;        // of the pass under way; revised by the feedback
            RoutingLoopResult result_;
        };
    }  // namespace

    const char *toString(LoopStatus status)
    {
        switch (status)
        {
            case LoopStatus::Accepted: return "accepted";
            case LoopStatus::NotAccepted: return "not_accepted";
            case LoopStatus::NominalOnly: return "nominal_only";
            case LoopStatus::NoRoute: return "no_route";
            case LoopStatus::Cancelled: return toString(StopReason::Cancelled);
            case LoopStatus::TimeLimit: return toString(StopReason::TimeLimit);
            case LoopStatus::Simulated: return "simulated";
        }
        return "unknown";
    }

    const char *toString(FeedbackAction action)
    {
        switch (action)
        {
            case FeedbackAction::Accept: return "accept";
            case FeedbackAction::BendUpdate: return "bend";
            case FeedbackAction::ContactUpdate: return "contact";
            case FeedbackAction::Stop: return "stop";
        }
        return "unknown";
    }

    RoutingLoopResult runRoutingLoop(const Scenario &scenario, const World &world, const LoopOptions &options,
                                     const std::atomic<bool> *cancel, const LoopProgressCallback &progress)
    {
        options.validate();
        return RoutingLoop(scenario, world, options, cancel, progress).run();
    }
}  // namespace flexroute
