#include "OffReader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "flexroute/common/InputError.h"

#include "MeshText.h"

namespace flexroute
{
    namespace
    {
        using mesh_text::quoted;
        using mesh_text::splitWords;

        /** One line with content (comment stripped, not blank), as its words. */
        struct ContentLine
        {
            std::size_t number;  // 1-based line number in the file
            std::vector<std::string_view> words;
        };

        std::vector<ContentLine> contentLines(std::string_view text)
        {
            std::vector<ContentLine> lines;
            std::size_t number = 0;
            for (std::size_t start = 0; start < text.size();)
            {
                const std::size_t end = std::min(text.find('\n', start), text.size());
                ++number;
                std::string_view line = text.substr(start, end - start);
                line = line.substr(0, std::min(line.find('#'), line.size()));
                std::vector<std::string_view> words = splitWords(line);
                if (!words.empty())
                    lines.push_back({number, std::move(words)});
                start = end + 1;
            }
            return lines;
        }

        bool isHeaderKeyword(std::string_view word)
        {
            if (word.size() < 3 || word.substr(word.size() - 3) != "OFF")
                return false;
            std::string_view prefix = word.substr(0, word.size() - 3);
            for (std::string_view part : {"ST", "C", "N", "4", "n"})
                if (prefix.substr(0, part.size()) == part)
                    prefix.remove_prefix(part.size());
            return prefix.empty();
        }

        class OffParser
        {
        public:
            OffParser(const std::string &path, const std::string &keyPath, std::string_view text,
                      const mesh_file::Budget &budget)
              : path_(path), keyPath_(keyPath), budget_(budget), lines_(contentLines(text))
            {
            }

            TriangleMesh parse()
            {
                std::vector<std::string_view> counts = headerAndCounts();
                const std::size_t vertexCount = count(counts, 0, "vertex count");
                const std::size_t faceCount = count(counts, 1, "face count");
                const std::size_t linesLeft = lines_.size() - next_;
                if (vertexCount + faceCount > linesLeft)
                    fail(lines_[next_ - 1].number, "the counts promise " + std::to_string(vertexCount) + " vertices and " +
                                                       std::to_string(faceCount) + " faces but only " +
                                                       std::to_string(linesLeft) + " lines follow");
                mesh_file::requireVertices(vertexCount, budget_, path_, keyPath_);
                TriangleMesh mesh;
                mesh.vertices.reserve(vertexCount);
                for (std::size_t v = 0; v < vertexCount; ++v)
                    mesh.vertices.push_back(vertex(lines_[next_++]));
                for (std::size_t f = 0; f < faceCount; ++f)
                    appendFace(lines_[next_++], vertexCount, mesh);
                return mesh;
            }

        private:
            [[noreturn]] void fail(std::size_t lineNumber, const std::string &problem) const
            {
                throw InputError("", keyPath_ + ".file",
                                    "OFF file '" + path_ + "' line " + std::to_string(lineNumber) + ": " + problem);
            }

            /** The counts' words: after the header keyword on its line, or the next line. */
            std::vector<std::string_view> headerAndCounts()
            {
                if (lines_.empty())
                    throw InputError("", keyPath_ + ".file", "OFF file '" + path_ + "' is empty");
                const ContentLine &first = lines_[next_];
                if (!isHeaderKeyword(first.words[0]))
                    return lines_[next_++].words;
                const std::string_view keyword = first.words[0];
                if (keyword.find('4') != std::string_view::npos || keyword.find('n') != std::string_view::npos)
                    fail(first.number, "4OFF and nOFF (other than 3-D vertices) are not supported");
                if (first.words.size() > 1 && first.words[1] == "BINARY")
                    fail(first.number, "binary OFF is not supported");
                ++next_;
                if (first.words.size() > 1)
                    return {first.words.begin() + 1, first.words.end()};
                if (next_ == lines_.size())
                    fail(first.number, "the vertex and face counts are missing");
                return lines_[next_++].words;
            }

            std::size_t count(const std::vector<std::string_view> &words, std::size_t index, const char *what) const
            {
                const std::size_t lineNumber = lines_[next_ - 1].number;
                if (words.size() <= index)
                    fail(lineNumber, std::string("the ") + what + " is missing");
                const long long value = integer(words[index], lineNumber, what);
                if (value > static_cast<long long>(std::numeric_limits<std::uint32_t>::max()))
                    fail(lineNumber, std::string("the ") + what + " " + quoted(words[index]) + " is too large");
                return static_cast<std::size_t>(value);
            }

            long long integer(std::string_view word, std::size_t lineNumber, const char *what) const
            {
                long long value = 0;
                const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
                if (error != std::errc() || end != word.data() + word.size() || value < 0)
                    fail(lineNumber, std::string("the ") + what + " must be a non-negative integer, got " + quoted(word));
                return value;
            }

            Eigen::Vector3d vertex(const ContentLine &line) const
            {
                if (line.words.size() < 3)
                    fail(line.number, "a vertex needs three coordinates");
                Eigen::Vector3d p;
                for (int k = 0; k < 3; ++k)
                {
                    const std::string_view word = line.words[static_cast<std::size_t>(k)];
                    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), p[k]);
                    if (error != std::errc() || end != word.data() + word.size())
                        fail(line.number, "vertex coordinate " + quoted(word) + " is not a number");
                }
                return p;
            }

            void appendFace(const ContentLine &line, std::size_t vertexCount, TriangleMesh &mesh) const
            {
                const long long corners = integer(line.words[0], line.number, "face's corner count");
                if (static_cast<long long>(line.words.size()) - 1 < corners)
                    fail(line.number, "a face of " + std::to_string(corners) + " corners lists fewer indices");
                if (corners < 3)
                    return;  // points and lines carry no surface
                std::vector<std::uint32_t> indices(static_cast<std::size_t>(corners));
                for (std::size_t k = 0; k < indices.size(); ++k)
                {
                    const long long index = integer(line.words[k + 1], line.number, "vertex index");
                    if (index >= static_cast<long long>(vertexCount))
                        fail(line.number, "vertex index " + std::to_string(index) + " is out of range (" +
                                              std::to_string(vertexCount) + " vertices)");
                    indices[k] = static_cast<std::uint32_t>(index);
                }
                mesh_file::requireTriangles(mesh.triangles.size() + indices.size() - 2, budget_, path_, keyPath_);
                for (std::size_t k = 1; k + 1 < indices.size(); ++k)
                    mesh.triangles.push_back({indices[0], indices[k], indices[k + 1]});
            }

            const std::string &path_;
            const std::string &keyPath_;
            const mesh_file::Budget &budget_;
            std::vector<ContentLine> lines_;
            std::size_t next_{0};
        };

    }  // namespace

    bool OffReader::startsWithHeader(std::string_view text)
    {
        const std::vector<std::string_view> words = splitWords(text.substr(0, 64));
        return !words.empty() && isHeaderKeyword(words[0]);
    }

    TriangleMesh OffReader::parse(std::string_view text, const std::string &path, const std::string &keyPath,
                                  const mesh_file::Budget &budget)
    {
        return OffParser(path, keyPath, text, budget).parse();
    }
}  // namespace flexroute
