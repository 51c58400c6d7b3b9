#include "ObjReader.h"

#include <charconv>
#include <cstdint>
#include <vector>

#include "flexroute/common/InputError.h"

#include "MeshText.h"

namespace flexroute
{
    namespace
    {
        class ObjParser
        {
        public:
            ObjParser(std::string_view text, const std::string &path, const std::string &keyPath,
                      const mesh_file::Budget &budget)
              : text_(text), path_(path), keyPath_(keyPath), budget_(budget)
            {
            }

            TriangleMesh parse()
            {
                std::string line;
                while (nextLine(line))
                {
                    const std::string_view content = std::string_view(line).substr(0, std::min(line.find('#'), line.size()));
                    const std::vector<std::string_view> words = mesh_text::splitWords(content);
                    if (words.empty())
                        continue;
                    if (words[0] == "v")
                        vertex(words);
                    else if (words[0] == "f" || words[0] == "fo")
                        face(words);
                    // Anything else carries no surface.
                }
                for (const auto &triangle : mesh_.triangles)
                    for (std::uint32_t v : triangle)
                        if (v >= mesh_.vertices.size())
                        {
                            lineNumber_ = 0;
                            fail("vertex index " + std::to_string(v + 1) + " is out of range (" +
                                 std::to_string(mesh_.vertices.size()) + " vertices)");
                        }
                return std::move(mesh_);
            }

        private:
            [[noreturn]] void fail(const std::string &problem) const
            {
                const std::string where = lineNumber_ > 0 ? " line " + std::to_string(lineNumber_) : "";
                throw InputError("", keyPath_ + ".file", "OBJ file '" + path_ + "'" + where + ": " + problem);
            }

            /** The next logical line (physical lines ending in '\' joined); false at the end. */
            bool nextLine(std::string &line)
            {
                line.clear();
                if (offset_ >= text_.size())
                    return false;
                lineNumber_ = physicalLines_ + 1;
                while (offset_ < text_.size())
                {
                    const std::size_t end = std::min(text_.find('\n', offset_), text_.size());
                    std::string_view piece = text_.substr(offset_, end - offset_);
                    offset_ = end + 1;
                    ++physicalLines_;
                    if (!piece.empty() && piece.back() == '\r')
                        piece.remove_suffix(1);
                    if (piece.empty() || piece.back() != '\\')
                    {
                        line.append(piece);
                        break;
                    }
                    line.append(piece.substr(0, piece.size() - 1)).push_back(' ');
                }
                return true;
            }

            void vertex(const std::vector<std::string_view> &words)
            {
                if (words.size() < 4)
                    fail("a vertex needs three coordinates");
                Eigen::Vector3d p;
                for (int k = 0; k < 3; ++k)
                {
                    const std::string_view word = words[static_cast<std::size_t>(k) + 1];
                    if (!mesh_text::parseNumber(word, p[k]))
                        fail("vertex coordinate " + mesh_text::quoted(word) + " is not a number");
                }
                mesh_file::requireVertices(mesh_.vertices.size() + 1, budget_, path_, keyPath_);
                mesh_.vertices.push_back(p);
            }

            /** The 0-based vertex index of a corner "i", "i/t", "i//n" or "i/t/n". */
            std::uint32_t cornerIndex(std::string_view corner) const
            {
                const std::string_view number = corner.substr(0, std::min(corner.find('/'), corner.size()));
                long long index = 0;
                const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), index);
                if (error != std::errc() || end != number.data() + number.size() || number.empty())
                    fail("face corner " + mesh_text::quoted(corner) + " is not a vertex index");
                const auto defined = static_cast<long long>(mesh_.vertices.size());
                if (index == 0 || index < -defined)
                    fail("vertex index " + std::string(number) + " is out of range (" + std::to_string(defined) +
                         " vertices so far)");
                if (index > static_cast<long long>(budget_.vertices))
                    fail("vertex index " + std::string(number) + " is out of range");
                return static_cast<std::uint32_t>(index > 0 ? index - 1 : defined + index);
            }

            void face(const std::vector<std::string_view> &words)
            {
                corners_.clear();
                for (std::size_t k = 1; k < words.size(); ++k)
                    corners_.push_back(cornerIndex(words[k]));
                if (corners_.size() < 3)
                    return;  // a point or a line carries no surface
                mesh_file::requireTriangles(mesh_.triangles.size() + corners_.size() - 2, budget_, path_, keyPath_);
                for (std::size_t k = 1; k + 1 < corners_.size(); ++k)
                    mesh_.triangles.push_back({corners_[0], corners_[k], corners_[k + 1]});
            }

            std::string_view text_;
            const std::string &path_;
            const std::string &keyPath_;
            const mesh_file::Budget &budget_;
            std::size_t offset_{0};
            std::size_t lineNumber_{0};
            std::size_t physicalLines_{0};
            std::vector<std::uint32_t> corners_;
            TriangleMesh mesh_;
        };
    }  // namespace

    TriangleMesh ObjReader::parse(std::string_view text, const std::string &path, const std::string &keyPath,
                                  const mesh_file::Budget &budget)
    {
        return ObjParser(text, path, keyPath, budget).parse();
    }
}  // namespace flexroute
