#ifndef FLEXROUTE_COMMON_STOPTOKEN_H
#define FLEXROUTE_COMMON_STOPTOKEN_H

#include <atomic>
#include <chrono>

namespace flexroute
{
    /** \brief Why a long computation was asked to stop early: the one vocabulary of early stops. The
        outcome of every stoppable computation carries it (SolveReport::stopReason,
        MinimizerResult::stopReason, RefinementResult::stopReason); LoopStatus spells its Cancelled
        and TimeLimit with toString(StopReason). */
    enum class StopReason
    {
        None,       ///< keep going
        Cancelled,  ///< the caller's cancellation flag was raised (e.g. Ctrl-C)
        TimeLimit   ///< the deadline passed
    };

    /** \brief "none", "cancelled" or "time_limit" (route.json's spelling, docs/route.md). */
    const char *toString(StopReason reason);

    /** \brief A request to stop early that long computations poll: a caller-owned cancellation flag
        (may be null) and a deadline (may be none). Copyable and cheap; a default-constructed token
        never stops. Polling costs one atomic load and one steady_clock read, so the equilibrium
        solver and the optimisers poll it at every iteration and evaluation. Polling is thread-safe;
        the flag must outlive every copy of the token. */
    class StopToken
    {
    public:
        using Clock = std::chrono::steady_clock;

        /** \brief Never stops. */
        StopToken() = default;

        /** \brief Stops when \e *cancel becomes true (\e cancel may be null) or at \e deadline. */
        explicit StopToken(const std::atomic<bool> *cancel, Clock::time_point deadline = Clock::time_point::max())
          : cancel_(cancel), deadline_(deadline)
        {
        }

        /** \brief A token whose deadline is \e seconds from now (+inf: no deadline), with \e cancel.
            \throws InvalidArgument if \e seconds is NaN or negative. */
        static StopToken after(double seconds, const std::atomic<bool> *cancel = nullptr);

        /** \brief Cancelled when the flag is raised (it wins over an expired deadline), TimeLimit when
            the deadline has passed, else None. */
        StopReason reason() const
        {
            if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed))
                return StopReason::Cancelled;
            if (deadline_ != Clock::time_point::max() && Clock::now() >= deadline_)
                return StopReason::TimeLimit;
            return StopReason::None;
        }

        /** \brief reason() != None. */
        bool stopRequested() const { return reason() != StopReason::None; }

        /** \brief The same flag with the earlier of this token's deadline and \e deadline. */
        StopToken until(Clock::time_point deadline) const;

        /** \brief The same flag without a deadline (for work that must finish unless cancelled). */
        StopToken withoutDeadline() const { return StopToken(cancel_); }

        const std::atomic<bool> *cancelFlag() const { return cancel_; }
        Clock::time_point deadline() const { return deadline_; }
        bool hasDeadline() const { return deadline_ != Clock::time_point::max(); }

    private:
        const std::atomic<bool> *cancel_{nullptr};
        Clock::time_point deadline_{Clock::time_point::max()};
    };
}  // namespace flexroute

#endif
