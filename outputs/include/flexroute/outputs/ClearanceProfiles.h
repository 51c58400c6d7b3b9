#ifndef FLEXROUTE_OUTPUTS_CLEARANCEPROFILES_H
#define FLEXROUTE_OUTPUTS_CLEARANCEPROFILES_H

#include <string>

#include "flexroute/loop/RoutingLoopResult.h"

namespace flexroute
{
    /** \brief The clearance profiles of paper Fig. 6e as CSV text: header `node,s_nominal,q0,s_q,q,s_refined,q_star`,
        one row per rod node: the nominal route q0 at its rest arc length, the deformed route q before
        refinement and q* after, each at its own arc length [mm], clearances [mm].
        Empty (header only) when refinement did not run. */
    std::string clearanceProfilesCsv(const RoutingLoopResult &result);

    /** \brief The per-iteration clearance profiles of paper Fig. 6f as CSV text: header
        `iteration,w_length,w_clearance,w_bend,node,s,clearance`, one row per rod node and iteration. */
    std::string feedbackProfilesCsv(const RoutingLoopResult &result);
}  // namespace flexroute

#endif
