#include "flexroute/common/JsonShape.h"

namespace flexroute
{
    JsonShape scanJsonShape(std::string_view text, int maxDepth, std::size_t maxValues)
    {
        JsonShape shape;
        int depth = 0;
        bool inString = false;
        for (std::size_t i = 0; i < text.size(); ++i)
        {
            const char c = text[i];
            if (inString)
            {
                if (c == '\\')
                    ++i;
                else if (c == '"')
                    inString = false;
                continue;
            }
            if (c == '"')
                inString = true;
            else if (c == '[' || c == '{')
            {
                if (++depth > shape.depth)
                    shape.depth = depth;
                ++shape.values;
            }
            else if (c == ']' || c == '}')
                --depth;
            else if (c == ',')
                ++shape.values;
            if (shape.beyond(maxDepth, maxValues))
            {
                shape.stoppedAt = i;
                return shape;
            }
        }
        shape.stoppedAt = text.size();
        return shape;
    }
}  // namespace flexroute
