#ifndef FLEXROUTE_LOOP_SIMULATION_H
#define FLEXROUTE_LOOP_SIMULATION_H

#include <atomic>
#include <string>
#include <vector>

#include "flexroute/geometry/CurvePiece.h"
#include "flexroute/geometry/Route.h"
#include "flexroute/loop/LoopOptions.h"
#include "flexroute/loop/RoutingLoopResult.h"
#include "flexroute/planners/RouterResult.h"
#include "flexroute/scenarios/Scenario.h"
#include "flexroute/scenarios/World.h"

namespace flexroute
{
    /** \brief The design variables of a simulation (route.json's `refined.design`): the rod's length
        scale λ and its twists at the start and goal ports. */
    struct SimulationDesign
    {
        double lengthScale{1.0};  ///< λ, in the rod's range [0.5, 2]
        double twistStart{0.0};   ///< [rad], finite
        double twistGoal{0.0};    ///< [rad], finite

        /** \brief \throws InvalidArgument naming the field (length_scale, twist_start, twist_goal) and its value. */
        void validate() const;
    };

    /** \brief The route whose arc view is \e segments (route.json's `nominal.segments`): each line piece a
        line segment, each arc piece a bend without legs.
        \throws InvalidArgument naming `segments[i]` when a piece is not a valid line or arc or does not
        continue the previous one (position and tangent, to round-off), or when \e segments is empty. */
    Route routeFromPieces(const std::vector<CurvePiece> &segments);

    /** \brief \throws InvalidArgument unless \e route starts at \e scenario's start port and ends at its
        goal port, with the ports' directions (1e-6 mm and 1e-9 in the unit tangents: route.json holds
        exact doubles). The message names the port and both values. */
    void requireRouteAtPorts(const Route &route, const Scenario &scenario);

    /** \brief The static equilibrium of \e scenario's component laid on \e nominal (the router's
        result for it, or a route read back from route.json), at \e design: held at both ports
        (clamped, twisted as the design says), under the scenario's gravity with its material,
        contact with \e world, scenario.refinement.elements elements (the defaults of
        RefinementSettings when the scenario has no refinement block; `enabled` is not consulted).
        No optimisation: one cold equilibrium solve with options.refiner.solver.

        The result reads like a routing loop's: router = \e nominal, finalWeights = \e weights (those
        the route was made with), status Simulated with refined = true, before = after = the
        equilibrium, optimizer "none", feedbackIterations 0 and no iterations. When the solve does not
        converge, status NominalOnly (refined = false) with a message saying so; when \e cancel is
        raised, Cancelled. Feasibility is judged as in the loop (strict in `feasible`).
        \throws InvalidArgument if \e nominal is not solved, the component has no material, the design
        is invalid (SimulationDesign::validate), or the rod would need more than
        options.refineMemoryLimit. */
    RoutingLoopResult simulateRoute(const Scenario &scenario, const World &world, const RouterResult &nominal,
                                    const SimulationDesign &design, const LoopWeights &weights,
                                    const LoopOptions &options = {}, const std::atomic<bool> *cancel = nullptr);
}  // namespace flexroute

#endif
