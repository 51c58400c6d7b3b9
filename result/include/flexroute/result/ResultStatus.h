#ifndef FLEXROUTE_RESULT_RESULTSTATUS_H
#define FLEXROUTE_RESULT_RESULTSTATUS_H

namespace flexroute
{
    /** \brief The `status` of route.json (shared spec route.md). */
    enum class ResultStatus
    {
        Solved,   ///< a nominal route was found
        NoRoute,  ///< no route at this resolution, or a time or memory limit ran out (the message says which)
        Error     ///< the producer failed (the message says why); flexroute itself never writes it
    };

    /** \brief "solved", "no_route", "error". */
    const char *toString(ResultStatus status);
}  // namespace flexroute

#endif
