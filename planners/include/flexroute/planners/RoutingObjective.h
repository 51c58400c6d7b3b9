#ifndef FLEXROUTE_PLANNERS_ROUTINGOBJECTIVE_H
#define FLEXROUTE_PLANNERS_ROUTINGOBJECTIVE_H

#include <memory>

#include <ompl/base/OptimizationObjective.h>

#include "flexroute/planners/RoutingCost.h"
#include "flexroute/statespace/RouteStateSpace.h"

namespace flexroute
{
    /** \brief The routing cost of Eq. 12 of the paper as an OMPL optimization objective on a
        RouteStateSpace.

        The cost of the motion from a to b is RoutingCost::pathCost of the path Steering builds
        between them: w_L·L + w_φ·A·∫φ ds + w_N·n, with L its length, A = π·radius² the component's
        cross-section, φ the clearance cost field (e.g. World::clearanceCost) integrated by the
        router's composite Simpson rule on each construction segment, and n the number of bends of
        the steered motion (straight lines continue a straight run and cost no w_N, as in the grid
        router, docs/router.md). With the router's weights, radius and quadrature step
        (RoutingSettings::quadratureStep) a GridRouter path, whose states are the joints of the
        route's construction segments, costs the router's cost to round-off. An unconnected pair
        costs +inf. The state cost is 0 and the motion-cost heuristic w_L·|p_b − p_a| is admissible
        (no route is shorter than the chord); the cost-to-go of a GoalState is that heuristic to the
        goal state. allocInformedStateSampler() returns a RejectionInfSampler (OMPL's default throws
        for a custom compound space, which terminates BIT* and informed RRT* during setup). Thread
        safe when φ is. */
    class RoutingObjective : public ompl::base::OptimizationObjective
    {
    public:
        /** \brief The objective \e cost on \e si (whose space must be a RouteStateSpace).
            \throws InvalidArgument if the space is not a RouteStateSpace. */
        RoutingObjective(const ompl::base::SpaceInformationPtr &si, RoutingCost cost);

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

        /** \brief The cost of a route: RoutingCost::routeCost, Eq. 12 summed over its construction segments. */
        double routeCost(const Route &route) const { return cost_.routeCost(route); }

        /** \brief Eq. 12 as this objective computes it. */
        const RoutingCost &cost() const { return cost_; }
        const RoutingWeights &weights() const { return cost_.weights(); }

    private:
        const RouteStateSpace *space_;
        RoutingCost cost_;
    };
}  // namespace flexroute

#endif
