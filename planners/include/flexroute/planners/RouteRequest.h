#ifndef FLEXROUTE_PLANNERS_ROUTEREQUEST_H
#define FLEXROUTE_PLANNERS_ROUTEREQUEST_H

#include "flexroute/geometry/ManufacturingRules.h"
#include "flexroute/geometry/Pose.h"
#include "flexroute/scenarios/Scenario.h"

namespace flexroute
{
    /** \brief What one solve of the NominalRouter routes: the ports to join and the component that
        runs between them. How to search is RoutingSettings; the world is the RoutingEnvironment.
        Further constraints on the route (via poses, clips) belong here. */
    struct RouteRequest
    {
        Pose start;                          ///< Q_S; its direction need not be normalised
        Pose goal;                           ///< Q_G; its direction need not be normalised
        ManufacturingRules rules{1.0, 0.0};  ///< r_min, l_min and the allowed radii (the stencil's radii)
        double tubeRadius{1.0};              ///< component radius [mm]: A = π·radius² in the clearance term

        /** \brief The request of a scenario: its ports, its component's rules and radius.
            \throws InvalidArgument as ManufacturingRules. */
        static RouteRequest fromScenario(const Scenario &scenario);

        /** \brief \throws InvalidArgument when tubeRadius is not finite and > 0. (NominalRouter also
            rejects a goal that is the start port, isSamePort: a route joins two distinct ports.) */
        void validate() const;
    };
}  // namespace flexroute

#endif
