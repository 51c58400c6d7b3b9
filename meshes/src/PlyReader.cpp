#include "PlyReader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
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

        enum class Encoding
        {
            Ascii,
            BinaryLittleEndian,
            BinaryBigEndian
        };

        struct ScalarType
        {
            int size{0};  // bytes in a binary body
            bool isFloat{false};
            bool isSigned{false};
        };

        std::optional<ScalarType> scalarType(std::string_view name)
        {
            if (name == "char" || name == "int8") return ScalarType{1, false, true};
            if (name == "uchar" || name == "uint8") return ScalarType{1, false, false};
            if (name == "short" || name == "int16") return ScalarType{2, false, true};
            if (name == "ushort" || name == "uint16") return ScalarType{2, false, false};
            if (name == "int" || name == "int32") return ScalarType{4, false, true};
            if (name == "uint" || name == "uint32") return ScalarType{4, false, false};
            if (name == "float" || name == "float32") return ScalarType{4, true, true};
            if (name == "double" || name == "float64") return ScalarType{8, true, true};
            return std::nullopt;
        }

        struct Property
        {
            std::string name;
            ScalarType type;        // of the value, or of the list's items
            bool isList{false};
            ScalarType countType;  // of the list's length
        };

        struct Element
        {
            std::string name;
            std::uint64_t count{0};
            std::vector<Property> properties;
        };

        struct Header
        {
            Encoding encoding{Encoding::Ascii};
            std::vector<Element> elements;
            std::size_t bodyOffset{0};
        };

        bool hostIsLittleEndian()
        {
            const std::uint16_t probe = 1;
            unsigned char first = 0;
            std::memcpy(&first, &probe, 1);
            return first == 1;
        }

        /** "ply" in any case, as assimp takes it. */
        bool startsWithPlyMagic(std::string_view text)
        {
            if (text.size() < 3)
                return false;
            return mesh_text::lowercase(text.substr(0, 3)) == "ply";
        }

        /** Throws the loader's InputError for one file. */
        class Failure
        {
        public:
            Failure(const std::string &path, const std::string &keyPath) : path_(path), keyPath_(keyPath) {}

            [[noreturn]] void operator()(const std::string &problem) const
            {
                throw InputError("", keyPath_ + ".file", "PLY file '" + path_ + "' " + problem);
            }

        private:
            const std::string &path_;
            const std::string &keyPath_;
        };

        class HeaderParser
        {
        public:
            HeaderParser(std::string_view text, const Failure &fail) : text_(text), fail_(fail) {}

            Header parse()
            {
                std::string_view line;
                if (!nextLine(line))
                    fail_("is empty");
                if (!startsWithPlyMagic(line))
                    fail_("does not start with the magic word 'ply'");
                bool haveFormat = false;
                while (nextLine(line))
                {
                    const std::vector<std::string_view> words = splitWords(line);
                    if (words.empty() || words[0] == "comment" || words[0] == "obj_info")
                        continue;
                    if (words[0] == "end_header")
                    {
                        if (!haveFormat)
                            fail_("has no format line");
                        header_.bodyOffset = offset_;
                        return header_;
                    }
                    if (words[0] == "format")
                        haveFormat = readFormat(words);
                    else if (words[0] == "element")
                        readElement(words);
                    else if (words[0] == "property")
                        readProperty(words);
                    // Any other line is taken as a comment, as assimp does: exporters such as
                    // Blender 2.4 wrote bare comment lines.
                }
                fail_("has no end_header line");
            }

        private:
            bool nextLine(std::string_view &line)
            {
                if (offset_ >= text_.size())
                    return false;
                const std::size_t end = std::min(text_.find('\n', offset_), text_.size());
                line = text_.substr(offset_, end - offset_);
                offset_ = std::min(end + 1, text_.size());  // a last line may lack its '\n'
                ++lineNumber_;
                return true;
            }

            std::string at() const { return "line " + std::to_string(lineNumber_) + ": "; }

            bool readFormat(const std::vector<std::string_view> &words)
            {
                if (words.size() < 2)
                    fail_(at() + "the format line names no format");
                if (words[1] == "ascii")
                    header_.encoding = Encoding::Ascii;
                else if (words[1] == "binary_little_endian")
                    header_.encoding = Encoding::BinaryLittleEndian;
                else if (words[1] == "binary_big_endian")
                    header_.encoding = Encoding::BinaryBigEndian;
                else
                    fail_(at() + "unknown format " + quoted(words[1]));
                return true;
            }

            void readElement(const std::vector<std::string_view> &words)
            {
                if (words.size() < 3)
                    fail_(at() + "an element line needs a name and a count");
                Element element;
                element.name = std::string(words[1]);
                const std::string_view count = words[2];
                const auto [end, error] = std::from_chars(count.data(), count.data() + count.size(), element.count);
                if (error != std::errc() || end != count.data() + count.size())
                    fail_(at() + "element count " + quoted(count) + " is not a non-negative integer");
                header_.elements.push_back(std::move(element));
            }

            ScalarType typeOf(std::string_view word) const
            {
                const std::optional<ScalarType> type = scalarType(word);
                if (!type)
                    fail_(at() + "unknown property type " + quoted(word));
                return *type;
            }

            void readProperty(const std::vector<std::string_view> &words)
            {
                if (header_.elements.empty())
                    fail_(at() + "a property before any element");
                Property property;
                if (words.size() >= 2 && words[1] == "list")
                {
                    if (words.size() < 5)
                        fail_(at() + "a list property needs a count type, an item type and a name");
                    property.isList = true;
                    property.countType = typeOf(words[2]);
                    if (property.countType.isFloat)
                        fail_(at() + "a list's count type must be an integer type, got " + quoted(words[2]));
                    property.type = typeOf(words[3]);
                    property.name = std::string(words[4]);
                }
                else
                {
                    if (words.size() < 3)
                        fail_(at() + "a property line needs a type and a name");
                    property.type = typeOf(words[1]);
                    property.name = std::string(words[2]);
                }
                header_.elements.back().properties.push_back(std::move(property));
            }

            std::string_view text_;
            const Failure &fail_;
            Header header_;
            std::size_t offset_{0};
            std::size_t lineNumber_{0};
        };

        /** Reads the body's values in order, ASCII words or binary scalars. */
        class BodyReader
        {
        public:
            BodyReader(std::string_view body, Encoding encoding, const Failure &fail)
              : body_(body), encoding_(encoding), swap_((encoding == Encoding::BinaryBigEndian) == hostIsLittleEndian()),
                fail_(fail)
            {
            }

            std::size_t bytesLeft() const { return body_.size() - offset_; }

            /** The fewest bytes one value of \e type can take. */
            std::size_t minimumBytes(const ScalarType &type) const
            {
                return encoding_ == Encoding::Ascii ? 1 : static_cast<std::size_t>(type.size);
            }

            double value(const ScalarType &type, const std::string &what)
            {
                return encoding_ == Encoding::Ascii ? asciiValue(what) : binaryValue(type, what);
            }

            /** An integral value in [0, limit]. */
            std::uint64_t count(const ScalarType &type, std::uint64_t limit, const std::string &what)
            {
                const double v = value(type, what);
                if (!(v >= 0.0) || std::floor(v) != v || v > static_cast<double>(limit))
                    fail_(what + " must be an integer in [0, " + std::to_string(limit) + "], got " + std::to_string(v));
                return static_cast<std::uint64_t>(v);
            }

        private:
            double asciiValue(const std::string &what)
            {
                while (offset_ < body_.size() && std::isspace(static_cast<unsigned char>(body_[offset_])))
                    ++offset_;
                const std::size_t start = offset_;
                while (offset_ < body_.size() && !std::isspace(static_cast<unsigned char>(body_[offset_])))
                    ++offset_;
                if (offset_ == start)
                    fail_("ends early, at " + what);
                double v = 0.0;
                const char *first = body_.data() + start, *last = body_.data() + offset_;
                const auto [end, error] = std::from_chars(first, last, v);
                if (error != std::errc() || end != last)
                    fail_(what + " " + quoted(body_.substr(start, offset_ - start)) + " is not a number");
                return v;
            }

            double binaryValue(const ScalarType &type, const std::string &what)
            {
                const auto size = static_cast<std::size_t>(type.size);
                if (bytesLeft() < size)
                    fail_("ends early, at " + what);
                unsigned char bytes[8];
                std::memcpy(bytes, body_.data() + offset_, size);
                offset_ += size;
                if (swap_)
                    std::reverse(bytes, bytes + size);
                return decode(type, bytes);
            }

            static double decode(const ScalarType &type, const unsigned char *bytes)
            {
                if (type.isFloat)
                    return type.size == 4 ? static_cast<double>(load<float>(bytes)) : load<double>(bytes);
                switch (type.size)
                {
                    case 1: return type.isSigned ? load<std::int8_t>(bytes) : load<std::uint8_t>(bytes);
                    case 2: return type.isSigned ? load<std::int16_t>(bytes) : load<std::uint16_t>(bytes);
                    default: return type.isSigned ? load<std::int32_t>(bytes) : load<std::uint32_t>(bytes);
                }
            }

            template <typename T>
            static double load(const unsigned char *bytes)
            {
                T v;
                std::memcpy(&v, bytes, sizeof v);
                return static_cast<double>(v);
            }

            std::string_view body_;
            Encoding encoding_;
            bool swap_;
            const Failure &fail_;
            std::size_t offset_{0};
        };

        class MeshBuilder
        {
        public:
            MeshBuilder(BodyReader &body, const Failure &fail, const mesh_file::Budget &budget, const std::string &path,
                        const std::string &keyPath)
              : body_(body), fail_(fail), budget_(budget), path_(path), keyPath_(keyPath)
            {
            }

            TriangleMesh build(const std::vector<Element> &elements)
            {
                bool haveVertices = false;
                for (const Element &element : elements)
                {
                    checkCountFits(element);
                    if (element.name == "vertex")
                    {
                        readVertices(element);
                        haveVertices = true;
                    }
                    else if (element.name == "face")
                        readFaces(element);
                    else
                        skip(element);
                }
                if (!haveVertices)
                    fail_("has no vertex element");
                for (const auto &triangle : mesh_.triangles)
                    for (std::uint32_t v : triangle)
                        if (v >= mesh_.vertices.size())
                            fail_("has a face with vertex index " + std::to_string(v) + ", out of range (" +
                                  std::to_string(mesh_.vertices.size()) + " vertices)");
                return std::move(mesh_);
            }

        private:
            std::size_t minimumInstanceBytes(const Element &element) const
            {
                std::size_t bytes = 0;
                for (const Property &property : element.properties)
                    bytes += body_.minimumBytes(property.isList ? property.countType : property.type);
                return bytes;
            }

            void checkCountFits(const Element &element) const
            {
                const std::size_t perInstance = minimumInstanceBytes(element);
                if (perInstance > 0 && element.count > body_.bytesLeft() / perInstance)
                    fail_("declares " + std::to_string(element.count) + " " + element.name +
                          " elements, more than its remaining " + std::to_string(body_.bytesLeft()) + " bytes can hold");
            }

            std::string instance(const Element &element, std::uint64_t i) const
            {
                return element.name + " " + std::to_string(i);
            }

            void readVertices(const Element &element)
            {
                int x = -1, y = -1, z = -1;
                for (std::size_t p = 0; p < element.properties.size(); ++p)
                {
                    const Property &property = element.properties[p];
                    if (property.isList)
                        continue;
                    if (property.name == "x")
                        x = static_cast<int>(p);
                    else if (property.name == "y")
                        y = static_cast<int>(p);
                    else if (property.name == "z")
                        z = static_cast<int>(p);
                }
                if (x < 0 || y < 0 || z < 0)
                    fail_("has a vertex element without x, y and z properties");
                if (element.count > std::numeric_limits<std::uint32_t>::max())
                    fail_("has more vertices than 32-bit indices can address");
                mesh_file::requireVertices(mesh_.vertices.size() + element.count, budget_, path_, keyPath_);
                mesh_.vertices.reserve(static_cast<std::size_t>(element.count));
                std::vector<double> values(element.properties.size());
                for (std::uint64_t i = 0; i < element.count; ++i)
                {
                    for (std::size_t p = 0; p < element.properties.size(); ++p)
                        values[p] = readProperty(element.properties[p], instance(element, i));
                    mesh_.vertices.emplace_back(values[static_cast<std::size_t>(x)], values[static_cast<std::size_t>(y)],
                                                values[static_cast<std::size_t>(z)]);
                }
            }

            void readFaces(const Element &element)
            {
                for (std::uint64_t i = 0; i < element.count; ++i)
                    for (const Property &property : element.properties)
                    {
                        if (property.isList && (property.name == "vertex_indices" || property.name == "vertex_index"))
                            readFace(property, instance(element, i));
                        else
                            readProperty(property, instance(element, i));
                    }
            }

            void readFace(const Property &property, const std::string &where)
            {
                const std::uint64_t corners = listLength(property, where);
                corners_.clear();
                for (std::uint64_t k = 0; k < corners; ++k)
                    corners_.push_back(static_cast<std::uint32_t>(
                        body_.count(property.type, std::numeric_limits<std::uint32_t>::max(), where + " vertex index")));
                if (corners_.size() < 3)
                    return;
                mesh_file::requireTriangles(mesh_.triangles.size() + corners_.size() - 2, budget_, path_, keyPath_);
                for (std::size_t k = 1; k + 1 < corners_.size(); ++k)
                    mesh_.triangles.push_back({corners_[0], corners_[k], corners_[k + 1]});
            }

            void skip(const Element &element)
            {
                if (element.properties.empty())
                    return;
                for (std::uint64_t i = 0; i < element.count; ++i)
                    for (const Property &property : element.properties)
                        readProperty(property, instance(element, i));
            }

            /** Reads (and, for a list, skips) one property; returns a scalar's value (0 for a list). */
            double readProperty(const Property &property, const std::string &where)
            {
                if (!property.isList)
                    return body_.value(property.type, where + " " + property.name);
                const std::uint64_t length = listLength(property, where);
                for (std::uint64_t k = 0; k < length; ++k)
                    body_.value(property.type, where + " " + property.name);
                return 0.0;
            }

            std::uint64_t listLength(const Property &property, const std::string &where)
            {
                const std::string what = where + " " + property.name + " length";
                const std::uint64_t length = body_.count(property.countType, std::numeric_limits<std::uint32_t>::max(), what);
                if (length > body_.bytesLeft() / body_.minimumBytes(property.type))
                    fail_(what + " " + std::to_string(length) + " is more than the remaining " +
                          std::to_string(body_.bytesLeft()) + " bytes can hold");
                return length;
            }

            BodyReader &body_;
            const Failure &fail_;
            const mesh_file::Budget &budget_;
            const std::string &path_;
            const std::string &keyPath_;
            TriangleMesh mesh_;
            std::vector<std::uint32_t> corners_;
        };

    }  // namespace

    bool PlyReader::startsWithMagic(std::string_view text) { return startsWithPlyMagic(text); }

    TriangleMesh PlyReader::parse(std::string_view text, const std::string &path, const std::string &keyPath,
                                  const mesh_file::Budget &budget)
    {
        const Failure fail(path, keyPath);
        const Header header = HeaderParser(text, fail).parse();
        BodyReader body(text.substr(header.bodyOffset), header.encoding, fail);
        return MeshBuilder(body, fail, budget, path, keyPath).build(header.elements);
    }
}  // namespace flexroute
