#include "StlReader.h"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <vector>

#include "flexroute/common/InputError.h"

#include "MeshText.h"

namespace flexroute
{
    namespace
    {
        constexpr std::size_t kBinaryHeaderBytes = 84, kBinaryRecordBytes = 50;

        std::uint32_t binaryCount(std::string_view bytes)
        {
            std::uint32_t count = 0;
            std::memcpy(&count, bytes.data() + 80, 4);
            return count;
        }

        TriangleMesh parseBinary(std::string_view bytes, const std::string &path, const std::string &keyPath,
                                 const mesh_file::Budget &budget)
        {
            const std::uint32_t count = binaryCount(bytes);
            mesh_file::requireTriangles(count, budget, path, keyPath);
            mesh_file::requireVertices(3 * static_cast<std::uintmax_t>(count), budget, path, keyPath);
            TriangleMesh mesh;
            mesh.vertices.reserve(3 * static_cast<std::size_t>(count));
            mesh.triangles.reserve(count);
            const char *record = bytes.data() + kBinaryHeaderBytes;
            for (std::uint32_t t = 0; t < count; ++t, record += kBinaryRecordBytes)
            {
                float corners[9];
                std::memcpy(corners, record + 12, sizeof corners);  // skip the stored normal
                const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
                for (int k = 0; k < 3; ++k)
                    mesh.vertices.emplace_back(corners[3 * k], corners[3 * k + 1], corners[3 * k + 2]);
                mesh.triangles.push_back({base, base + 1, base + 2});
            }
            return mesh;
        }

        /** The ASCII grammar, line by line: each line's first word says what it is. */
        class AsciiParser
        {
        public:
            AsciiParser(std::string_view text, const std::string &path, const std::string &keyPath,
                        const mesh_file::Budget &budget)
              : text_(text), path_(path), keyPath_(keyPath), budget_(budget)
            {
            }

            TriangleMesh parse()
            {
                std::string_view line;
                while (nextLine(line))
                {
                    const std::vector<std::string_view> words = mesh_text::splitWords(line);
                    if (words.empty())
                        continue;
                    const std::string keyword = mesh_text::lowercase(words[0]);
                    if (keyword == "solid")
                        expect(State::OutsideSolid, State::InSolid, keyword);
                    else if (keyword == "endsolid")
                        expect(State::InSolid, State::OutsideSolid, keyword);
                    else if (keyword == "facet")
                        expect(State::InSolid, State::InFacet, keyword);
                    else if (keyword == "outer")
                    {
                        expect(State::InFacet, State::InLoop, keyword);
                        loop_.clear();
                    }
                    else if (keyword == "vertex")
                        vertex(words);
                    else if (keyword == "endloop")
                    {
                        expect(State::InLoop, State::LoopDone, keyword);
                        appendLoop();
                    }
                    else if (keyword == "endfacet")
                        expect(State::LoopDone, State::InSolid, keyword);
                    else
                        fail("unexpected " + mesh_text::quoted(words[0]));
                }
                if (state_ != State::OutsideSolid && state_ != State::InSolid)  // a missing endsolid is harmless
                    fail("ends inside a facet (truncated?)");
                return std::move(mesh_);
            }

        private:
            enum class State
            {
                OutsideSolid,
                InSolid,
                InFacet,
                InLoop,
                LoopDone
            };

            [[noreturn]] void fail(const std::string &problem) const
            {
                throw InputError("", keyPath_ + ".file",
                                    "ASCII STL file '" + path_ + "' line " + std::to_string(lineNumber_) + ": " + problem);
            }

            bool nextLine(std::string_view &line)
            {
                if (offset_ >= text_.size())
                    return false;
                const std::size_t end = std::min(text_.find('\n', offset_), text_.size());
                line = text_.substr(offset_, end - offset_);
                offset_ = end + 1;
                ++lineNumber_;
                return true;
            }

            void expect(State from, State to, const std::string &keyword)
            {
                if (state_ != from)
                    fail("'" + keyword + "' out of place");
                state_ = to;
            }

            void vertex(const std::vector<std::string_view> &words)
            {
                if (state_ != State::InLoop)
                    fail("'vertex' outside an outer loop");
                if (words.size() != 4)
                    fail("a vertex needs three coordinates");
                Eigen::Vector3d p;
                for (int k = 0; k < 3; ++k)
                {
                    const std::string_view word = words[static_cast<std::size_t>(k) + 1];
                    if (!mesh_text::parseNumber(word, p[k]))
                        fail("vertex coordinate " + mesh_text::quoted(word) + " is not a number");
                }
                mesh_file::requireVertices(mesh_.vertices.size() + 1, budget_, path_, keyPath_);
                loop_.push_back(static_cast<std::uint32_t>(mesh_.vertices.size()));
                mesh_.vertices.push_back(p);
            }

            void appendLoop()
            {
                if (loop_.size() < 3)
                    return;  // a point or a line carries no surface
                mesh_file::requireTriangles(mesh_.triangles.size() + loop_.size() - 2, budget_, path_, keyPath_);
                for (std::size_t k = 1; k + 1 < loop_.size(); ++k)
                    mesh_.triangles.push_back({loop_[0], loop_[k], loop_[k + 1]});
            }

            std::string_view text_;
            const std::string &path_;
            const std::string &keyPath_;
            const mesh_file::Budget &budget_;
            std::size_t offset_{0};
            std::size_t lineNumber_{0};
            State state_{State::OutsideSolid};
            std::vector<std::uint32_t> loop_;
            TriangleMesh mesh_;
        };
    }  // namespace

    bool StlReader::isBinary(std::string_view bytes)
    {
        return bytes.size() >= kBinaryHeaderBytes &&
               bytes.size() == kBinaryHeaderBytes + kBinaryRecordBytes * static_cast<std::uintmax_t>(binaryCount(bytes));
    }

    TriangleMesh StlReader::parse(std::string_view bytes, const std::string &path, const std::string &keyPath,
                                  const mesh_file::Budget &budget)
    {
        if (isBinary(bytes))
            return parseBinary(bytes, path, keyPath, budget);
        const std::vector<std::string_view> first = mesh_text::splitWords(bytes.substr(0, 256));
        if (first.empty() || mesh_text::lowercase(first[0]) != "solid")
        {
            const std::string count = bytes.size() >= kBinaryHeaderBytes ? std::to_string(binaryCount(bytes)) : "none";
            throw InputError("", keyPath + ".file",
                                "STL file '" + path + "' is neither binary (" + std::to_string(bytes.size()) +
                                    " bytes, but its header's triangle count " + count +
                                    " needs 84 + 50 per triangle: truncated?) nor ASCII (it does not start with 'solid')");
        }
        return AsciiParser(bytes, path, keyPath, budget).parse();
    }
}  // namespace flexroute
