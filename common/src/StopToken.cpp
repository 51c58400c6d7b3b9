#include "flexroute/common/StopToken.h"

#include <algorithm>
#include <cmath>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        // Beyond this a deadline is no deadline (and steady_clock arithmetic cannot overflow).
        constexpr double kNoDeadlineSeconds = 1e9;
    }  // namespace

    const char *toString(StopReason reason)
    {
        switch (reason)
        {
            case StopReason::None:
                return "none";
            case StopReason::Cancelled:
                return "cancelled";
            case StopReason::TimeLimit:
                return "time_limit";
        }
        return "unknown";
    }

    StopToken StopToken::after(double seconds, const std::atomic<bool> *cancel)
    {
        if (std::isnan(seconds) || seconds < 0.0)
            throw InvalidArgument("StopToken: the time limit must be >= 0 seconds, got " + formatNumber(seconds));
        if (seconds >= kNoDeadlineSeconds)
            return StopToken(cancel);
        const auto span = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
        return StopToken(cancel, Clock::now() + span);
    }

    StopToken StopToken::until(Clock::time_point deadline) const
    {
        return StopToken(cancel_, std::min(deadline_, deadline));
    }
}  // namespace flexroute
