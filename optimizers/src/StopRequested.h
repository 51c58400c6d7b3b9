#ifndef FLEXROUTE_OPTIMIZERS_SRC_STOPREQUESTED_H
#define FLEXROUTE_OPTIMIZERS_SRC_STOPREQUESTED_H

// Internal: how the optimisers leave a search when MinimizationProblem::stop asks them to.

#include "flexroute/common/StopToken.h"

namespace flexroute::detail
{
    /** Thrown out of a search (out of Ipopt through RethrowNonIpoptException) when the problem's
        StopToken asks to stop; the optimiser catches it and ends with Termination::Stopped. */
    struct StopRequested
    {
        StopReason reason;
    };

    /** \throws StopRequested when \e stop asks to stop. */
    inline void throwIfStopRequested(const StopToken &stop)
    {
        const StopReason reason = stop.reason();
        if (reason != StopReason::None)
            throw StopRequested{reason};
    }
}  // namespace flexroute::detail

#endif
