// Internal: deterministic number formatting for the text writers.
#ifndef FLEXROUTE_COMMON_FORMAT_H
#define FLEXROUTE_COMMON_FORMAT_H

#include <string>

namespace flexroute::detail
{
    /** \brief printf("%.*f") without "-0.000"; "inf"/"-inf"/"nan" for non-finite values. */
    std::string fixed(double value, int decimals = 6);
    /** \brief printf("%.*g") (shortest round-trip with 17); "inf"/"-inf"/"nan" for non-finite values. */
    std::string general(double value, int digits = 9);
    /** \brief Escapes &, <, >, " for XML/HTML text and attributes. */
    std::string escapeXml(const std::string &text);
}  // namespace flexroute::detail

#endif
