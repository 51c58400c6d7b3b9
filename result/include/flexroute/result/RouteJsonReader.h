#ifndef FLEXROUTE_RESULT_ROUTEJSONREADER_H
#define FLEXROUTE_RESULT_ROUTEJSONREADER_H

#include <string>

#include "flexroute/result/RouteResult.h"

namespace flexroute
{
    /** \brief Reads route.json text in the layout of `flexroute-route/1` (docs/route.md) into a
        RouteResult, losing nothing writeRouteJson() writes: numbers exactly, null as +inf, the
        `format` string as written (verifyRoute() judges it). Every key flexroute writes is required;
        keys it does not know are ignored; `nominal` and `refined` may be absent (or null).
        Segments are read as written (no repair, no merging); see NominalResult::segments for the
        derived tangents. Geometry (segments, sample s, positions, tangents) must be finite; other
        numbers may be null; counts must be integers.
        \throws InvalidArgument naming the key path (e.g. `nominal.segments[3].radius: missing`,
        `stats.heap_size: must be a non-negative integer, got -1`) when the text is not JSON, a key is
        missing or of the wrong type, or `status` / `stats.strategy` is not a known word; and for
        the format `flexroute-route/2`, which this version does not read yet. */
    RouteResult readRouteJson(const std::string &text);

    /** \brief readRouteJson() of the file \e path.
        \throws InvalidArgument "<path>: ..." when the file cannot be read or readRouteJson() throws. */
    RouteResult readRouteFile(const std::string &path);
}  // namespace flexroute

#endif
