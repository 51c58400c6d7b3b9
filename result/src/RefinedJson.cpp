#include "flexroute/result/RefinedJson.h"

#include <cmath>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        using nlohmann::json;

        json finite(double value)
        {
            return std::isfinite(value) ? json(value) : json(nullptr);
        }

        json vector3(const Eigen::Vector3d &v)
        {
            return json::array({v.x(), v.y(), v.z()});
        }

        json weightsJson(const LoopWeights &w)
        {
            return {{"length", w.length}, {"clearance", w.clearance}, {"segments", w.segments}, {"bend", w.bend}};
        }

        json samplesJson(const std::vector<RefinedSample> &samples)
        {
            json array = json::array();
            for (const RefinedSample &s : samples)
                array.push_back({{"s", s.s},
                                 {"position", vector3(s.position)},
                                 {"tangent", vector3(s.tangent)},
                                 {"curvature", s.curvature},
                                 {"clearance", finite(s.clearance)}});
            return array;
        }

        json iterationJson(const LoopIteration &it)
        {
            return {{"index", it.index},
                    {"weights", weightsJson(it.weights)},
                    {"router_status", toString(it.routerStatus)},
                    {"nominal_length", it.nominalLength},
                    {"nominal_cost", it.nominalCost},
                    {"nominal_min_clearance", finite(it.nominalMinClearance)},
                    {"min_clearance_before", finite(it.minClearanceBefore)},
                    {"min_clearance", finite(it.minClearance)},
                    {"min_bend_radius", finite(it.minBendRadius)},
                    {"contact_energy", it.contactEnergy},
                    {"feasible", it.feasible},
                    {"acceptable", it.acceptable},
                    {"kept_start", it.keptStart},
                    {"optimizer_min_clearance", finite(it.optimizerMinClearance)},
                    {"objective_before", finite(it.objectiveBefore)},
                    {"optimizer_objective", finite(it.optimizerObjective)},
                    {"action", toString(it.action)},
                    {"evaluations", it.evaluations},
                    {"inner_solves", it.innerSolves},
                    {"time", {{"route", it.routeSeconds}, {"refine", it.refineSeconds}}}};
        }
    }  // namespace

    json refinedJson(const RoutingLoopResult &result)
    {
        if (!result.refined)
            throw InvalidArgument("refinedJson: refinement did not run (status " + std::string(toString(result.status)) +
                                  ")");
        const RefinedShape &q = result.after;
        json iterations = json::array();
        for (const LoopIteration &it : result.iterations)
            iterations.push_back(iterationJson(it));
        return {{"design", {{"length_scale", q.lengthScale}, {"twist_start", q.twistStart}, {"twist_goal", q.twistGoal}}},
                {"length", q.length},
                {"min_bend_radius", finite(q.minBendRadius)},
                {"min_clearance", finite(q.minClearance)},
                {"contact_energy", q.contactEnergy},
                {"feasible", q.feasible},
                {"feedback_iterations", result.feedbackIterations},
                {"samples", samplesJson(q.samples)},
                {"status", toString(result.status)},
                {"message", result.message},
                {"optimizer", result.optimizer},
                {"objective", finite(q.objective)},
                {"weights", weightsJson(result.finalWeights)},
                {"before",
                 {{"length", result.before.length},
                  {"min_bend_radius", finite(result.before.minBendRadius)},
                  {"min_clearance", finite(result.before.minClearance)},
                  {"contact_energy", result.before.contactEnergy},
                  {"feasible", result.before.feasible}}},
                {"iterations", iterations}};
    }
}  // namespace flexroute
