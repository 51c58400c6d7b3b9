// component.stl, component.glb, route.vtp, clearance.csv/svg: parsed back and checked against the
// exact centre-line geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "result/ResultTestSupport.h"
#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/result/SampledConfiguration.h"
#include "flexroute/outputs/PlotWriters.h"
#include "flexroute/outputs/TubeMesh.h"

using namespace flexroute;

namespace
{
    SampledConfiguration configurationOf(const Route &route, const std::string &name, double spacing = 1.0)
    {
        SampledConfiguration c{name, {}};
        for (const CurveSample &s : route.sample(spacing))
        {
            ConfigurationSample sample;
            sample.s = s.s;
            sample.position = s.position;
            sample.tangent = s.tangent;
            sample.curvature = s.curvature;
            sample.clearance = 3.0 + std::sin(s.s / 20.0);
            c.samples.push_back(sample);
        }
        return c;
    }

    std::uint32_t u32(const std::string &bytes, std::size_t at)
    {
        std::uint32_t v = 0;
        std::memcpy(&v, bytes.data() + at, 4);
        return v;
    }

    float f32(const std::string &bytes, std::size_t at)
    {
        float v = 0;
        std::memcpy(&v, bytes.data() + at, 4);
        return v;
    }

    /** Every vertex lies at the tube radius from the exact centre-line (the caps are fans over the end rings). */
    void expectOnTube(const std::vector<Eigen::Vector3d> &vertices, const Route &route, double radius)
    {
        for (const Eigen::Vector3d &v : vertices)
            ASSERT_NEAR(test::distanceToRoute(v, route), radius, 2e-4) << v.transpose();  // float coordinates of ~100 mm
    }

    /** The triangles of a binary STL with their corners merged by exact coordinates (as VTK's reader
        merges them): vertex ids per triangle. */
    std::vector<std::array<std::size_t, 3>> stlTrianglesByVertex(const std::string &stl)
    {
        std::map<std::array<float, 3>, std::size_t> ids;
        std::vector<std::array<std::size_t, 3>> triangles;
        const std::uint32_t count = u32(stl, 80);
        for (std::uint32_t t = 0; t < count; ++t)
        {
            std::array<std::size_t, 3> triangle{};
            for (int c = 0; c < 3; ++c)
            {
                const std::size_t at = 84 + 50 * t + 12 + 12 * c;
                const std::array<float, 3> corner{f32(stl, at), f32(stl, at + 4), f32(stl, at + 8)};
                triangle[c] = ids.emplace(corner, ids.size()).first->second;
            }
            triangles.push_back(triangle);
        }
        return triangles;
    }

    /** One solid of a triangle soup: its triangles and how its edges are used. */
    struct StlSolid
    {
        std::size_t vertices{0};
        std::size_t triangles{0};
        std::size_t edges{0};
        std::size_t edgesNotUsedTwice{0};  ///< undirected edges used by != 2 triangles
        std::size_t directedEdgesTwice{0};  ///< directed edges used twice (inconsistent orientation)
    };

    /** The connected components of \e triangles (through shared vertices) as solids. */
    std::vector<StlSolid> solidsOf(const std::vector<std::array<std::size_t, 3>> &triangles)
    {
        std::size_t vertexCount = 0;
        for (const auto &t : triangles)
            vertexCount = std::max({vertexCount, t[0] + 1, t[1] + 1, t[2] + 1});
        std::vector<std::size_t> parent(vertexCount);
        for (std::size_t v = 0; v < vertexCount; ++v)
            parent[v] = v;
        const std::function<std::size_t(std::size_t)> root = [&](std::size_t v) {
            return parent[v] == v ? v : parent[v] = root(parent[v]);
        };
        for (const auto &t : triangles)
            for (int c = 1; c < 3; ++c)
                parent[root(t[c])] = root(t[0]);
        std::map<std::size_t, StlSolid> solids;
        std::map<std::size_t, std::map<std::pair<std::size_t, std::size_t>, int>> undirected, directed;
        std::map<std::size_t, std::set<std::size_t>> vertices;
        for (const auto &t : triangles)
        {
            const std::size_t id = root(t[0]);
            ++solids[id].triangles;
            for (int c = 0; c < 3; ++c)
            {
                const std::size_t a = t[c], b = t[(c + 1) % 3];
                vertices[id].insert(a);
                ++directed[id][{a, b}];
                ++undirected[id][{std::min(a, b), std::max(a, b)}];
            }
        }
        std::vector<StlSolid> result;
        for (auto &[id, solid] : solids)
        {
            solid.vertices = vertices[id].size();
            solid.edges = undirected[id].size();
            for (const auto &[edge, uses] : undirected[id])
                solid.edgesNotUsedTwice += uses == 2 ? 0 : 1;
            for (const auto &[edge, uses] : directed[id])
                solid.directedEdgesTwice += uses > 1 ? 1 : 0;
            result.push_back(solid);
        }
        return result;
    }

    /** A refined copy of \e nominal that sags between the ports it shares with it. */
    SampledConfiguration saggingCopy(const SampledConfiguration &nominal)
    {
        SampledConfiguration refined = nominal;
        refined.name = "refined";
        const double length = nominal.samples.back().s;
        for (ConfigurationSample &sample : refined.samples)
            sample.position.z() -= 3.0 * std::sin(kPi * sample.s / length);
        return refined;
    }
}  // namespace

TEST(TubeMesh, BinaryStlParsesBackWithVerticesOnTheTube)
{
    const Route route = test::threeBendRoute();
    const SampledConfiguration nominal = configurationOf(route, "nominal");
    const TubeMesh tube = makeTubeMesh(nominal, 2.0, 12);
    const std::size_t rings = nominal.samples.size();
    EXPECT_EQ(tube.triangles.size(), 2 * 12 * (rings - 1) + 2 * (12 - 2));  // sides + two fan caps
    const std::string stl = stlBinary({tube});
    ASSERT_GE(stl.size(), 84u);
    const std::uint32_t count = u32(stl, 80);
    EXPECT_EQ(count, tube.triangles.size());
    ASSERT_EQ(stl.size(), 84u + 50u * count);
    std::vector<Eigen::Vector3d> vertices;
    int outward = 0;
    for (std::uint32_t t = 0; t < count; ++t)
    {
        const std::size_t at = 84 + 50 * t;
        Eigen::Vector3d n, corners[3];
        for (int k = 0; k < 3; ++k)
            n[k] = f32(stl, at + 4 * k);
        for (int c = 0; c < 3; ++c)
        {
            for (int k = 0; k < 3; ++k)
                corners[c][k] = f32(stl, at + 12 + 12 * c + 4 * k);
            vertices.push_back(corners[c]);
        }
        EXPECT_NEAR(n.norm(), 1.0, 1e-5);
        // Facet normals point away from the centre-line (the tube is closed and oriented).
        const Eigen::Vector3d centroid = (corners[0] + corners[1] + corners[2]) / 3.0;
        const Eigen::Vector3d probe = centroid + 0.2 * n;
        outward += test::distanceToRoute(probe, route) > test::distanceToRoute(centroid, route) - 1e-9 ? 1 : 0;
    }
    EXPECT_EQ(outward, static_cast<int>(count));
    expectOnTube(vertices, route, 2.0);
}

TEST(TubeMesh, ComponentStlHoldsEachTubeAsAClosedManifoldSolid)
{
    // Nominal and refined share their port poses. Merged by coordinates, as VTK reads an STL, each
    // tube must be its own connected solid, every edge used by exactly two triangles in opposite
    // directions, and of a sphere's topology (V - E + F = 2).
    const Route route = test::threeBendRoute();
    const SampledConfiguration nominal = configurationOf(route, "nominal");
    const std::vector<SampledConfiguration> configurations{nominal, saggingCopy(nominal)};
    const std::vector<StlSolid> solids = solidsOf(stlTrianglesByVertex(stlBinary(makeComponentTubes(configurations, 2.0))));
    ASSERT_EQ(solids.size(), 2u);
    for (const StlSolid &solid : solids)
    {
        EXPECT_EQ(solid.edgesNotUsedTwice, 0u);
        EXPECT_EQ(solid.directedEdgesTwice, 0u);
        EXPECT_EQ(static_cast<long>(solid.vertices) - static_cast<long>(solid.edges) + static_cast<long>(solid.triangles), 2);
    }
    // Without the phase the two tubes fuse at the start port, where both frames start alike: the 16
    // ring edges and the 13 fan diagonals of the cap are used four times. (At the far port the rings
    // differ: the rotation-minimising frames were transported along different curves.)
    const std::vector<TubeMesh> fused{makeTubeMesh(configurations[0], 2.0), makeTubeMesh(configurations[1], 2.0)};
    const std::vector<StlSolid> one = solidsOf(stlTrianglesByVertex(stlBinary(fused)));
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0].edgesNotUsedTwice, 16u + 13u);
}

TEST(TubeMesh, RotationMinimisingFramesDoNotTwistOnStraights)
{
    // On a straight leg the ring's first vertex keeps its offset direction from ring to ring.
    const Route route = test::threeBendRoute();
    const SampledConfiguration nominal = configurationOf(route, "nominal");
    const TubeMesh tube = makeTubeMesh(nominal, 2.0, 8);
    const Eigen::Vector3f first = tube.positions[0] - Eigen::Vector3f::Zero();
    for (int ring = 1; ring < 70; ++ring)  // s < 70: still on the first straight (x axis)
    {
        const Eigen::Vector3f offset = tube.positions[8 * ring] - nominal.samples[ring].position.cast<float>();
        EXPECT_LT((offset - first).norm(), 1e-4) << ring;
    }
    EXPECT_THROW(makeTubeMesh(SampledConfiguration{"one", {ConfigurationSample{}}}, 2.0), InvalidArgument);
    EXPECT_THROW(makeTubeMesh(configurationOf(route, "x"), -1.0), InvalidArgument);
}

TEST(TubeMesh, GlbIsValidGltfBinaryWithOneMeshPerConfiguration)
{
    const Route route = test::threeBendRoute();
    const SampledConfiguration nominal = configurationOf(route, "nominal");
    SampledConfiguration refined = configurationOf(route, "refined", 2.0);
    for (ConfigurationSample &s : refined.samples)
        s.position.z() -= 0.5;  // a sagging copy
    const std::vector<TubeMesh> tubes{makeTubeMesh(nominal, 2.0), makeTubeMesh(refined, 2.0)};
    const std::string glb = glbFile(tubes);
    ASSERT_GE(glb.size(), 28u);
    EXPECT_EQ(u32(glb, 0), 0x46546C67u);  // "glTF"
    EXPECT_EQ(u32(glb, 4), 2u);
    EXPECT_EQ(u32(glb, 8), glb.size());
    const std::uint32_t jsonLength = u32(glb, 12);
    EXPECT_EQ(jsonLength % 4, 0u);
    EXPECT_EQ(u32(glb, 16), 0x4E4F534Au);  // "JSON"
    const std::string text = glb.substr(20, jsonLength);
    EXPECT_EQ(text.find_last_not_of(' ') + 1 + (text.size() - text.find_last_not_of(' ') - 1), text.size());
    const nlohmann::json gltf = nlohmann::json::parse(text);
    const std::size_t binAt = 20 + jsonLength;
    const std::uint32_t binLength = u32(glb, binAt);
    EXPECT_EQ(binLength % 4, 0u);
    EXPECT_EQ(u32(glb, binAt + 4), 0x004E4942u);  // "BIN\0"
    EXPECT_EQ(binAt + 8 + binLength, glb.size());
    const std::string bin = glb.substr(binAt + 8, binLength);
    EXPECT_EQ(gltf["asset"]["version"], "2.0");
    ASSERT_EQ(gltf["buffers"].size(), 1u);
    EXPECT_LE(gltf["buffers"][0]["byteLength"].get<std::size_t>(), binLength);
    EXPECT_GE(gltf["buffers"][0]["byteLength"].get<std::size_t>() + 3, binLength);
    ASSERT_EQ(gltf["meshes"].size(), 2u);
    EXPECT_EQ(gltf["meshes"][0]["name"], "nominal");
    EXPECT_EQ(gltf["meshes"][1]["name"], "refined");
    int meshNodes = 0;
    for (const auto &node : gltf["nodes"])
        meshNodes += node.contains("mesh") ? 1 : 0;
    EXPECT_EQ(meshNodes, 2);
    for (std::size_t m = 0; m < 2; ++m)
    {
        const auto &primitive = gltf["meshes"][m]["primitives"][0];
        const auto &position = gltf["accessors"][primitive["attributes"]["POSITION"].get<std::size_t>()];
        const auto &indices = gltf["accessors"][primitive["indices"].get<std::size_t>()];
        EXPECT_EQ(position["count"].get<std::size_t>(), tubes[m].positions.size());
        EXPECT_EQ(indices["count"].get<std::size_t>(), 3 * tubes[m].triangles.size());
        EXPECT_EQ(gltf["accessors"][primitive["attributes"]["NORMAL"].get<std::size_t>()]["count"], position["count"]);
        ASSERT_TRUE(position.contains("min") && position.contains("max"));
        const auto &view = gltf["bufferViews"][position["bufferView"].get<std::size_t>()];
        const std::size_t offset = view["byteOffset"].get<std::size_t>();
        EXPECT_EQ(offset % 4, 0u);
        ASSERT_LE(offset + view["byteLength"].get<std::size_t>(), bin.size());
        EXPECT_EQ(view["byteLength"].get<std::size_t>(), 12 * position["count"].get<std::size_t>());
        std::vector<Eigen::Vector3d> vertices;
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
        for (std::size_t v = 0; v < position["count"].get<std::size_t>(); ++v)
        {
            Eigen::Vector3d p(f32(bin, offset + 12 * v), f32(bin, offset + 12 * v + 4), f32(bin, offset + 12 * v + 8));
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
            vertices.push_back(p + (m == 1 ? Eigen::Vector3d(0, 0, 0.5) : Eigen::Vector3d::Zero()));
        }
        for (int k = 0; k < 3; ++k)
        {
            EXPECT_FLOAT_EQ(position["min"][k].get<float>(), static_cast<float>(lo[k]));
            EXPECT_FLOAT_EQ(position["max"][k].get<float>(), static_cast<float>(hi[k]));
        }
        expectOnTube(vertices, route, 2.0);
        const auto &indexView = gltf["bufferViews"][indices["bufferView"].get<std::size_t>()];
        for (std::size_t i = 0; i < indices["count"].get<std::size_t>(); ++i)
            ASSERT_LT(u32(bin, indexView["byteOffset"].get<std::size_t>() + 4 * i), tubes[m].positions.size());
    }
}

TEST(PlotWriters, VtpParsesBackWithArraysOfTheRightLength)
{
    const Route route = test::threeBendRoute();
    const std::vector<SampledConfiguration> configurations{configurationOf(route, "nominal"), configurationOf(route, "refined", 3.0)};
    const std::size_t points = configurations[0].samples.size() + configurations[1].samples.size();
    const test::XmlElement root = test::XmlParser(routeVtp(configurations)).parse();
    EXPECT_EQ(root.name, "VTKFile");
    EXPECT_EQ(root.attributes.at("type"), "PolyData");
    const auto pieces = root.findAll("Piece");
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_EQ(std::stoul(pieces[0]->attributes.at("NumberOfPoints")), points);
    EXPECT_EQ(pieces[0]->attributes.at("NumberOfLines"), "2");
    std::map<std::string, std::vector<double>> arrays;
    for (const test::XmlElement *array : root.findAll("DataArray"))
    {
        std::istringstream values(array->text);
        std::vector<double> numbers;
        for (double v; values >> v;)
            numbers.push_back(v);
        EXPECT_TRUE(values.eof()) << array->attributes.at("Name");
        std::vector<double> &all = arrays[array->attributes.at("Name")];  // `config` is point and cell data
        all.insert(all.end(), numbers.begin(), numbers.end());
    }
    for (const char *name : {"clearance", "curvature", "s"})
        EXPECT_EQ(arrays[name].size(), points) << name;
    EXPECT_EQ(arrays["Points"].size(), 3 * points);
    EXPECT_EQ(arrays["tangent"].size(), 3 * points);
    EXPECT_EQ(arrays["connectivity"].size(), points);
    ASSERT_EQ(arrays["offsets"].size(), 2u);
    EXPECT_EQ(arrays["offsets"][1], static_cast<double>(points));
    // Curvature 1/20 on the arcs, 0 on the straights; config ids 0 then 1.
    EXPECT_DOUBLE_EQ(*std::max_element(arrays["curvature"].begin(), arrays["curvature"].end()), 1.0 / 20.0);
    EXPECT_EQ(arrays["config"].size(), points + 2);  // point data + cell data
    EXPECT_NEAR(arrays["Points"][3 * 10], configurations[0].samples[10].position.x(), 1e-12);
    EXPECT_EQ(arrays["config"][points - 1], 1.0);
}

TEST(PlotWriters, ClearanceSvgIsWellFormedWithOnePointPerSample)
{
    const Route route = test::threeBendRoute();
    const std::vector<SampledConfiguration> configurations{configurationOf(route, "nominal"), configurationOf(route, "refined", 2.5)};
    const std::string svg = clearanceSvg(configurations, 1.0);
    const test::XmlElement root = test::XmlParser(svg).parse();
    EXPECT_EQ(root.name, "svg");
    const auto curves = root.findAll("polyline");
    ASSERT_EQ(curves.size(), 2u);
    for (std::size_t c = 0; c < 2; ++c)
    {
        std::istringstream points(curves[c]->attributes.at("points"));
        std::size_t count = 0;
        for (std::string pair; points >> pair; ++count)
            EXPECT_NE(pair.find(','), std::string::npos);
        EXPECT_EQ(count, configurations[c].samples.size());
    }
    std::string texts;
    for (const test::XmlElement *t : root.findAll("text"))
        texts += t->text + "|";
    EXPECT_NE(texts.find("arc length s [mm]"), std::string::npos);
    EXPECT_NE(texts.find("clearance [mm]"), std::string::npos);
    EXPECT_NE(texts.find("nominal"), std::string::npos);
    EXPECT_NE(texts.find("refined"), std::string::npos);
    EXPECT_NE(svg.find("id=\"zero\""), std::string::npos);
    EXPECT_THROW(clearanceSvg({}), InvalidArgument);
    EXPECT_THROW(test::XmlParser("<a><b></a>").parse(), std::runtime_error);  // the checker itself can fail
}

TEST(PlotWriters, ClearanceCsvHasOneRowPerSample)
{
    const Route route = test::threeBendRoute();
    const std::vector<SampledConfiguration> configurations{configurationOf(route, "nominal")};
    std::istringstream csv(clearanceCsv(configurations));
    std::string line;
    std::size_t rows = 0;
    while (std::getline(csv, line))
        rows += line.rfind("nominal,", 0) == 0;
    EXPECT_EQ(rows, configurations[0].samples.size());
}
