#include "flexroute/common/Format.h"

#include <cmath>
#include <cstdio>

namespace flexroute::detail
{
    namespace
    {
        const char *nonFinite(double value)
        {
            if (std::isnan(value))
                return "nan";
            return value > 0 ? "inf" : "-inf";
        }
    }  // namespace

    std::string fixed(double value, int decimals)
    {
        if (!std::isfinite(value))
            return nonFinite(value);
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
        std::string text(buffer);
        if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos)
            text.erase(0, 1);
        return text;
    }

    std::string general(double value, int digits)
    {
        if (!std::isfinite(value))
            return nonFinite(value);
        if (value == 0.0)
            return "0";
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
        return buffer;
    }

    std::string escapeXml(const std::string &text)
    {
        std::string out;
        out.reserve(text.size());
        for (char c : text)
        {
            switch (c)
            {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
            }
        }
        return out;
    }
}  // namespace flexroute::detail
