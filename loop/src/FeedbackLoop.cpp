#include "flexroute/loop/FeedbackLoop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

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

namespace flexroute
{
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

        std::vector<ProfilePoint> nominalProfile(const CenterLine &line, const World &world, double radius)
        {
            std::vector<ProfilePoint> profile;
            profile.reserve(line.nodes.size());
            for (std::size_t i = 0; i < line.nodes.size(); ++i)
                profile.push_back({line.arcLength[i], world.distance(line.nodes[i]) - radius});
            return profile;
        }

        /** Centre-line samples of a rod configuration at most \e spacing apart: node values at the nodes,
            linear interpolation between them (clearance queried from the world at inner points). */
        std::vector<RefinedSample> resample(const RodResults &results, const World &world, double radius,
                                            double spacing, std::vector<ProfilePoint> &nodeProfile)
        {
            std::vector<RefinedSample> samples;
            nodeProfile.clear();
            double s = 0.0;
            const std::vector<NodeResult> &nodes = results.nodes;
            for (std::size_t i = 0; i < nodes.size(); ++i)
            {
                const NodeResult &a = nodes[i];
                samples.push_back({s, a.position, a.frame.col(2).normalized(), a.curvature, a.clearance});
                nodeProfile.push_back({s, a.clearance});
                if (i + 1 == nodes.size())
                    break;
                const NodeResult &b = nodes[i + 1];
                const double chord = (b.position - a.position).norm();
                const int pieces = std::max(1, static_cast<int>(std::ceil(chord / spacing - 1e-12)));
                for (int k = 1; k < pieces; ++k)
                {
                    const double t = static_cast<double>(k) / pieces;
                    RefinedSample sample;
                    sample.s = s + t * chord;
                    sample.position = (1.0 - t) * a.position + t * b.position;
                    sample.tangent = ((1.0 - t) * a.frame.col(2) + t * b.frame.col(2)).normalized();
                    sample.curvature = (1.0 - t) * a.curvature + t * b.curvature;
                    sample.clearance = world.distance(sample.position) - radius;
                    samples.push_back(sample);
                }
                s += chord;
            }
            return samples;
        }

        RefinedShape shapeOf(const RefinedConfiguration &c, const World &world, double radius, double spacing)
        {
            RefinedShape shape;
            shape.lengthScale = c.x.size() > 0 ? c.x[0] : 1.0;
            shape.twistStart = c.x.size() > 1 ? c.x[1] : 0.0;
            shape.twistGoal = c.x.size() > 2 ? c.x[2] : 0.0;
            shape.minBendRadius = c.minBendRadius;
            shape.minClearance = c.minClearance;
            shape.contactEnergy = c.contactEnergy;
            shape.objective = c.f;
            shape.converged = c.converged;
            shape.feasible = c.feasible;
            shape.samples = resample(c.results, world, radius, spacing, shape.nodeProfile);
            shape.length = shape.samples.empty() ? 0.0 : shape.samples.back().s;
            // The samples between rod nodes can come closer than the nodes: report (and judge) the
            // minimum over everything route.json shows, so its figures agree with its samples.
            for (const RefinedSample &sample : shape.samples)
                shape.minClearance = std::min(shape.minClearance, sample.clearance);
            shape.feasible = shape.feasible && shape.minClearance >= 0.0;
            return shape;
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
        FeedbackAction feedback(const RefinedShape &shape, double minBendRadius, double slack, double epsilon,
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
    }  // namespace

    const char *toString(LoopStatus status)
    {
        switch (status)
        {
            case LoopStatus::Accepted: return "accepted";
            case LoopStatus::NotAccepted: return "not_accepted";
            case LoopStatus::NominalOnly: return "nominal_only";
            case LoopStatus::NoRoute: return "no_route";
            case LoopStatus::Cancelled: return "cancelled";
            case LoopStatus::TimeLimit: return "time_limit";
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
        const Clock::time_point start = Clock::now();
        // Non-owning handle: the caller keeps the world alive for the duration of the call.
        const std::shared_ptr<const World> worldRef(std::shared_ptr<const World>(), &world);
        const std::string blocker = refinementBlocker(scenario, options);
        const double epsilon = scenario.refinement ? scenario.refinement->epsilon : 0.0;
        const int budget = scenario.refinement ? scenario.refinement->feedbackIterations : 0;

        RoutingLoopResult result;
        result.minBendRadiusLimit = scenario.component.minBendRadius;
        LoopWeights weights{scenario.routing.weights.length, scenario.routing.weights.clearance,
                            scenario.routing.weights.segments, options.bendWeight};
        const auto report = [&](const char *phase, int iteration) {
            if (progress)
                progress(LoopProgress{phase, iteration, weights, secondsSince(start)});
        };

        for (int iteration = 0;; ++iteration)
        {
            LoopIteration record;
            record.index = iteration;
            record.weights = weights;
            report("route", iteration);
            const Clock::time_point routeStart = Clock::now();
            RouterResult routed = route(scenario, worldRef, weights, options.threads, cancel);
            record.routeSeconds = secondsSince(routeStart);
            result.timings.route += record.routeSeconds;
            record.routerStatus = routed.status;
            if (!routed.solved())
            {
                // A revised route that cannot be found leaves the previous pass standing.
                const bool keepPrevious = result.refined && routed.status != RouterStatus::Cancelled;
                record.action = FeedbackAction::Stop;
                result.iterations.push_back(record);
                if (routed.status == RouterStatus::Cancelled)
                    result.status = LoopStatus::Cancelled;
                else if (!keepPrevious)
                    result.status = LoopStatus::NoRoute;
                result.message = std::string("router: ") + toString(routed.status) +
                                 (routed.message.empty() ? "" : " (" + routed.message + ")") +
                                 (keepPrevious ? " with the revised weights; the previous pass stands" : "");
                if (!keepPrevious)
                    result.router = std::move(routed);
                break;
            }
            record.nominalLength = routed.route.length();
            record.nominalCost = routed.cost;
            if (!blocker.empty())
            {
                record.action = FeedbackAction::Stop;
                result.iterations.push_back(record);
                result.router = std::move(routed);
                result.finalWeights = weights;
                result.status = LoopStatus::NominalOnly;
                result.message = blocker;
                break;
            }
            if (cancelled(cancel))
            {
                result.iterations.push_back(record);
                result.status = LoopStatus::Cancelled;
                result.message = "cancelled before refinement";
                break;
            }

            report("refine", iteration);
            const double budgetLeft = options.refineTimeLimit - result.timings.refine;
            Refinement refinement =
                refineRoute(routed.route, scenario, world, worldRef, options, weights, cancel, budgetLeft);
            if (refinement.stop == StopReason::Cancelled || cancelled(cancel))
            {
                result.iterations.push_back(record);
                result.status = LoopStatus::Cancelled;
                result.message = "cancelled during refinement";
                break;
            }
            const bool outOfTime = refinement.stop == StopReason::TimeLimit;
            const bool perRefinementLimit = options.refiner.timeLimit < budgetLeft;
            const std::string limitText =
                "refinement time limit of " +
                (perRefinementLimit ? secondsText(options.refiner.timeLimit) + " per refinement"
                                    : secondsText(options.refineTimeLimit)) +
                " ran out in pass " + std::to_string(iteration);
            if (outOfTime && !refinement.after.converged)
            {
                // No full-gravity equilibrium (not even q) was found: nothing of this pass can be reported.
                result.timings.refine += refinement.seconds;
                record.refineSeconds = refinement.seconds;
                record.action = FeedbackAction::Stop;
                result.iterations.push_back(record);
                result.status = LoopStatus::TimeLimit;
                if (!result.refined)
                {
                    result.router = std::move(routed);
                    result.finalWeights = weights;
                    result.message = limitText + " before an equilibrium at full gravity was found: nominal route only";
                }
                else
                    result.message = limitText + " before an equilibrium at full gravity was found; the previous pass "
                                                 "stands";
                break;
            }
            const double rMin = scenario.component.minBendRadius;
            record.optimizerMinClearance = refinement.after.minClearance;
            record.objectiveBefore = refinement.before.objective;
            record.optimizerObjective = refinement.after.objective;
            if (options.keepAcceptableStart && acceptable(refinement.before, rMin, options.bendRadiusSlack) &&
                !acceptable(refinement.after, rMin, options.bendRadiusSlack))
            {
                refinement.after = refinement.before;
                record.keptStart = true;
            }
            result.timings.refine += refinement.seconds;
            record.refineSeconds = refinement.seconds;
            record.evaluations = refinement.evaluations;
            record.innerSolves = refinement.innerSolves;
            record.minClearanceBefore = refinement.before.minClearance;
            record.minClearance = refinement.after.minClearance;
            record.minBendRadius = refinement.after.minBendRadius;
            record.contactEnergy = refinement.after.contactEnergy;
            record.feasible = refinement.after.feasible;
            record.profile = refinement.after.nodeProfile;
            record.nominalMinClearance = std::numeric_limits<double>::infinity();
            for (const ProfilePoint &p : refinement.nominal)
                record.nominalMinClearance = std::min(record.nominalMinClearance, p.clearance);

            result.router = std::move(routed);
            result.finalWeights = weights;
            result.refined = true;
            result.optimizer = refinement.optimizer;
            result.before = refinement.before;
            result.after = refinement.after;
            result.nominalProfile = refinement.nominal;
            result.feedbackIterations = iteration;

            if (outOfTime)
            {
                record.acceptable = acceptable(refinement.after, rMin, options.bendRadiusSlack);
                record.action = record.acceptable ? FeedbackAction::Accept : FeedbackAction::Stop;
                result.iterations.push_back(record);
                result.status = LoopStatus::TimeLimit;
                const std::string where =
                    refinement.stages > 0 ? " (gravity stage " + std::to_string(refinement.stages) + " of " +
                                                std::to_string(options.refiner.gravityStages) + ")"
                                          : " (before the first gravity stage)";
                result.message = limitText + where + "; the best configuration found so far is reported (" +
                                 (record.acceptable ? "acceptable" : "not acceptable") + ")";
                break;
            }
            const LoopWeights previous = weights;
            record.action = feedback(refinement.after, rMin, options.bendRadiusSlack, epsilon, weights);
            record.acceptable = record.action == FeedbackAction::Accept;
            result.iterations.push_back(record);
            if (record.acceptable)
            {
                result.status = LoopStatus::Accepted;
                result.message = iteration == 0 ? "refined configuration acceptable"
                                                : "refined configuration acceptable after " +
                                                      std::to_string(iteration) + " feedback iteration(s)";
                if (record.keptStart)
                    result.message += " (the optimiser's design was in contact or too tight; the start design is kept)";
                break;
            }
            result.status = LoopStatus::NotAccepted;
            if (pastLimit(previous, weights, options.weightLimit))
            {
                result.message = std::string("feedback stopped: an incremented weight passed ") +
                                 std::to_string(options.weightLimit) + " (" + toString(record.action) +
                                 " update); the last refined configuration is not acceptable";
                break;
            }
            if (iteration >= budget)
            {
                result.message = "feedback budget of " + std::to_string(budget) +
                                 " iteration(s) used up; the last refined configuration is not acceptable";
                break;
            }
            if (cancelled(cancel))
            {
                result.status = LoopStatus::Cancelled;
                result.message = "cancelled during feedback";
                break;
            }
            if (result.timings.refine >= options.refineTimeLimit)
            {
                result.status = LoopStatus::TimeLimit;
                result.message = "refinement time limit of " + secondsText(options.refineTimeLimit) +
                                 " ran out after pass " + std::to_string(iteration) +
                                 "; the last refined configuration is reported (not acceptable)";
                break;
            }
            report("feedback", iteration);
        }
        result.timings.total = secondsSince(start);
        report("done", static_cast<int>(result.iterations.size()));
        return result;
    }
}  // namespace flexroute
