#ifndef FLEXROUTE_RESULT_LOOPITERATIONRECORD_H
#define FLEXROUTE_RESULT_LOOPITERATIONRECORD_H

#include <string>

#include "flexroute/common/Constants.h"
#include "flexroute/loop/RoutingLoopResult.h"

namespace flexroute
{
    /** \brief One entry of `refined.iterations`: one pass route → refine → judge of the routing loop,
        as route.json records it (LoopIteration without its clearance profile). The two statuses are
        kept as the words written (toString(RouterStatus), toString(FeedbackAction)), so that a file
        reads back exactly. Every real figure is +inf where route.json holds null. */
    struct LoopIterationRecord
    {
        int index{0};                          ///< 0 = the first pass
        LoopWeights weights;                   ///< used in this pass
        std::string routerStatus;              ///< e.g. "solved"
        double nominalLength{0.0};             ///< [mm]
        double nominalCost{0.0};               ///< Eq. 12
        double nominalMinClearance{kInfinity}; ///< q0 at the rod nodes [mm]
        double minClearanceBefore{kInfinity};  ///< q [mm]
        double minClearance{kInfinity};        ///< q* [mm]
        double minBendRadius{kInfinity};       ///< q* [mm]
        double contactEnergy{0.0};             ///< W^C of q* [J]
        bool feasible{false};
        bool acceptable{false};
        bool keptStart{false};
        double optimizerMinClearance{kInfinity};
        double objectiveBefore{kInfinity};
        double optimizerObjective{kInfinity};
        std::string action;                    ///< "accept", "bend", "contact", "stop"
        int evaluations{0};
        int innerSolves{0};
        double routeSeconds{0.0};              ///< `time.route` [s]
        double refineSeconds{0.0};             ///< `time.refine` [s]
    };
}  // namespace flexroute

#endif
