// Tests of the procedural engine-bay generator (flexroute::scene): determinism, size, the binary STL
// read back with an independent reader, port and corridor clearance by an independent brute force,
// the scenario text parsed with yaml-cpp, and the helpers (spline, tessellation, distances, random).
#include "flexroute/scenes/CatmullRomSpline.h"
#include "flexroute/scenes/EngineBay.h"
#include "flexroute/scenes/MeshBuilder.h"
#include "flexroute/scenes/SceneError.h"
#include "flexroute/scenes/SeededRandom.h"
#include "flexroute/scenes/TriangleDistance.h"
#include "flexroute/common/Errors.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{
    using flexroute::scenes::EngineBayOptions;
    using flexroute::scenes::EngineBayScene;
    using flexroute::scenes::SceneDetail;
    using Vec = std::array<double, 3>;

    std::filesystem::path outputFolder(const std::string &name)
    {
        const std::filesystem::path folder =
            std::filesystem::path(FLEXROUTE_BINARY_DIR) / "test-output" / "scene-generator" / name;
        std::filesystem::create_directories(folder);
        return folder;
    }

    std::vector<char> readBytes(const std::filesystem::path &path)
    {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    // ---- an independent minimal binary STL reader -------------------------------------------------

    std::uint32_t littleEndian32(const char *bytes)
    {
        std::uint32_t value = 0;
        for (int i = 3; i >= 0; --i)
            value = (value << 8) | static_cast<unsigned char>(bytes[i]);
        return value;
    }

    float littleEndianFloat(const char *bytes)
    {
        const std::uint32_t bits = littleEndian32(bytes);
        float value = 0.0f;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }

    struct StlFile
    {
        std::string header;
        std::uint32_t count{0};
        std::size_t fileSize{0};
        std::vector<std::array<float, 3>> normals;
        std::vector<std::array<Vec, 3>> triangles;
    };

    StlFile readStl(const std::filesystem::path &path)
    {
        const std::vector<char> bytes = readBytes(path);
        StlFile stl;
        stl.fileSize = bytes.size();
        if (bytes.size() < 84)
            return stl;
        stl.header.assign(bytes.data(), 80);
        stl.count = littleEndian32(bytes.data() + 80);
        if (bytes.size() != 84 + 50 * static_cast<std::size_t>(stl.count))
            return stl;
        for (std::size_t t = 0; t < stl.count; ++t)
        {
            const char *record = bytes.data() + 84 + 50 * t;
            stl.normals.push_back({littleEndianFloat(record), littleEndianFloat(record + 4), littleEndianFloat(record + 8)});
            std::array<Vec, 3> triangle;
            for (int corner = 0; corner < 3; ++corner)
                for (int axis = 0; axis < 3; ++axis)
                    triangle[corner][axis] = littleEndianFloat(record + 12 + 12 * corner + 4 * axis);
            stl.triangles.push_back(triangle);
        }
        return stl;
    }

    // ---- independent geometry: point-triangle distance by projection and edge clamping -----------

    Vec sub(const Vec &a, const Vec &b)
    {
        return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }
    double dot(const Vec &a, const Vec &b)
    {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }
    Vec cross(const Vec &a, const Vec &b)
    {
        return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }
    double norm(const Vec &a)
    {
        return std::sqrt(dot(a, a));
    }

    double pointSegment(const Vec &p, const Vec &a, const Vec &b)
    {
        const Vec ab = sub(b, a);
        const double length2 = dot(ab, ab);
        const double s = length2 > 0.0 ? std::clamp(dot(sub(p, a), ab) / length2, 0.0, 1.0) : 0.0;
        return norm(sub(p, {a[0] + s * ab[0], a[1] + s * ab[1], a[2] + s * ab[2]}));
    }

    /** Distance from p to the triangle: to the plane if the projection falls inside (all three edge
        cross products point along the normal), else to the nearest edge. */
    double pointTriangle(const Vec &p, const std::array<Vec, 3> &t)
    {
        const Vec normal = cross(sub(t[1], t[0]), sub(t[2], t[0]));
        const double area2 = norm(normal);
        if (area2 > 1e-12)
        {
            const double height = dot(sub(p, t[0]), normal) / area2;
            const Vec q = {p[0] - height * normal[0] / area2, p[1] - height * normal[1] / area2,
                           p[2] - height * normal[2] / area2};
            bool inside = true;
            for (int i = 0; i < 3 && inside; ++i)
                inside = dot(cross(sub(t[(i + 1) % 3], t[i]), sub(q, t[i])), normal) >= 0.0;
            if (inside)
                return std::abs(height);
        }
        return std::min({pointSegment(p, t[0], t[1]), pointSegment(p, t[1], t[2]), pointSegment(p, t[2], t[0])});
    }

    Vec toVec(const YAML::Node &node)
    {
        return {node[0].as<double>(), node[1].as<double>(), node[2].as<double>()};
    }

    Vec toVec(const Eigen::Vector3d &v)
    {
        return {v.x(), v.y(), v.z()};
    }

    /** Smallest distance from points sampled every \e step along [a, b] to any triangle, by brute force
        (triangles whose box is farther than \e cap from the segment are skipped; the result is capped). */
    double sampledClearance(const std::vector<std::array<Vec, 3>> &triangles, const Vec &a, const Vec &b, double step,
                            double cap)
    {
        Vec low, high;
        for (int axis = 0; axis < 3; ++axis)
        {
            low[axis] = std::min(a[axis], b[axis]) - cap;
            high[axis] = std::max(a[axis], b[axis]) + cap;
        }
        std::vector<const std::array<Vec, 3> *> near;
        for (const auto &t : triangles)
        {
            bool away = false;
            for (int axis = 0; axis < 3; ++axis)
                away = away || std::max({t[0][axis], t[1][axis], t[2][axis]}) < low[axis] ||
                       std::min({t[0][axis], t[1][axis], t[2][axis]}) > high[axis];
            if (!away)
                near.push_back(&t);
        }
        const int samples = std::max(1, static_cast<int>(std::ceil(norm(sub(b, a)) / step)));
        double best = cap;
        for (int k = 0; k <= samples; ++k)
        {
            const double s = double(k) / samples;
            const Vec p = {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])};
            for (const auto *t : near)
                best = std::min(best, pointTriangle(p, *t));
        }
        return best;
    }

    /** One full-detail scene, generated and written once for all tests that need it. */
    class FullEngineBay : public ::testing::Test
    {
    protected:
        static void SetUpTestSuite()
        {
            options_ = EngineBayOptions{7, SceneDetail::Full};
            scene_ = std::make_unique<EngineBayScene>(flexroute::scenes::generateEngineBay(options_));
            folder_ = outputFolder("full-seed-7");
            flexroute::scenes::writeEngineBay(*scene_, options_, folder_.string());
            stl_ = std::make_unique<StlFile>(readStl(folder_ / flexroute::scenes::engineBayStlName));
            yaml_ = YAML::LoadFile((folder_ / flexroute::scenes::engineBayScenarioName).string());
        }

        static void TearDownTestSuite()
        {
            scene_.reset();
            stl_.reset();
        }

        static EngineBayOptions options_;
        static std::unique_ptr<EngineBayScene> scene_;
        static std::filesystem::path folder_;
        static std::unique_ptr<StlFile> stl_;
        static YAML::Node yaml_;
    };

    EngineBayOptions FullEngineBay::options_;
    std::unique_ptr<EngineBayScene> FullEngineBay::scene_;
    std::filesystem::path FullEngineBay::folder_;
    std::unique_ptr<StlFile> FullEngineBay::stl_;
    YAML::Node FullEngineBay::yaml_;
}  // namespace

// ---- the generated scene ----------------------------------------------------------------------------

TEST(EngineBayGenerator, SameSeedGivesByteIdenticalFiles)
{
    const EngineBayOptions options{3, SceneDetail::Small};
    const std::filesystem::path first = outputFolder("same-seed-a"), second = outputFolder("same-seed-b");
    flexroute::scenes::writeEngineBay(flexroute::scenes::generateEngineBay(options), options, first.string());
    flexroute::scenes::writeEngineBay(flexroute::scenes::generateEngineBay(options), options, second.string());
    const std::vector<char> stlA = readBytes(first / "engine-bay.stl"), stlB = readBytes(second / "engine-bay.stl");
    ASSERT_GT(stlA.size(), 84u);
    EXPECT_TRUE(stlA == stlB);
    EXPECT_TRUE(readBytes(first / "engine-bay.yaml") == readBytes(second / "engine-bay.yaml"));
    EXPECT_FALSE(std::filesystem::exists(first / "engine-bay.stl.tmp"));
}

TEST(EngineBayGenerator, DifferentSeedGivesDifferentStl)
{
    const EngineBayScene a = flexroute::scenes::generateEngineBay({3, SceneDetail::Small});
    const EngineBayScene b = flexroute::scenes::generateEngineBay({4, SceneDetail::Small});
    EXPECT_FALSE(a.mesh.toBinaryStl("x") == b.mesh.toBinaryStl("x"));
    // The ports are part of the fixed layout.
    EXPECT_EQ(a.start.position, b.start.position);
    EXPECT_EQ(a.goal.position, b.goal.position);
}

TEST(EngineBayGenerator, SmallDetailKeepsTheLayoutWithFewTriangles)
{
    const EngineBayScene small = flexroute::scenes::generateEngineBay({11, SceneDetail::Small});
    EXPECT_GT(small.mesh.size(), 20000u);
    EXPECT_LT(small.mesh.size(), 150000u);
    EXPECT_EQ(small.hoseCount, 20);
    const flexroute::scenes::AxisAlignedBox box = small.mesh.bounds();
    EXPECT_TRUE(small.bounds.contains(box.min));
    EXPECT_TRUE(small.bounds.contains(box.max));
    // The bay spans firewall to radiator and rail to rail.
    EXPECT_LT(box.min.x(), 0.0);
    EXPECT_GT(box.max.x(), 900.0);
    EXPECT_LT(box.min.y(), -450.0);
    EXPECT_GT(box.max.y(), 450.0);
}

TEST(EngineBayGenerator, ManySeedsAllPassTheirChecks)
{
    // generateEngineBay throws if a port, the corridor or the bounds check fails.
    for (std::uint64_t seed : {0ull, 1ull, 2ull, 99ull, 12345ull, 18446744073709551615ull})
    {
        const EngineBayScene scene = flexroute::scenes::generateEngineBay({seed, SceneDetail::Small});
        EXPECT_GT(scene.startClearance, scene.hoseRadius + 4.0) << "seed " << seed;
        EXPECT_GT(scene.goalClearance, scene.hoseRadius + 4.0) << "seed " << seed;
        ASSERT_EQ(scene.corridors.size(), 3u) << "seed " << seed;
        for (const auto &corridor : scene.corridors)
        {
            EXPECT_GE(corridor.requiredClearance, scene.hoseRadius + 2.0) << corridor.name;
            EXPECT_GT(corridor.clearance, corridor.requiredClearance) << corridor.name << ", seed " << seed;
        }
        EXPECT_GE(scene.corridors[2].requiredClearance, scene.hoseRadius + 20.0);
        EXPECT_EQ(scene.hoseCount, 20) << "seed " << seed;
    }
}

TEST_F(FullEngineBay, TriangleCountIsAboutOnePointTwoMillion)
{
    EXPECT_GE(scene_->mesh.size(), 1100000u);
    EXPECT_LE(scene_->mesh.size(), 1400000u);
    EXPECT_EQ(scene_->hoseCount, 20);
    EXPECT_GE(scene_->boltCount + scene_->bracketCount, 200);
    EXPECT_LE(scene_->boltCount + scene_->bracketCount, 1000);
}

TEST_F(FullEngineBay, WrittenStlParsesBack)
{
    const StlFile &stl = *stl_;
    ASSERT_EQ(stl.fileSize, 84 + 50 * static_cast<std::size_t>(stl.count));
    ASSERT_EQ(stl.count, scene_->mesh.size());
    ASSERT_EQ(stl.triangles.size(), stl.count);
    EXPECT_NE(stl.header.rfind("solid", 0), 0u) << "a binary STL must not look like ASCII STL";

    const Vec low = toVec(yaml_["bounds"]["min"]), high = toVec(yaml_["bounds"]["max"]);
    std::size_t zeroNormals = 0, badNormals = 0, outside = 0, notFinite = 0, mismatched = 0;
    for (std::size_t t = 0; t < stl.count; ++t)
    {
        const std::array<float, 3> &n = stl.normals[t];
        const double length = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
        const auto &tri = stl.triangles[t];
        const Vec windingNormal = cross(sub(tri[1], tri[0]), sub(tri[2], tri[0]));
        if (length == 0.0)
            ++zeroNormals;
        else if (std::abs(length - 1.0) > 1e-5)
            ++badNormals;
        else if (norm(windingNormal) > 1e-6 &&
                 dot(windingNormal, {n[0], n[1], n[2]}) < 0.999 * norm(windingNormal))
            ++badNormals;  // the normal must follow the counter-clockwise winding
        for (int corner = 0; corner < 3; ++corner)
            for (int axis = 0; axis < 3; ++axis)
            {
                const double value = tri[corner][axis];
                if (!std::isfinite(value))
                    ++notFinite;
                else if (value < low[axis] || value > high[axis])
                    ++outside;
            }
        if (t % 997 == 0)
            for (int corner = 0; corner < 3; ++corner)
                if (toVec(scene_->mesh.vertex(t, corner)) != tri[corner])
                    ++mismatched;
    }
    EXPECT_EQ(badNormals, 0u);
    EXPECT_EQ(notFinite, 0u);
    EXPECT_EQ(outside, 0u);
    EXPECT_EQ(mismatched, 0u);
    EXPECT_LT(zeroNormals, stl.count / 100);
}

TEST_F(FullEngineBay, PortsAndTheirLegsAreClear)
{
    const double radius = yaml_["component"]["radius"].as<double>();
    const double leg = yaml_["component"]["min_straight_length"].as<double>();
    const Vec start = toVec(yaml_["start"]["position"]), startDirection = toVec(yaml_["start"]["direction"]);
    const Vec goal = toVec(yaml_["goal"]["position"]), goalDirection = toVec(yaml_["goal"]["direction"]);
    ASSERT_NEAR(norm(startDirection), 1.0, 1e-12);
    ASSERT_NEAR(norm(goalDirection), 1.0, 1e-12);
    const Vec startLegEnd = {start[0] + leg * startDirection[0], start[1] + leg * startDirection[1],
                             start[2] + leg * startDirection[2]};
    const Vec goalLegStart = {goal[0] - leg * goalDirection[0], goal[1] - leg * goalDirection[1],
                              goal[2] - leg * goalDirection[2]};
    const double startClearance = sampledClearance(stl_->triangles, start, startLegEnd, 0.5, 100.0);
    const double goalClearance = sampledClearance(stl_->triangles, goalLegStart, goal, 0.5, 100.0);
    EXPECT_GT(startClearance, radius + 4.0);
    EXPECT_GT(goalClearance, radius + 4.0);
    // The generator's exact segment distance agrees with the sampled one (sampling can only overestimate,
    // by at most half a step on a straight leg).
    EXPECT_LE(scene_->startClearance, startClearance + 1e-6);
    EXPECT_GE(scene_->startClearance, startClearance - 0.25);
    EXPECT_LE(scene_->goalClearance, goalClearance + 1e-6);
    EXPECT_GE(scene_->goalClearance, goalClearance - 0.25);
    // The ports sit on their parts: something is within a few centimetres, so they are real ports.
    // The goal port's ray passes straight above the start port (the rays of the two ports meet).
    const Vec meet = {start[0], start[1], goal[2]};
    const Vec back = sub(goal, meet);
    EXPECT_NEAR(norm(cross(back, goalDirection)), 0.0, 1e-6);
    EXPECT_GT(dot(back, goalDirection), 0.0);
    EXPECT_LT(sampledClearance(stl_->triangles, start, start, 1.0, 100.0), 30.0);
    EXPECT_LT(sampledClearance(stl_->triangles, goal, goal, 1.0, 100.0), 30.0);
}

/** Turning angle of the polyline at sample i (between the chords to its neighbours). */
static double turnAt(const std::vector<Eigen::Vector3d> &c, std::size_t i)
{
    const Eigen::Vector3d in = (c[i] - c[i - 1]).normalized(), out = (c[i + 1] - c[i]).normalized();
    return std::acos(std::clamp(in.dot(out), -1.0, 1.0));
}

TEST_F(FullEngineBay, FreeCorridorsJoinThePortsWithTheHoseRules)
{
    ASSERT_EQ(scene_->corridors.size(), 3u);
    const double leg = scene_->portLegLength;
    for (std::size_t index = 0; index < scene_->corridors.size(); ++index)
    {
        const auto &corridor = scene_->corridors[index];
        const std::vector<Eigen::Vector3d> &c = corridor.centerLine;
        ASSERT_GE(c.size(), 3u) << corridor.name;
        EXPECT_LT((c.front() - scene_->start.position).norm(), 1e-9) << corridor.name;
        EXPECT_LT((c.back() - scene_->goal.position).norm(), 1e-9) << corridor.name;
        // Leaves along the start direction and arrives along the goal direction.
        EXPECT_GT((c[1] - c[0]).normalized().dot(scene_->start.direction), 1.0 - 1e-9) << corridor.name;
        EXPECT_GT((c.back() - c[c.size() - 2]).normalized().dot(scene_->goal.direction), 1.0 - 1e-9) << corridor.name;
        // C1 with bends no tighter than 60 mm: the discrete curvature (turn / chord) stays below 1/60.
        double length = 0.0, travelled = 0.0, clearance = 100.0;
        for (std::size_t i = 1; i < c.size(); ++i)
        {
            ASSERT_LE((c[i] - c[i - 1]).norm(), 2.0 + 1e-9) << corridor.name;
            length += (c[i] - c[i - 1]).norm();
        }
        for (std::size_t i = 1; i + 1 < c.size(); ++i)
        {
            const double chord = 0.5 * ((c[i] - c[i - 1]).norm() + (c[i + 1] - c[i]).norm());
            EXPECT_LE(turnAt(c, i) / chord, 1.0 / 60.0 * 1.001) << corridor.name << " sample " << i;
        }
        // Its clearance beyond the port legs, by the independent brute force.
        for (std::size_t i = 1; i < c.size(); ++i)
        {
            const double before = travelled;
            travelled += (c[i] - c[i - 1]).norm();
            if (before < leg || travelled > length - leg)
                continue;
            clearance = std::min(clearance, sampledClearance(stl_->triangles, toVec(c[i - 1]), toVec(c[i]), 0.5, 100.0));
        }
        EXPECT_GT(clearance, scene_->hoseRadius + 2.0) << corridor.name;
        EXPECT_GT(clearance, corridor.requiredClearance) << corridor.name;
        EXPECT_GE(clearance, corridor.clearance - 1e-6) << corridor.name;
        EXPECT_LE(clearance, corridor.clearance + 0.25) << corridor.name;
        if (index < 2)  // tight by design: the coolant pipe passes within a few millimetres of the hose
            EXPECT_LT(clearance, scene_->hoseRadius + 8.0) << corridor.name;
        else  // the roomy corridor keeps 20 mm beyond the hose radius
            EXPECT_GT(clearance, scene_->hoseRadius + 20.0) << corridor.name;
    }
    // The corridors are different routes: each pair is more than 40 mm apart somewhere.
    for (std::size_t i = 0; i < scene_->corridors.size(); ++i)
        for (std::size_t j = i + 1; j < scene_->corridors.size(); ++j)
        {
            double apart = 0.0;
            for (const Eigen::Vector3d &p : scene_->corridors[i].centerLine)
            {
                double nearest = 1e9;
                for (const Eigen::Vector3d &q : scene_->corridors[j].centerLine)
                    nearest = std::min(nearest, (p - q).norm());
                apart = std::max(apart, nearest);
            }
            EXPECT_GT(apart, 40.0) << scene_->corridors[i].name << " / " << scene_->corridors[j].name;
        }
}

TEST_F(FullEngineBay, ScenarioYamlHasTheRequiredKeys)
{
    const YAML::Node &root = yaml_;
    const std::set<std::string> allowed{"format", "name",  "description", "bounds",     "obstacles", "component",
                                        "start",  "goal", "routing",     "refinement", "extensions"};
    for (const auto &entry : root)
        EXPECT_EQ(allowed.count(entry.first.as<std::string>()), 1u) << "unknown key " << entry.first.as<std::string>();
    EXPECT_EQ(root["format"].as<std::string>(), "flexroute-scenario/1");
    EXPECT_EQ(root["name"].as<std::string>(), "engine-bay");
    EXPECT_EQ(root["extensions"]["units"].as<std::string>(), "mm");

    ASSERT_TRUE(root["obstacles"].IsSequence());
    ASSERT_EQ(root["obstacles"].size(), 1u);
    const std::string file = root["obstacles"][0]["mesh"]["file"].as<std::string>();
    EXPECT_TRUE(std::filesystem::path(file).is_relative());
    EXPECT_TRUE(std::filesystem::exists(folder_ / file));

    const YAML::Node component = root["component"];
    EXPECT_EQ(component["radius"].as<double>(), 8.0);
    EXPECT_EQ(component["min_bend_radius"].as<double>(), 60.0);
    EXPECT_EQ(component["min_straight_length"].as<double>(), 30.0);
    // Aluminium tube, outer diameter 16 mm, wall 1.2 mm: EI = E * pi/64 (D^4 - d^4), mass = rho * area.
    const double outer = 0.016, inner = 0.0136;
    const double secondMoment = 3.14159265358979 / 64.0 * (std::pow(outer, 4) - std::pow(inner, 4));
    const double area = 3.14159265358979 / 4.0 * (outer * outer - inner * inner);
    EXPECT_NEAR(component["material"]["bending_stiffness"].as<double>(), 70e9 * secondMoment, 1e-3 * 70e9 * secondMoment);
    EXPECT_NEAR(component["material"]["mass_per_length"].as<double>(), 2700.0 * area, 1e-3 * 2700.0 * area);
    EXPECT_GT(component["material"]["torsional_stiffness"].as<double>(), 0.0);

    const Vec low = toVec(root["bounds"]["min"]), high = toVec(root["bounds"]["max"]);
    for (const char *port : {"start", "goal"})
    {
        const Vec position = toVec(root[port]["position"]);
        for (int axis = 0; axis < 3; ++axis)
        {
            EXPECT_GT(position[axis], low[axis]) << port;
            EXPECT_LT(position[axis], high[axis]) << port;
        }
        EXPECT_NEAR(norm(toVec(root[port]["direction"])), 1.0, 1e-12) << port;
    }
    EXPECT_EQ(root["routing"]["grid_spacing"].as<double>(), 20.0);
    EXPECT_EQ(root["routing"]["direction_resolution"].as<int>(), 2);
    EXPECT_EQ(root["routing"]["strategy"].as<std::string>(), "astar-sweep");
}

TEST(EngineBayGenerator, WritingIntoAFileInsteadOfAFolderFailsWithoutPartialFiles)
{
    const std::filesystem::path folder = outputFolder("not-a-folder");
    const std::filesystem::path blocker = folder / "blocker";
    std::ofstream(blocker) << "x";
    const EngineBayOptions options{1, SceneDetail::Small};
    const EngineBayScene scene = flexroute::scenes::generateEngineBay(options);
    EXPECT_THROW(flexroute::scenes::writeEngineBay(scene, options, blocker.string()), flexroute::scenes::SceneError);
    EXPECT_FALSE(std::filesystem::exists(blocker / "engine-bay.stl"));
}

// ---- helpers --------------------------------------------------------------------------------------------

TEST(SeededRandom, FollowsTheStandardMersenneTwisterSequence)
{
    // [rand.predef]: the 10000th output of a default-constructed std::mt19937_64 is 9981545732273789042.
    flexroute::scenes::SeededRandom random(5489u);
    double value = 0.0;
    for (int i = 0; i < 10000; ++i)
        value = random.uniform01();
    EXPECT_EQ(value, static_cast<double>(9981545732273789042ull >> 11) / 9007199254740992.0);
    for (int i = 0; i < 10000; ++i)
    {
        const double u = random.uniform(-2.0, 3.0);
        EXPECT_GE(u, -2.0);
        EXPECT_LT(u, 3.0);
        EXPECT_LT(random.below(7), 7u);
    }
}

TEST(CatmullRomSpline, PassesThroughItsControlPointsAndRejectsDuplicates)
{
    const std::vector<Eigen::Vector3d> points{{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {0, 100, 50}};
    const std::vector<Eigen::Vector3d> samples = flexroute::scenes::CatmullRomSpline(points).sample(5.0);
    for (const Eigen::Vector3d &point : points)
    {
        double nearest = 1e9;
        for (const Eigen::Vector3d &sample : samples)
            nearest = std::min(nearest, (sample - point).norm());
        EXPECT_LT(nearest, 1e-9);
    }
    for (std::size_t i = 1; i < samples.size(); ++i)
        EXPECT_LT((samples[i] - samples[i - 1]).norm(), 12.0);  // smooth: no jumps
    EXPECT_THROW(flexroute::scenes::CatmullRomSpline({{1, 2, 3}, {1, 2, 3}}), flexroute::InvalidArgument);
    EXPECT_THROW(flexroute::scenes::CatmullRomSpline(points).sample(0.0), flexroute::InvalidArgument);
}

TEST(MeshBuilder, CylinderAndTubeVerticesLieOnTheirSurfaces)
{
    flexroute::scenes::TriangleSoup soup;
    flexroute::scenes::MeshBuilder builder(soup);
    builder.cylinder({1, 2, 3}, {0, 0, 2}, 5.0, 10.0, 12);
    EXPECT_EQ(soup.size(), 4u * 12u);  // bottom fan, side quads, top fan
    for (std::size_t t = 0; t < soup.size(); ++t)
        for (int corner = 0; corner < 3; ++corner)
        {
            const Eigen::Vector3d v = soup.vertex(t, corner) - Eigen::Vector3d(1, 2, 3);
            const double radial = std::hypot(v.x(), v.y());
            EXPECT_TRUE(std::abs(radial - 5.0) < 1e-5 || radial < 1e-5);
            EXPECT_TRUE(std::abs(v.z()) < 1e-5 || std::abs(v.z() - 10.0) < 1e-5);
        }

    flexroute::scenes::TriangleSoup tubeSoup;
    flexroute::scenes::MeshBuilder tubeBuilder(tubeSoup);
    std::vector<Eigen::Vector3d> arc;
    for (int k = 0; k <= 90; ++k)
        arc.emplace_back(100.0 * std::cos(k * 3.14159265358979 / 180.0), 100.0 * std::sin(k * 3.14159265358979 / 180.0), 0.0);
    tubeBuilder.tube(arc, 7.0, 16, false);
    EXPECT_EQ(tubeSoup.size(), 90u * 16u * 2u);
    for (std::size_t t = 0; t < tubeSoup.size(); ++t)
        for (int corner = 0; corner < 3; ++corner)
        {
            // Distance to the arc's circle of radius 100 in the plane z = 0.
            const Eigen::Vector3d v = tubeSoup.vertex(t, corner);
            EXPECT_NEAR(std::hypot(std::hypot(v.x(), v.y()) - 100.0, v.z()), 7.0, 1e-3);
        }
    EXPECT_THROW(tubeBuilder.tube({{0, 0, 0}}, 1.0, 8, false), flexroute::InvalidArgument);
    EXPECT_THROW(tubeBuilder.tube(arc, -1.0, 8, false), flexroute::InvalidArgument);
}

TEST(TriangleDistance, SegmentDistanceMatchesDenseSampling)
{
    std::mt19937_64 engine(42);
    auto coordinate = [&] { return static_cast<double>(engine() >> 11) / 9007199254740992.0 * 20.0 - 10.0; };
    for (int trial = 0; trial < 2000; ++trial)
    {
        std::array<Vec, 3> triangle;
        for (auto &corner : triangle)
            corner = {coordinate(), coordinate(), coordinate()};
        const Vec p = {coordinate(), coordinate(), coordinate()}, q = {coordinate(), coordinate(), coordinate()};
        const auto e = [](const Vec &v) { return Eigen::Vector3d(v[0], v[1], v[2]); };
        const double exact =
            flexroute::scenes::segmentTriangleDistance(e(p), e(q), e(triangle[0]), e(triangle[1]), e(triangle[2]));
        double sampled = 1e9;
        const int samples = 400;
        for (int k = 0; k <= samples; ++k)
        {
            const double s = double(k) / samples;
            sampled = std::min(sampled, pointTriangle({p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]),
                                                       p[2] + s * (q[2] - p[2])},
                                                      triangle));
        }
        // Sampling overestimates by at most half a sample spacing.
        const double spacing = norm(sub(q, p)) / samples;
        EXPECT_LE(exact, sampled + 1e-9) << "trial " << trial;
        EXPECT_GE(exact, sampled - 0.5 * spacing - 1e-9) << "trial " << trial;
        const double pointDistance =
            (flexroute::scenes::closestPointOnTriangle(e(p), e(triangle[0]), e(triangle[1]), e(triangle[2])) - e(p))
                .norm();
        EXPECT_NEAR(pointDistance, pointTriangle(p, triangle), 1e-9) << "trial " << trial;
    }
}
