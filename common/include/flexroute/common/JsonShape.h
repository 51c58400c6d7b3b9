#ifndef FLEXROUTE_COMMON_JSONSHAPE_H
#define FLEXROUTE_COMMON_JSONSHAPE_H

#include <cstddef>
#include <string_view>

namespace flexroute
{
    /** \brief The nesting depth and the number of values of a JSON text, measured by a scan of its
        bytes before any parser builds a node (a parser's tree of a 40 MB bracket run takes seconds
        and gigabytes). */
    struct JsonShape
    {
        int depth{0};           ///< deepest nesting of arrays and objects seen
        std::size_t values{0};  ///< values seen, about: openings of arrays and objects, and separators
        /** \brief The byte at which the scan stopped because a limit was passed, or the text's size
            when it was not. */
        std::size_t stoppedAt{0};

        /** \brief True when the scan stopped at a limit. */
        bool beyond(int maxDepth, std::size_t maxValues) const { return depth > maxDepth || values > maxValues; }
    };

    /** \brief The shape of \e text, strings skipped; the scan stops as soon as the depth passes
        \e maxDepth or the values pass \e maxValues. The text need not be valid JSON. */
    JsonShape scanJsonShape(std::string_view text, int maxDepth, std::size_t maxValues);
}  // namespace flexroute

#endif
