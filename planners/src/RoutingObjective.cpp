#include "flexroute/planners/RoutingObjective.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        void requireNonNegative(double value, const std::string &name)
        {
            if (!std::isfinite(value) || value < 0.0)
                throw InvalidArgument("RoutingObjective: " + name + " must be finite and >= 0, got " +
                                      std::to_string(value));
        }

        void requirePositive(double value, const std::string &name)
        {
            if (!std::isfinite(value) || value <= 0.0)
                throw InvalidArgument("RoutingObjective: " + name + " must be finite and > 0, got " +
                                      std::to_string(value));
        }

        const RouteStateSpace *routeSpace(const ompl::base::SpaceInformationPtr &si)
        {
            const auto *space = si ? dynamic_cast<const RouteStateSpace *>(si->getStateSpace().get()) : nullptr;
            if (space == nullptr)
                throw InvalidArgument("RoutingObjective: the state space must be a RouteStateSpace");
            return space;
        }
    }  // namespace

    RoutingObjective::RoutingObjective(const ompl::base::SpaceInformationPtr &si, const RoutingWeights &weights,
                                       ClearanceField clearanceCost, double tubeRadius, double quadratureStep)
      : ompl::base::OptimizationObjective(si)
      , space_(routeSpace(si))
      , weights_(weights)
      , clearanceCost_(std::move(clearanceCost))
      , crossSection_(M_PI * tubeRadius * tubeRadius)
      , quadratureStep_(quadratureStep)
    {
        requireNonNegative(weights.length, "weights.length");
        requireNonNegative(weights.clearance, "weights.clearance");
        requireNonNegative(weights.segments, "weights.segments");
        requirePositive(tubeRadius, "tube radius");
        requirePositive(quadratureStep, "quadrature step");
        if (weights.clearance > 0.0 && !clearanceCost_)
            throw InvalidArgument("RoutingObjective: weights.clearance > 0 needs a clearance cost field");
        setCostToGoHeuristic([this](const ompl::base::State *state, const ompl::base::Goal *goal) {
            const auto *goalState = dynamic_cast<const ompl::base::GoalState *>(goal);
            return goalState != nullptr ? motionCostHeuristic(state, goalState->getState()) : identityCost();
        });
        description_ = "Routing cost (w_L length + w_phi A int phi ds + w_N bends)";
    }

    ompl::base::Cost RoutingObjective::stateCost(const ompl::base::State * /*s*/) const
    {
        return identityCost();
    }

    ompl::base::Cost RoutingObjective::motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const SteeredPath path = space_->steer(s1, s2);
        if (!path.connected())
            return infiniteCost();
        if (path.kind == SteeredPath::Kind::Identity)
            return identityCost();
        int bends = 0;
        for (int i = 0; i < path.count; ++i)
            bends += path.segments[i].isBend() ? 1 : 0;
        double cost = weights_.length * path.length + weights_.segments * bends;
        if (weights_.clearance > 0.0)
            cost += weights_.clearance * crossSection_ * clearanceIntegral(path.toRoute());
        return ompl::base::Cost(cost);
    }

    ompl::base::Cost RoutingObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                           const ompl::base::State *s2) const
    {
        const Pose a = PoseStateSpace::getPose(s1);
        const Pose b = PoseStateSpace::getPose(s2);
        return ompl::base::Cost(weights_.length * (b.position - a.position).norm());
    }

    ompl::base::InformedSamplerPtr
    RoutingObjective::allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                unsigned int maxNumberCalls) const
    {
        return std::make_shared<ompl::base::RejectionInfSampler>(probDefn, maxNumberCalls);
    }

    double RoutingObjective::routeCost(const Route &route) const
    {
        double cost = weights_.length * route.length() + weights_.segments * static_cast<double>(route.bendCount());
        if (weights_.clearance > 0.0)
            cost += weights_.clearance * crossSection_ * clearanceIntegral(route);
        return cost;
    }

    double RoutingObjective::clearanceIntegral(const Route &route) const
    {
        if (route.empty() || route.length() <= 0.0)
            return 0.0;
        const std::vector<CurveSample> samples = route.sample(quadratureStep_);
        double integral = 0.0;
        double previousS = samples.front().s;
        double previousPhi = clearanceCost_(samples.front().position);
        for (std::size_t i = 1; i < samples.size(); ++i)
        {
            const double phi = clearanceCost_(samples[i].position);
            integral += 0.5 * (phi + previousPhi) * (samples[i].s - previousS);
            previousS = samples[i].s;
            previousPhi = phi;
        }
        return integral;
    }
}  // namespace flexroute
