#ifndef FLEXROUTE_RESULT_ROUTEJSONWRITER_H
#define FLEXROUTE_RESULT_ROUTEJSONWRITER_H

#include <string>

#include "flexroute/result/RouteResult.h"

namespace flexroute
{
    /** \brief The text of route.json for \e result (docs/route.md): JSON indented by 2, keys sorted,
        numbers in shortest round-trip form, +inf and NaN as null, a final newline. The one writer of
        route.json; readRouteJson() reads its output back to an equal RouteResult.
        \throws InvalidArgument unless result.format is `flexroute-route/1` and \e result holds exactly
        one component whose status and message are the document's (the layout /1 can hold). */
    std::string writeRouteJson(const RouteResult &result);
}  // namespace flexroute

#endif
