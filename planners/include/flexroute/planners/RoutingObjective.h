#ifndef FLEXROUTE_PLANNERS_ROUTINGOBJECTIVE_H
#define FLEXROUTE_PLANNERS_ROUTINGOBJECTIVE_H

#include <functional>
#include <memory>

#include <Eigen/Core>
#include <ompl/base/OptimizationObjective.h>

#include "flexroute/scenarios/Scenario.h"
#include "flexroute/statespace/RouteStateSpace.h"

namespace flexroute
{
    /** \brief The routing cost of Eq. 12 of the paper as an OMPL optimization objective on a
        RouteStateSpace.

        The cost of the motion from a to b (the route Steering builds between them) is
        w_L·L + w_φ·A·∫φ(c(s)) ds + w_N·n, with L the route length, A = π·radius² the component's
        cross-section, φ the clearance cost field (e.g. World::clearanceCost), integrated by the
        trapezoidal rule at a step of at most \e quadratureStep, and n the number of bends of the
        steered motion (N of Eq. 12 read as the grid router reads it: straight lines continue a
        straight run and cost no w_N, so that a route costs the same here and in NominalRouter,
        docs/router.md). An unconnected pair costs +inf. The state cost is 0 and the
        motion-cost heuristic w_L·|p_b − p_a| is admissible (no route is shorter than the chord); the
        cost-to-go of a GoalState is that heuristic to the goal state.
        allocInformedStateSampler() returns a RejectionInfSampler (OMPL's default throws for a custom
        compound space, which terminates BIT* and informed RRT* during setup). Thread safe. */
    class RoutingObjective : public ompl::base::OptimizationObjective
    {
    public:
        using ClearanceField = std::function<double(const Eigen::Vector3d &)>;

        /** \brief The objective on \e si (whose space must be a RouteStateSpace).
            \param clearanceCost φ; required when weights.clearance > 0.
            \param tubeRadius the component radius [mm], > 0.
            \param quadratureStep the largest step of the ∫φ quadrature [mm], > 0.
            \throws InvalidArgument if the space is not a RouteStateSpace, a weight is negative or not
            finite, radius or step are not finite and > 0, or φ is missing while w_φ > 0. */
        RoutingObjective(const ompl::base::SpaceInformationPtr &si, const RoutingWeights &weights,
                         ClearanceField clearanceCost, double tubeRadius, double quadratureStep);

        /** \brief Always the identity cost (the cost lives on motions). */
        ompl::base::Cost stateCost(const ompl::base::State *s) const override;

        /** \brief The cost of the steered motion from \e s1 to \e s2 (see the class comment). */
        ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /** \brief w_L times the Euclidean distance of the two positions. */
        ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1,
                                             const ompl::base::State *s2) const override;

        /** \brief A RejectionInfSampler over the space's default sampler. */
        ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                 unsigned int maxNumberCalls) const override;

        /** \brief The cost of a route: w_L·length + w_φ·A·∫φ ds + w_N·bend count. */
        double routeCost(const Route &route) const;

        const RoutingWeights &weights() const { return weights_; }

    private:
        double clearanceIntegral(const Route &route) const;

        const RouteStateSpace *space_;
        RoutingWeights weights_;
        ClearanceField clearanceCost_;
        double crossSection_;
        double quadratureStep_;
    };
}  // namespace flexroute

#endif
