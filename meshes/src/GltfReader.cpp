#include "GltfReader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "flexroute/common/InputError.h"
#include "flexroute/common/JsonShape.h"

namespace flexroute
{
    namespace
    {
        using nlohmann::json;
        namespace fs = std::filesystem;

        constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
        constexpr std::uint32_t kJsonChunk = 0x4E4F534A;     // "JSON"
        constexpr std::uint32_t kBinaryChunk = 0x004E4942;   // "BIN\0"
        constexpr std::size_t kGlbHeaderBytes = 12, kChunkHeaderBytes = 8;

        /** Required extensions that leave the triangles as the core specification reads them. */
        const std::set<std::string> kHarmlessExtensions = {
            "KHR_mesh_quantization",      "KHR_texture_transform",      "KHR_materials_unlit",
            "KHR_materials_emissive_strength", "KHR_materials_ior",     "KHR_materials_specular",
            "KHR_materials_transmission", "KHR_materials_volume",       "KHR_materials_clearcoat",
            "KHR_materials_sheen",        "KHR_materials_variants",     "KHR_lights_punctual",
            "KHR_texture_basisu",         "EXT_texture_webp",           "KHR_materials_pbrSpecularGlossiness",
            "KHR_techniques_webgl", "KHR_technique_webgl"};

        /** True for a required extension known to leave the triangles alone (materials, textures, lights). */
        bool isHarmlessExtension(const std::string &name)
        {
            return kHarmlessExtensions.count(name) > 0 || name.rfind("KHR_materials_", 0) == 0 ||
                   name.rfind("KHR_texture_", 0) == 0 || name.rfind("EXT_texture_", 0) == 0;
        }

        std::uint32_t loadU32(std::string_view bytes, std::size_t at)
        {
            std::uint32_t value = 0;
            std::memcpy(&value, bytes.data() + at, 4);
            return value;
        }

        int base64Value(char c)
        {
            if (c >= 'A' && c <= 'Z') return c - 'A';
            if (c >= 'a' && c <= 'z') return c - 'a' + 26;
            if (c >= '0' && c <= '9') return c - '0' + 52;
            if (c == '+' || c == '-') return 62;
            if (c == '/' || c == '_') return 63;
            return -1;
        }

        /** Percent-decoding of a URI reference (RFC 3986); false on a malformed escape. */
        bool percentDecode(const std::string &uri, std::string &out)
        {
            out.clear();
            for (std::size_t i = 0; i < uri.size(); ++i)
            {
                if (uri[i] != '%')
                {
                    out.push_back(uri[i]);
                    continue;
                }
                if (i + 2 >= uri.size() || !std::isxdigit(static_cast<unsigned char>(uri[i + 1])) ||
                    !std::isxdigit(static_cast<unsigned char>(uri[i + 2])))
                    return false;
                out.push_back(static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16)));
                i += 2;
            }
            return true;
        }

        struct ComponentType
        {
            int bytes{0};
            bool isFloat{false};
            bool isSigned{false};
        };

        std::optional<ComponentType> componentType(std::int64_t code)
        {
            switch (code)
            {
                case 5120: return ComponentType{1, false, true};
                case 5121: return ComponentType{1, false, false};
                case 5122: return ComponentType{2, false, true};
                case 5123: return ComponentType{2, false, false};
                case 5125: return ComponentType{4, false, false};
                case 5126: return ComponentType{4, true, true};
                default: return std::nullopt;
            }
        }

        double decodeComponent(const unsigned char *at, const ComponentType &type, bool normalized)
        {
            switch (type.bytes)
            {
                case 1:
                {
                    if (type.isSigned)
                    {
                        const auto v = static_cast<std::int8_t>(at[0]);
                        return normalized ? std::max(v / 127.0, -1.0) : v;
                    }
                    return normalized ? at[0] / 255.0 : at[0];
                }
                case 2:
                {
                    std::uint16_t raw;
                    std::memcpy(&raw, at, 2);
                    if (type.isSigned)
                    {
                        const auto v = static_cast<std::int16_t>(raw);
                        return normalized ? std::max(v / 32767.0, -1.0) : v;
                    }
                    return normalized ? raw / 65535.0 : raw;
                }
                default:
                {
                    if (type.isFloat)
                    {
                        float v;
                        std::memcpy(&v, at, 4);
                        return v;
                    }
                    std::uint32_t v;
                    std::memcpy(&v, at, 4);
                    return v;
                }
            }
        }

        /** One accessor's layout, checked against its buffer view. */
        struct AccessorLayout
        {
            std::string_view bytes;  // from the first element; empty without a buffer view
            std::size_t stride{0};
            std::uint64_t count{0};
            int components{0};
            ComponentType type;
            bool normalized{false};
        };

        class GltfParser
        {
        public:
            GltfParser(std::string_view bytes, const std::string &path, const std::string &keyPath,
                       mesh_file::Budget &budget, const std::string &referenceRoot)
              : bytes_(bytes), path_(path), keyPath_(keyPath), budget_(budget), referenceRoot_(referenceRoot)
            {
            }

            TriangleMesh parse()
            {
                parseContainer();
                checkAsset();
                const std::vector<std::pair<std::size_t, Eigen::Matrix4d>> instances = meshInstances();
                std::uint64_t triangles = 0, vertices = 0;
                for (const auto &instance : instances)
                {
                    triangles += meshTriangles(instance.first);
                    vertices += meshVertices(instance.first);
                    mesh_file::requireTriangles(triangles, budget_, path_, keyPath_);
                    mesh_file::requireVertices(vertices, budget_, path_, keyPath_);
                }
                mesh_.vertices.reserve(static_cast<std::size_t>(vertices));
                mesh_.triangles.reserve(static_cast<std::size_t>(triangles));
                for (const auto &[meshIndex, transform] : instances)
                    appendMesh(meshIndex, transform);
                return std::move(mesh_);
            }

        private:
            [[noreturn]] void fail(const std::string &problem) const
            {
                throw InputError("", keyPath_ + ".file", "glTF file '" + path_ + "' " + problem);
            }
            [[noreturn]] void failAt(const std::string &where, const std::string &problem) const
            {
                fail(where + ": " + problem);
            }

            // --- the container: GLB chunks or plain JSON -------------------------------------

            void parseContainer()
            {
                std::string_view text = bytes_;
                if (GltfReader::isGlb(bytes_))
                    text = glbChunks();
                else if (text.substr(0, 3) == "\xEF\xBB\xBF")
                    text.remove_prefix(3);
                const JsonShape shape = scanJsonShape(text, kMaxGltfJsonDepth, kMaxGltfJsonValues);
                if (shape.depth > kMaxGltfJsonDepth)
                    fail("nests arrays and objects deeper than " + std::to_string(kMaxGltfJsonDepth) + " levels");
                if (shape.values > kMaxGltfJsonValues)
                    fail("has more than " + std::to_string(kMaxGltfJsonValues) +
                         " JSON values (bulk data belongs in its buffers)");
                try
                {
                    root_ = json::parse(text.begin(), text.end());
                }
                catch (const json::exception &error)
                {
                    fail(std::string("is not valid JSON: ") + error.what());
                }
                if (!root_.is_object())
                    fail("is not a glTF file: its JSON is not an object");
            }

            std::string_view glbChunks()
            {
                if (bytes_.size() < kGlbHeaderBytes + kChunkHeaderBytes)
                    fail("is a GLB too short for its header and first chunk");
                const std::uint32_t version = loadU32(bytes_, 4), length = loadU32(bytes_, 8);
                if (version != 2)
                    fail("is a GLB of version " + std::to_string(version) + " (only 2 is supported)");
                if (length < kGlbHeaderBytes + kChunkHeaderBytes)
                    fail("is a GLB whose header promises " + std::to_string(length) +
                         " bytes, less than its own header and first chunk header (" +
                         std::to_string(kGlbHeaderBytes + kChunkHeaderBytes) + ")");
                if (length > bytes_.size())
                    fail("is a GLB whose header promises " + std::to_string(length) + " bytes, but the file has " +
                         std::to_string(bytes_.size()));
                const std::string_view glb = bytes_.substr(0, length);
                const std::uint32_t jsonLength = loadU32(glb, 12);
                if (loadU32(glb, 16) != kJsonChunk)
                    fail("is a GLB whose first chunk is not JSON");
                if (jsonLength > glb.size() - kGlbHeaderBytes - kChunkHeaderBytes)
                    fail("is a GLB whose JSON chunk length " + std::to_string(jsonLength) + " reaches beyond its " +
                         std::to_string(glb.size()) + " bytes");
                const std::size_t next = kGlbHeaderBytes + kChunkHeaderBytes + jsonLength;
                if (glb.size() - next >= kChunkHeaderBytes && loadU32(glb, next + 4) == kBinaryChunk)
                {
                    const std::uint32_t binLength = loadU32(glb, next);
                    if (binLength > glb.size() - next - kChunkHeaderBytes)
                        fail("is a GLB whose binary chunk length " + std::to_string(binLength) + " reaches beyond its " +
                             std::to_string(glb.size()) + " bytes");
                    binaryChunk_ = glb.substr(next + kChunkHeaderBytes, binLength);
                }
                return glb.substr(kGlbHeaderBytes + kChunkHeaderBytes, jsonLength);
            }

            void checkAsset() const
            {
                const json *asset = optionalMember(root_, "asset", "");
                if (asset == nullptr || !asset->is_object())
                    fail("has no asset object (is it glTF 2.0?)");
                const json *version = optionalMember(*asset, "version", "asset");
                if (version == nullptr || !version->is_string() || version->get<std::string>().rfind("2.", 0) != 0)
                    failAt("asset.version", "only glTF 2.x is supported, got " + (version ? version->dump().substr(0, 40) : "none"));
                if (const json *required = optionalMember(root_, "extensionsRequired", ""))
                {
                    if (!required->is_array())
                        failAt("extensionsRequired", "must be an array");
                    for (const json &name : *required)
                        if (!name.is_string() || !isHarmlessExtension(name.get<std::string>()))
                            failAt("extensionsRequired", "extension " + name.dump().substr(0, 60) +
                                                             " is not supported (it may change the geometry)");
                }
            }

            // --- JSON access with paths in messages ------------------------------------------

            const json *optionalMember(const json &object, const char *key, const std::string &where) const
            {
                if (!object.is_object())
                    failAt(where, "must be an object");
                const auto it = object.find(key);
                return it == object.end() ? nullptr : &*it;
            }

            const json &array(const char *key) const
            {
                static const json empty = json::array();
                const json *value = optionalMember(root_, key, "");
                if (value == nullptr)
                    return empty;
                if (!value->is_array())
                    failAt(key, "must be an array");
                return *value;
            }

            const json &element(const char *key, std::uint64_t index, const std::string &where) const
            {
                const json &list = array(key);
                if (index >= list.size())
                    failAt(where, "refers to " + std::string(key) + "[" + std::to_string(index) + "], but there are " +
                                      std::to_string(list.size()));
                if (!list[index].is_object())
                    failAt(std::string(key) + "[" + std::to_string(index) + "]", "must be an object");
                return list[index];
            }

            std::uint64_t unsignedValue(const json &value, const std::string &where) const
            {
                if (!value.is_number_unsigned())
                    failAt(where, "must be a non-negative integer, got " + value.dump().substr(0, 40));
                return value.get<std::uint64_t>();
            }

            std::optional<std::uint64_t> unsignedMember(const json &object, const char *key, const std::string &where) const
            {
                const json *value = optionalMember(object, key, where);
                if (value == nullptr)
                    return std::nullopt;
                return unsignedValue(*value, where + "." + key);
            }

            std::uint64_t requiredUnsigned(const json &object, const char *key, const std::string &where) const
            {
                const std::optional<std::uint64_t> value = unsignedMember(object, key, where);
                if (!value)
                    failAt(where + "." + key, "is required");
                return *value;
            }

            std::vector<double> numbers(const json &object, const char *key, std::size_t count, const std::string &where) const
            {
                const json *value = optionalMember(object, key, where);
                if (value == nullptr)
                    return {};
                if (!value->is_array() || value->size() != count)
                    failAt(where + "." + key, "must be an array of " + std::to_string(count) + " numbers");
                std::vector<double> out;
                for (const json &x : *value)
                {
                    if (!x.is_number())
                        failAt(where + "." + key, "must be an array of " + std::to_string(count) + " numbers");
                    out.push_back(x.get<double>());
                }
                return out;
            }

            // --- buffers -----------------------------------------------------------------------

            std::string_view bufferData(std::uint64_t index, const std::string &where)
            {
                const std::string name = "buffers[" + std::to_string(index) + "]";
                const json &buffer = element("buffers", index, where);
                auto cached = buffers_.find(index);
                if (cached == buffers_.end())
                {
                    const std::uint64_t byteLength = requiredUnsigned(buffer, "byteLength", name);
                    std::string_view data = loadBuffer(buffer, index, name);
                    if (data.size() < byteLength)
                        failAt(name, "byteLength " + std::to_string(byteLength) + " exceeds the " +
                                         std::to_string(data.size()) + " bytes of its data");
                    cached = buffers_.emplace(index, data.substr(0, byteLength)).first;
                }
                return cached->second;
            }

            std::string_view loadBuffer(const json &buffer, std::uint64_t index, const std::string &name)
            {
                const json *uri = optionalMember(buffer, "uri", name);
                if (uri == nullptr)
                {
                    if (index != 0 || !binaryChunk_)
                        failAt(name, "has no uri (only a GLB's first buffer may use its binary chunk)");
                    return *binaryChunk_;
                }
                if (!uri->is_string())
                    failAt(name + ".uri", "must be a string");
                const std::string text = uri->get<std::string>();
                storage_.push_back(text.rfind("data:", 0) == 0 ? decodeDataUri(text, name + ".uri")
                                                               : readReferencedFile(text, name + ".uri"));
                return storage_.back();
            }

            std::string decodeDataUri(const std::string &uri, const std::string &where) const
            {
                const std::size_t comma = uri.find(',');
                if (comma == std::string::npos || uri.compare(comma - std::min<std::size_t>(comma, 7), 7, ";base64") != 0)
                    failAt(where, "a data: URI must be base64 (';base64,')");
                std::string out;
                out.reserve((uri.size() - comma) / 4 * 3 + 3);
                unsigned accumulator = 0;
                int bits = 0;
                for (std::size_t i = comma + 1; i < uri.size(); ++i)
                {
                    if (uri[i] == '=')
                        break;
                    const int value = base64Value(uri[i]);
                    if (value < 0)
                        failAt(where, "the data: URI holds a character that is not base64");
                    accumulator = (accumulator << 6) | static_cast<unsigned>(value);
                    bits += 6;
                    if (bits >= 8)
                    {
                        bits -= 8;
                        out.push_back(static_cast<char>((accumulator >> bits) & 0xFF));
                    }
                }
                return out;
            }

            std::string readReferencedFile(const std::string &uri, const std::string &where)
            {
                std::string relative;
                if (!percentDecode(uri, relative) || relative.empty() || relative.find('\0') != std::string::npos)
                    failAt(where, "is not a valid relative URI");
                const std::size_t colon = relative.find(':'), slash = relative.find('/');
                if (relative[0] == '/' || (colon != std::string::npos && (slash == std::string::npos || colon < slash)))
                    failAt(where, "'" + uri.substr(0, 80) + "' is not a relative reference to a file beside the glTF "
                                  "(absolute paths and URI schemes other than data: are refused)");
                const fs::path base = fs::path(path_).parent_path();
                const fs::path file = base / relative;
                const std::string why = mesh_file::whyNotARegularFile(file.string());
                if (!why.empty())
                    failAt(where, "'" + file.string() + "' " + why);
                std::error_code error;
                const fs::path resolved = fs::canonical(file, error);
                const fs::path root = fs::canonical(referenceRoot_.empty() ? (base.empty() ? fs::path(".") : base)
                                                                           : fs::path(referenceRoot_),
                                                    error);
                const fs::path inside = resolved.lexically_relative(root);
                if (error || inside.empty() || *inside.begin() == "..")
                    failAt(where, "'" + file.string() + "' lies outside the folder " + root.string() +
                                      " that files a mesh references must lie in");
                return mesh_file::readRegularFile(resolved.string(), "glTF buffer file", budget_, keyPath_);
            }

            // --- accessors ---------------------------------------------------------------------

            AccessorLayout layout(std::uint64_t index, const std::string &where)
            {
                const std::string name = "accessors[" + std::to_string(index) + "]";
                const json &accessor = element("accessors", index, where);
                AccessorLayout out;
                const std::optional<ComponentType> type =
                    componentType(static_cast<std::int64_t>(requiredUnsigned(accessor, "componentType", name)));
                if (!type)
                    failAt(name + ".componentType", "is not a glTF component type");
                out.type = *type;
                out.count = requiredUnsigned(accessor, "count", name);
                if (out.count == 0)
                    failAt(name + ".count", "must be >= 1");
                const json *typeName = optionalMember(accessor, "type", name);
                static const std::map<std::string, int> kComponents = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3},
                                                                        {"VEC4", 4},   {"MAT2", 4}, {"MAT3", 9},
                                                                        {"MAT4", 16}};
                if (typeName == nullptr || !typeName->is_string() || kComponents.count(typeName->get<std::string>()) == 0)
                    failAt(name + ".type", "must be SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3 or MAT4");
                out.components = kComponents.at(typeName->get<std::string>());
                if (const json *normalized = optionalMember(accessor, "normalized", name))
                    out.normalized = normalized->is_boolean() && normalized->get<bool>();
                const std::size_t elementBytes = static_cast<std::size_t>(out.components * out.type.bytes);
                out.stride = elementBytes;
                const std::optional<std::uint64_t> view = unsignedMember(accessor, "bufferView", name);
                if (view)
                    out.bytes = viewBytes(*view, requiredOffset(accessor, name), elementBytes, out, name);
                return out;
            }

            std::uint64_t requiredOffset(const json &object, const std::string &name) const
            {
                return unsignedMember(object, "byteOffset", name).value_or(0);
            }

            /** The bytes of \e layout's elements in buffer view \e viewIndex from \e offset; sets the stride. */
            std::string_view viewBytes(std::uint64_t viewIndex, std::uint64_t offset, std::size_t elementBytes,
                                       AccessorLayout &layout, const std::string &where)
            {
                const std::string name = "bufferViews[" + std::to_string(viewIndex) + "]";
                const json &view = element("bufferViews", viewIndex, where + ".bufferView");
                const std::uint64_t viewOffset = unsignedMember(view, "byteOffset", name).value_or(0);
                const std::uint64_t viewLength = requiredUnsigned(view, "byteLength", name);
                if (const std::optional<std::uint64_t> stride = unsignedMember(view, "byteStride", name))
                {
                    if (*stride < 4 || *stride > 252 || *stride % 4 != 0)
                        failAt(name + ".byteStride", "must be a multiple of 4 in [4, 252]");
                    if (*stride < elementBytes)
                        failAt(name + ".byteStride", "is smaller than the elements of " + where);
                    layout.stride = static_cast<std::size_t>(*stride);
                }
                const std::string_view buffer = bufferData(requiredUnsigned(view, "buffer", name), name + ".buffer");
                if (viewOffset > buffer.size() || viewLength > buffer.size() - viewOffset)
                    failAt(name, "reaches beyond its buffer of " + std::to_string(buffer.size()) + " bytes");
                const std::uint64_t span = layout.stride * (layout.count - 1) + elementBytes;
                if (layout.count - 1 > (std::uint64_t{1} << 40) / layout.stride || offset > viewLength ||
                    span > viewLength - offset)
                    failAt(where, std::to_string(layout.count) + " elements from byte " + std::to_string(offset) +
                                      " reach beyond its buffer view of " + std::to_string(viewLength) + " bytes");
                return buffer.substr(static_cast<std::size_t>(viewOffset + offset), static_cast<std::size_t>(span));
            }

            /** Component \e k of every element of accessor \e index, sparse substitution applied. */
            std::vector<double> values(std::uint64_t index, int wantedComponents, const std::string &where)
            {
                AccessorLayout a = layout(index, where);
                const std::string name = "accessors[" + std::to_string(index) + "]";
                if (a.components != wantedComponents)
                    failAt(name + ".type", "must have " + std::to_string(wantedComponents) + " components for " + where);
                std::vector<double> out(static_cast<std::size_t>(a.count * a.components), 0.0);
                if (!a.bytes.empty())
                    for (std::uint64_t i = 0; i < a.count; ++i)
                        decodeElement(a, a.bytes.data() + i * a.stride, out.data() + i * a.components);
                applySparse(index, a, out);
                return out;
            }

            void decodeElement(const AccessorLayout &a, const char *at, double *out) const
            {
                for (int c = 0; c < a.components; ++c)
                    out[c] = decodeComponent(reinterpret_cast<const unsigned char *>(at) + c * a.type.bytes, a.type,
                                             a.normalized);
            }

            void applySparse(std::uint64_t index, const AccessorLayout &a, std::vector<double> &out)
            {
                const std::string name = "accessors[" + std::to_string(index) + "]";
                const json *sparse = optionalMember(element("accessors", index, name), "sparse", name);
                if (sparse == nullptr)
                    return;
                const std::string where = name + ".sparse";
                const std::uint64_t count = requiredUnsigned(*sparse, "count", where);
                if (count == 0 || count > a.count)
                    failAt(where + ".count", "must be in [1, " + std::to_string(a.count) + "]");
                const json *indices = optionalMember(*sparse, "indices", where);
                const json *replacements = optionalMember(*sparse, "values", where);
                if (indices == nullptr || replacements == nullptr)
                    failAt(where, "needs indices and values");
                AccessorLayout indexLayout;
                const std::optional<ComponentType> indexType = componentType(
                    static_cast<std::int64_t>(requiredUnsigned(*indices, "componentType", where + ".indices")));
                if (!indexType || indexType->isFloat || indexType->isSigned)
                    failAt(where + ".indices.componentType", "must be an unsigned integer type");
                indexLayout.type = *indexType;
                indexLayout.components = 1;
                indexLayout.count = count;
                indexLayout.stride = static_cast<std::size_t>(indexType->bytes);
                indexLayout.bytes = viewBytes(requiredUnsigned(*indices, "bufferView", where + ".indices"),
                                              requiredOffset(*indices, where + ".indices"), indexLayout.stride,
                                              indexLayout, where + ".indices");
                AccessorLayout valueLayout = a;
                valueLayout.count = count;
                valueLayout.stride = static_cast<std::size_t>(a.components * a.type.bytes);
                valueLayout.bytes = viewBytes(requiredUnsigned(*replacements, "bufferView", where + ".values"),
                                              requiredOffset(*replacements, where + ".values"), valueLayout.stride,
                                              valueLayout, where + ".values");
                for (std::uint64_t i = 0; i < count; ++i)
                {
                    double target = 0.0;
                    decodeElement(indexLayout, indexLayout.bytes.data() + i * indexLayout.stride, &target);
                    if (target >= static_cast<double>(a.count))
                        failAt(where + ".indices", "index " + std::to_string(static_cast<std::uint64_t>(target)) +
                                                       " is out of range (" + std::to_string(a.count) + " elements)");
                    decodeElement(valueLayout, valueLayout.bytes.data() + i * valueLayout.stride,
                                  out.data() + static_cast<std::size_t>(target) * a.components);
                }
            }

            // --- meshes and primitives ---------------------------------------------------------

            enum Mode
            {
                kTriangles = 4,
                kStrip = 5,
                kFan = 6
            };

            struct Primitive
            {
                std::uint64_t position;
                std::optional<std::uint64_t> indices;
                std::uint64_t mode;
                std::string name;
            };

            const std::vector<Primitive> &primitives(std::size_t meshIndex)
            {
                auto cached = primitives_.find(meshIndex);
                if (cached != primitives_.end())
                    return cached->second;
                const std::string name = "meshes[" + std::to_string(meshIndex) + "]";
                const json &mesh = element("meshes", meshIndex, name);
                const json *list = optionalMember(mesh, "primitives", name);
                if (list == nullptr || !list->is_array())
                    failAt(name + ".primitives", "must be an array");
                std::vector<Primitive> out;
                for (std::size_t p = 0; p < list->size(); ++p)
                {
                    const std::string where = name + ".primitives[" + std::to_string(p) + "]";
                    const json &primitive = (*list)[p];
                    const json *attributes = optionalMember(primitive, "attributes", where);
                    if (attributes == nullptr)
                        failAt(where + ".attributes", "is required");
                    const std::optional<std::uint64_t> position = unsignedMember(*attributes, "POSITION", where + ".attributes");
                    const std::uint64_t mode = unsignedMember(primitive, "mode", where).value_or(kTriangles);
                    if (mode > kFan)
                        failAt(where + ".mode", "must be 0..6");
                    if (!position || mode < kTriangles)
                        continue;  // no positions, or points and lines: no surface
                    if (optionalMember(primitive, "extensions", where) != nullptr &&
                        primitive["extensions"].is_object() && primitive["extensions"].contains("KHR_draco_mesh_compression"))
                        failAt(where, "is Draco-compressed, which is not supported");
                    out.push_back({*position, unsignedMember(primitive, "indices", where), mode, where});
                }
                return primitives_.emplace(meshIndex, std::move(out)).first->second;
            }

            std::uint64_t cornerCount(const Primitive &primitive)
            {
                return primitive.indices ? layout(*primitive.indices, primitive.name + ".indices").count
                                         : layout(primitive.position, primitive.name + ".attributes.POSITION").count;
            }

            static std::uint64_t trianglesOf(std::uint64_t corners, std::uint64_t mode)
            {
                if (mode == kTriangles)
                    return corners / 3;
                return corners >= 3 ? corners - 2 : 0;
            }

            std::uint64_t meshTriangles(std::size_t meshIndex)
            {
                std::uint64_t total = 0;
                for (const Primitive &primitive : primitives(meshIndex))
                    total += trianglesOf(cornerCount(primitive), primitive.mode);
                return total;
            }

            std::uint64_t meshVertices(std::size_t meshIndex)
            {
                std::uint64_t total = 0;
                for (const Primitive &primitive : primitives(meshIndex))
                    total += layout(primitive.position, primitive.name + ".attributes.POSITION").count;
                return total;
            }

            const std::vector<double> &positions(std::uint64_t accessor, const std::string &where)
            {
                auto cached = positions_.find(accessor);
                if (cached == positions_.end())
                    cached = positions_.emplace(accessor, values(accessor, 3, where)).first;
                return cached->second;
            }

            std::vector<std::uint32_t> indices(const Primitive &primitive, std::uint64_t vertexCount)
            {
                if (!primitive.indices)
                {
                    std::vector<std::uint32_t> sequence(static_cast<std::size_t>(vertexCount));
                    for (std::size_t i = 0; i < sequence.size(); ++i)
                        sequence[i] = static_cast<std::uint32_t>(i);
                    return sequence;
                }
                const std::string where = primitive.name + ".indices";
                const AccessorLayout a = layout(*primitive.indices, where);
                if (a.type.isFloat || a.type.isSigned || a.normalized)
                    failAt(where, "must be an unsigned byte, short or int accessor");
                const std::vector<double> raw = values(*primitive.indices, 1, where);
                std::vector<std::uint32_t> out(raw.size());
                for (std::size_t i = 0; i < raw.size(); ++i)
                {
                    if (raw[i] >= static_cast<double>(vertexCount))
                        failAt(where, "vertex index " + std::to_string(static_cast<std::uint64_t>(raw[i])) +
                                          " is out of range (" + std::to_string(vertexCount) + " vertices)");
                    out[i] = static_cast<std::uint32_t>(raw[i]);
                }
                return out;
            }

            void appendMesh(std::size_t meshIndex, const Eigen::Matrix4d &transform)
            {
                for (const Primitive &primitive : primitives(meshIndex))
                {
                    const std::vector<double> &p = positions(primitive.position, primitive.name + ".attributes.POSITION");
                    const std::uint64_t vertexCount = p.size() / 3;
                    const auto base = static_cast<std::uint32_t>(mesh_.vertices.size());
                    for (std::size_t v = 0; v < vertexCount; ++v)
                        mesh_.vertices.push_back(
                            (transform * Eigen::Vector4d(p[3 * v], p[3 * v + 1], p[3 * v + 2], 1.0)).head<3>());
                    const std::vector<std::uint32_t> corner = indices(primitive, vertexCount);
                    const std::size_t n = corner.size();
                    if (primitive.mode == kTriangles)
                        for (std::size_t k = 0; k + 2 < n; k += 3)
                            mesh_.triangles.push_back({base + corner[k], base + corner[k + 1], base + corner[k + 2]});
                    else if (primitive.mode == kStrip)
                        for (std::size_t k = 0; k + 2 < n; ++k)
                            mesh_.triangles.push_back(k % 2 == 0 ? std::array<std::uint32_t, 3>{base + corner[k], base + corner[k + 1], base + corner[k + 2]}
                                                                 : std::array<std::uint32_t, 3>{base + corner[k + 1], base + corner[k], base + corner[k + 2]});
                    else
                        for (std::size_t k = 1; k + 1 < n; ++k)
                            mesh_.triangles.push_back({base + corner[0], base + corner[k], base + corner[k + 1]});
                }
            }

            // --- scenes and nodes --------------------------------------------------------------

            Eigen::Matrix4d localTransform(const json &node, const std::string &where) const
            {
                Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
                const std::vector<double> matrix = numbers(node, "matrix", 16, where);
                if (!matrix.empty())
                {
                    for (int i = 0; i < 16; ++i)
                        m(i % 4, i / 4) = matrix[static_cast<std::size_t>(i)];  // column-major
                    return m;
                }
                const std::vector<double> t = numbers(node, "translation", 3, where);
                const std::vector<double> r = numbers(node, "rotation", 4, where);
                const std::vector<double> s = numbers(node, "scale", 3, where);
                Eigen::Matrix3d linear = Eigen::Matrix3d::Identity();
                if (!r.empty())
                {
                    Eigen::Quaterniond q(r[3], r[0], r[1], r[2]);  // glTF stores x, y, z, w
                    if (q.norm() > 0.0 && std::isfinite(q.norm()))
                        linear = q.normalized().toRotationMatrix();
                }
                if (!s.empty())
                    linear = linear * Eigen::Vector3d(s[0], s[1], s[2]).asDiagonal();
                m.topLeftCorner<3, 3>() = linear;
                if (!t.empty())
                    m.topRightCorner<3, 1>() = Eigen::Vector3d(t[0], t[1], t[2]);
                return m;
            }

            std::vector<std::uint64_t> indexList(const json &object, const char *key, const std::string &where) const
            {
                const json *value = optionalMember(object, key, where);
                if (value == nullptr)
                    return {};
                if (!value->is_array())
                    failAt(where + "." + key, "must be an array of indices");
                std::vector<std::uint64_t> out;
                for (std::size_t i = 0; i < value->size(); ++i)
                    out.push_back(unsignedValue((*value)[i], where + "." + key + "[" + std::to_string(i) + "]"));
                return out;
            }

            /** Each node's parent (-1: none); a node with two parents is refused. */
            std::vector<std::int64_t> parents(const json &nodes) const
            {
                std::vector<std::int64_t> parent(nodes.size(), -1);
                for (std::size_t n = 0; n < nodes.size(); ++n)
                {
                    const std::string where = "nodes[" + std::to_string(n) + "]";
                    for (std::uint64_t child : indexList(nodes[n], "children", where))
                    {
                        if (child >= nodes.size())
                            failAt(where + ".children", "refers to node " + std::to_string(child) + ", but there are " +
                                                            std::to_string(nodes.size()));
                        if (parent[child] != -1 || child == n)
                            failAt(where + ".children", "node " + std::to_string(child) +
                                                            " has a second parent (glTF node hierarchies are disjoint trees)");
                        parent[child] = static_cast<std::int64_t>(n);
                    }
                }
                return parent;
            }

            std::vector<std::uint64_t> sceneRoots(const json &nodes, const std::vector<std::int64_t> &parent) const
            {
                const json &scenes = array("scenes");
                if (scenes.empty())
                {
                    std::vector<std::uint64_t> roots;
                    for (std::size_t n = 0; n < nodes.size(); ++n)
                        if (parent[n] == -1)
                            roots.push_back(n);
                    return roots;
                }
                const std::uint64_t scene = unsignedMember(root_, "scene", "").value_or(0);
                const std::string where = "scenes[" + std::to_string(scene) + "]";
                const json &chosen = element("scenes", scene, "scene");
                std::vector<std::uint64_t> roots = indexList(chosen, "nodes", where);
                std::set<std::uint64_t> seen;
                for (std::uint64_t r : roots)
                {
                    if (r >= nodes.size())
                        failAt(where + ".nodes", "refers to node " + std::to_string(r) + ", but there are " +
                                                     std::to_string(nodes.size()));
                    if (parent[r] != -1)
                        failAt(where + ".nodes", "node " + std::to_string(r) + " is a root but has a parent");
                    if (!seen.insert(r).second)
                        failAt(where + ".nodes", "lists node " + std::to_string(r) + " twice");
                }
                return roots;
            }

            /** (mesh, world transform) of every mesh the scene places, in depth-first order. */
            std::vector<std::pair<std::size_t, Eigen::Matrix4d>> meshInstances()
            {
                const json &nodes = array("nodes");
                if (nodes.size() > kMaxGltfNodes)
                    failAt("nodes", "has " + std::to_string(nodes.size()) + " nodes, more than the limit of " +
                                        std::to_string(kMaxGltfNodes));
                for (std::size_t n = 0; n < nodes.size(); ++n)
                    if (!nodes[n].is_object())
                        failAt("nodes[" + std::to_string(n) + "]", "must be an object");
                const std::vector<std::int64_t> parent = parents(nodes);
                std::vector<std::pair<std::size_t, Eigen::Matrix4d>> instances;
                std::vector<std::pair<std::uint64_t, Eigen::Matrix4d>> stack;
                const std::vector<std::uint64_t> roots = sceneRoots(nodes, parent);
                for (auto it = roots.rbegin(); it != roots.rend(); ++it)
                    stack.emplace_back(*it, Eigen::Matrix4d::Identity());
                while (!stack.empty())
                {
                    const auto [n, above] = stack.back();
                    stack.pop_back();
                    const std::string where = "nodes[" + std::to_string(n) + "]";
                    const Eigen::Matrix4d transform = above * localTransform(nodes[n], where);
                    if (const std::optional<std::uint64_t> mesh = unsignedMember(nodes[n], "mesh", where))
                    {
                        element("meshes", *mesh, where + ".mesh");
                        instances.emplace_back(static_cast<std::size_t>(*mesh), transform);
                    }
                    const std::vector<std::uint64_t> children = indexList(nodes[n], "children", where);
                    for (auto it = children.rbegin(); it != children.rend(); ++it)
                        stack.emplace_back(*it, transform);
                }
                return instances;
            }

            std::string_view bytes_;
            const std::string &path_;
            const std::string &keyPath_;
            mesh_file::Budget &budget_;
            const std::string &referenceRoot_;
            json root_;
            std::optional<std::string_view> binaryChunk_;
            std::deque<std::string> storage_;  // never moves what buffers_ views
            std::map<std::uint64_t, std::string_view> buffers_;
            std::map<std::size_t, std::vector<Primitive>> primitives_;
            std::map<std::uint64_t, std::vector<double>> positions_;
            TriangleMesh mesh_;
        };
    }  // namespace

    bool GltfReader::isGlb(std::string_view bytes) { return bytes.size() >= 4 && loadU32(bytes, 0) == kGlbMagic; }

    TriangleMesh GltfReader::parse(std::string_view bytes, const std::string &path, const std::string &keyPath,
                                   mesh_file::Budget &budget, const std::string &referenceRoot)
    {
        return GltfParser(bytes, path, keyPath, budget, referenceRoot).parse();
    }
}  // namespace flexroute
