#include "flexroute/planners/RoutingObjective.h"

#include <utility>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        const RouteStateSpace *objectiveSpace(const ompl::base::SpaceInformationPtr &si)
        {
            const auto *space = si ? dynamic_cast<const RouteStateSpace *>(si->getStateSpace().get()) : nullptr;
            if (space == nullptr)
                throw InvalidArgument("RoutingObjective: the state space must be a RouteStateSpace");
            return space;
        }
    }  // namespace

    RoutingObjective::RoutingObjective(const ompl::base::SpaceInformationPtr &si, RoutingCost cost)
      : ompl::base::OptimizationObjective(si), space_(objectiveSpace(si)), cost_(std::move(cost))
    {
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
        return ompl::base::Cost(cost_.pathCost(path));
    }

    ompl::base::Cost RoutingObjective::motionCostHeuristic(const ompl::base::State *s1,
                                                           const ompl::base::State *s2) const
    {
        const Pose a = PoseStateSpace::getPose(s1);
        const Pose b = PoseStateSpace::getPose(s2);
        return ompl::base::Cost(cost_.weights().length * (b.position - a.position).norm());
    }

    ompl::base::InformedSamplerPtr
    RoutingObjective::allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                unsigned int maxNumberCalls) const
    {
        return std::make_shared<ompl::base::RejectionInfSampler>(probDefn, maxNumberCalls);
    }
}  // namespace flexroute
