#ifndef FLEXROUTE_MESHES_SRC_MESHTEXT_H
#define FLEXROUTE_MESHES_SRC_MESHTEXT_H

// Small text helpers shared by the OFF and PLY readers.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string>
#include <string_view>
#include <vector>

namespace flexroute::mesh_text
{
    /** The whitespace-separated words of \e text (views into it). */
    inline std::vector<std::string_view> splitWords(std::string_view text)
    {
        std::vector<std::string_view> words;
        for (std::size_t i = 0; i < text.size();)
        {
            while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])))
                ++i;
            const std::size_t start = i;
            while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])))
                ++i;
            if (i > start)
                words.push_back(text.substr(start, i - start));
        }
        return words;
    }

    /** Parses \e word whole as a decimal number (a leading '+' allowed, as OBJ and STL writers use it). */
    inline bool parseNumber(std::string_view word, double &value)
    {
        if (word.size() > 1 && word[0] == '+' && word[1] != '-')
            word.remove_prefix(1);
        const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
        return error == std::errc() && end == word.data() + word.size();
    }

    /** \e word in single quotes, cut to 40 characters, for messages. */
    inline std::string quoted(std::string_view word) { return "'" + std::string(word.substr(0, 40)) + "'"; }

    /** \e text in lower case (ASCII). */
    inline std::string lowercase(std::string_view text)
    {
        std::string lower(text);
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return lower;
    }

    /** The extension of \e path's file name with its dot, in lower case ("" if none). */
    inline std::string lowercaseExtension(const std::string &path)
    {
        const std::size_t dot = path.find_last_of('.');
        const std::size_t slash = path.find_last_of('/');
        if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
            return "";
        return lowercase(std::string_view(path).substr(dot));
    }
}  // namespace flexroute::mesh_text

#endif
