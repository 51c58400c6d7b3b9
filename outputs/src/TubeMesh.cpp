#include "flexroute/outputs/TubeMesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/geometry/Pose.h"

namespace flexroute
{
    namespace
    {
        Eigen::Vector3d anyPerpendicular(const Eigen::Vector3d &t)
        {
            const Eigen::Vector3d axis = std::abs(t.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
            return (axis - axis.dot(t) * t).normalized();
        }

        /** Rotation-minimising reference vectors r_i ⟂ t_i by the double reflection method. */
        std::vector<Eigen::Vector3d> rotationMinimisingFrames(const std::vector<Eigen::Vector3d> &x,
                                                              const std::vector<Eigen::Vector3d> &t)
        {
            std::vector<Eigen::Vector3d> r(x.size());
            r[0] = anyPerpendicular(t[0]);
            for (std::size_t i = 0; i + 1 < x.size(); ++i)
            {
                const Eigen::Vector3d v1 = x[i + 1] - x[i];
                const double c1 = v1.squaredNorm();
                Eigen::Vector3d rL = r[i], tL = t[i];
                if (c1 > 0.0)
                {
                    rL = r[i] - (2.0 / c1) * v1.dot(r[i]) * v1;
                    tL = t[i] - (2.0 / c1) * v1.dot(t[i]) * v1;
                }
                const Eigen::Vector3d v2 = t[i + 1] - tL;
                const double c2 = v2.squaredNorm();
                Eigen::Vector3d next = c2 > 0.0 ? Eigen::Vector3d(rL - (2.0 / c2) * v2.dot(rL) * v2) : rL;
                next -= next.dot(t[i + 1]) * t[i + 1];  // re-orthogonalise against round-off
                r[i + 1] = next.norm() > 1e-12 ? Eigen::Vector3d(next.normalized()) : anyPerpendicular(t[i + 1]);
            }
            return r;
        }

        /** A flat end cap over \e ring: a fan from its first vertex (no centre vertex, so that tubes
            ending at one port share no vertex), with its own vertices carrying the axial normal. */
        void appendCap(TubeMesh &mesh, const Eigen::Vector3d &outward, const std::vector<Eigen::Vector3d> &ring,
                       float clearance)
        {
            const auto base = static_cast<std::uint32_t>(mesh.positions.size());
            for (const Eigen::Vector3d &p : ring)
            {
                mesh.positions.push_back(p.cast<float>());
                mesh.normals.push_back(outward.cast<float>());
                mesh.clearance.push_back(clearance);
            }
            const auto sides = static_cast<std::uint32_t>(ring.size());
            // Ring order is counter-clockwise about the tangent: keep it for the end cap, flip it for the start cap.
            const bool alongRing = (ring[1] - ring[0]).cross(ring[2] - ring[0]).dot(outward) > 0.0;
            for (std::uint32_t k = 1; k + 1 < sides; ++k)
                if (alongRing)
                    mesh.triangles.push_back({base, base + k, base + k + 1});
                else
                    mesh.triangles.push_back({base, base + k + 1, base + k});
        }

        void appendFloats(std::string &buffer, const float *data, std::size_t count)
        {
            const std::size_t offset = buffer.size();
            buffer.resize(offset + count * sizeof(float));
            std::memcpy(&buffer[offset], data, count * sizeof(float));
        }

        void pad(std::string &buffer, char with)
        {
            while (buffer.size() % 4 != 0)
                buffer.push_back(with);
        }

        void appendU32(std::string &out, std::uint32_t value)
        {
            for (int i = 0; i < 4; ++i)
                out.push_back(static_cast<char>((value >> (8 * i)) & 0xffu));
        }
    }  // namespace

    Eigen::Vector3f clearanceColour(double clearance, double full)
    {
        static const float stops[5][3] = {{0.85f, 0.05f, 0.05f}, {1.0f, 0.55f, 0.0f}, {0.95f, 0.9f, 0.0f},
                                          {0.1f, 0.75f, 0.2f},   {0.1f, 0.35f, 0.95f}};
        double u = full > 0.0 && std::isfinite(clearance) ? clearance / full : (clearance > 0.0 ? 1.0 : 0.0);
        if (std::isnan(u))
            u = 0.0;
        u = std::clamp(u, 0.0, 1.0) * 4.0;
        const int i = std::min(3, static_cast<int>(u));
        const float f = static_cast<float>(u - i);
        return {stops[i][0] + f * (stops[i + 1][0] - stops[i][0]), stops[i][1] + f * (stops[i + 1][1] - stops[i][1]),
                stops[i][2] + f * (stops[i + 1][2] - stops[i][2])};
    }

    TubeMesh makeTubeMesh(const SampledConfiguration &configuration, double radius, int sides, double phase)
    {
        const auto &samples = configuration.samples;
        if (samples.size() < 2)
            throw InvalidArgument("tube mesh '" + configuration.name + "': needs at least 2 samples, got " +
                                  std::to_string(samples.size()));
        if (!std::isfinite(radius) || radius <= 0.0)
            throw InvalidArgument("tube mesh: radius must be finite and > 0, got " + formatNumber(radius));
        if (sides < 3)
            throw InvalidArgument("tube mesh: sides must be >= 3, got " + std::to_string(sides));
        if (!std::isfinite(phase))
            throw InvalidArgument("tube mesh: phase must be finite, got " + formatNumber(phase));
        std::vector<Eigen::Vector3d> x, t;
        for (std::size_t i = 0; i < samples.size(); ++i)
        {
            requireFinite(samples[i].position, "tube mesh sample position");
            x.push_back(samples[i].position);
            t.push_back(normalizedDirection(samples[i].tangent, "tube mesh sample tangent"));
        }
        const std::vector<Eigen::Vector3d> r = rotationMinimisingFrames(x, t);
        TubeMesh mesh;
        mesh.name = configuration.name;
        const auto n = static_cast<std::uint32_t>(sides);
        std::vector<Eigen::Vector3d> firstRing, lastRing;
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            const Eigen::Vector3d b = t[i].cross(r[i]);
            const auto clearance = static_cast<float>(samples[i].clearance);
            for (int k = 0; k < sides; ++k)
            {
                const double phi = 2.0 * kPi * k / sides + phase;
                const Eigen::Vector3d radial = std::cos(phi) * r[i] + std::sin(phi) * b;
                const Eigen::Vector3d p = x[i] + radius * radial;
                mesh.positions.push_back(p.cast<float>());
                mesh.normals.push_back(radial.cast<float>());
                mesh.clearance.push_back(clearance);
                if (i == 0)
                    firstRing.push_back(p);
                if (i + 1 == x.size())
                    lastRing.push_back(p);
            }
        }
        for (std::uint32_t i = 0; i + 1 < x.size(); ++i)
            for (std::uint32_t k = 0; k < n; ++k)
            {
                const std::uint32_t a = i * n + k, b = i * n + (k + 1) % n, c = a + n, d = b + n;
                mesh.triangles.push_back({a, b, d});
                mesh.triangles.push_back({a, d, c});
            }
        appendCap(mesh, -t.front(), firstRing, static_cast<float>(samples.front().clearance));
        appendCap(mesh, t.back(), lastRing, static_cast<float>(samples.back().clearance));
        return mesh;
    }

    std::vector<TubeMesh> makeComponentTubes(const std::vector<SampledConfiguration> &configurations, double radius,
                                             int sides)
    {
        std::vector<TubeMesh> tubes;
        const double step = 2.0 * kPi / sides;
        for (std::size_t i = 0; i < configurations.size(); ++i)
            tubes.push_back(makeTubeMesh(configurations[i], radius, sides,
                                         step * static_cast<double>(i) / static_cast<double>(configurations.size())));
        return tubes;
    }

    std::string stlBinary(const std::vector<TubeMesh> &meshes)
    {
        std::size_t count = 0;
        for (const TubeMesh &mesh : meshes)
            count += mesh.triangles.size();
        if (count > std::numeric_limits<std::uint32_t>::max())
            throw InvalidArgument("STL: " + std::to_string(count) + " triangles exceed the format's limit");
        std::string out(80, ' ');
        const char title[] = "flexroute component tube (binary STL, mm)";
        std::memcpy(&out[0], title, sizeof title - 1);
        appendU32(out, static_cast<std::uint32_t>(count));
        out.reserve(84 + 50 * count);
        for (const TubeMesh &mesh : meshes)
            for (const auto &tri : mesh.triangles)
            {
                const Eigen::Vector3f &a = mesh.positions[tri[0]], &b = mesh.positions[tri[1]], &c = mesh.positions[tri[2]];
                Eigen::Vector3f normal = (b - a).cross(c - a);
                normal = normal.norm() > 0.0f ? Eigen::Vector3f(normal.normalized()) : Eigen::Vector3f::Zero();
                float values[12];
                for (int i = 0; i < 3; ++i)
                {
                    values[i] = normal[i];
                    values[3 + i] = a[i];
                    values[6 + i] = b[i];
                    values[9 + i] = c[i];
                }
                appendFloats(out, values, 12);
                out.push_back('\0');
                out.push_back('\0');
            }
        return out;
    }

    std::string glbFile(const std::vector<TubeMesh> &meshes)
    {
        using nlohmann::json;
        std::string bin;
        json bufferViews = json::array(), accessors = json::array(), meshesJson = json::array(), nodes = json::array();
        json children = json::array(), materials = json::array();
        materials.push_back({{"name", "clearance"},
                             {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.6}}},
                             {"doubleSided", false}});
        double full = 1.0;
        for (const TubeMesh &mesh : meshes)
            for (float c : mesh.clearance)
                if (std::isfinite(c))
                    full = std::max(full, static_cast<double>(c));
        auto addView = [&](const std::string &bytes, int target) {
            pad(bin, '\0');
            bufferViews.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}, {"target", target}});
            bin += bytes;
            return bufferViews.size() - 1;
        };
        for (const TubeMesh &mesh : meshes)
        {
            std::string positions, normals, colours, indices;
            Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
            for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            {
                appendFloats(positions, mesh.positions[i].data(), 3);
                appendFloats(normals, mesh.normals[i].data(), 3);
                const Eigen::Vector3f colour = clearanceColour(mesh.clearance[i], full);
                appendFloats(colours, colour.data(), 3);
                lo = lo.cwiseMin(mesh.positions[i]);
                hi = hi.cwiseMax(mesh.positions[i]);
            }
            for (const auto &tri : mesh.triangles)
                for (std::uint32_t v : tri)
                    appendU32(indices, v);
            const auto count = mesh.positions.size();
            const std::size_t first = accessors.size();
            accessors.push_back({{"bufferView", addView(positions, 34962)}, {"componentType", 5126}, {"count", count},
                                 {"type", "VEC3"}, {"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}});
            accessors.push_back({{"bufferView", addView(normals, 34962)}, {"componentType", 5126}, {"count", count}, {"type", "VEC3"}});
            accessors.push_back({{"bufferView", addView(colours, 34962)}, {"componentType", 5126}, {"count", count}, {"type", "VEC3"}});
            accessors.push_back({{"bufferView", addView(indices, 34963)}, {"componentType", 5125},
                                 {"count", 3 * mesh.triangles.size()}, {"type", "SCALAR"}});
            meshesJson.push_back({{"name", mesh.name},
                                  {"primitives",
                                   {{{"attributes", {{"POSITION", first}, {"NORMAL", first + 1}, {"COLOR_0", first + 2}}},
                                     {"indices", first + 3},
                                     {"material", 0},
                                     {"mode", 4}}}}});
            nodes.push_back({{"name", mesh.name}, {"mesh", meshesJson.size() - 1}});
            children.push_back(nodes.size() - 1);
        }
        pad(bin, '\0');
        nodes.push_back({{"name", "component (mm)"}, {"scale", {0.001, 0.001, 0.001}}, {"children", children}});
        json gltf{{"asset", {{"version", "2.0"}, {"generator", "flexroute"}}},
                  {"scene", 0},
                  {"scenes", {{{"name", "flexroute"}, {"nodes", {nodes.size() - 1}}}}},
                  {"nodes", nodes},
                  {"materials", materials},
                  {"buffers", {{{"byteLength", bin.size()}}}},
                  {"bufferViews", bufferViews},
                  {"accessors", accessors}};
        if (!meshesJson.empty())
            gltf["meshes"] = meshesJson;
        if (bin.empty())
            for (const char *key : {"buffers", "bufferViews", "accessors"})
                gltf.erase(key);
        std::string text = gltf.dump();
        pad(text, ' ');
        std::string out;
        appendU32(out, 0x46546C67u);  // "glTF"
        appendU32(out, 2);
        appendU32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size())));
        appendU32(out, static_cast<std::uint32_t>(text.size()));
        appendU32(out, 0x4E4F534Au);  // "JSON"
        out += text;
        if (!bin.empty())
        {
            appendU32(out, static_cast<std::uint32_t>(bin.size()));
            appendU32(out, 0x004E4942u);  // "BIN\0"
            out += bin;
        }
        return out;
    }
}  // namespace flexroute
