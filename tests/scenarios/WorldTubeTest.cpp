// The swept-tube test against an independent reference: the exact minimum centre-line distance to
// all obstacles, found by Lipschitz branch and bound on textbook distance formulas (meshes by
// brute force). At least 100,000 random lines and arcs near every obstacle type (10,000 in the
// sanitized build), with tube radii chosen around each piece's true clearance so that the
// tolerance band is exercised.

#include <cstdio>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "flexroute/scenarios/World.h"

#include "WorldTestGeometry.h"

using namespace flexroute;
using Eigen::Vector3d;

namespace
{
    struct Scene
    {
        Scenario scenario;
        worldtest::ReferenceWorld reference;
        std::vector<Eigen::AlignedBox3d> regions;  // where to start pieces near each obstacle
        std::string meshFile;
    };

    Scene makeScene()
    {
        Scene scene;
        Scenario &s = scene.scenario;
        s.name = "tube-test";
        s.component.radius = 3.0;
        s.component.minBendRadius = 10.0;
        s.routing.gridSpacing = 8.0;
        s.bounds = Bounds{{-200, -200, -200}, {200, 200, 200}};
        s.start = Pose{{-190, -190, -190}, {1, 0, 0}};
        s.goal = Pose{{190, 190, 190}, {1, 0, 0}};
        BoxSpec box;
        box.center = {-60, 0, 0};
        box.size = {30, 20, 40};
        box.rotation = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        s.obstacles.push_back({box, "obstacles[0].box"});
        s.obstacles.push_back({SphereSpec{{0, -60, 0}, 15.0}, "obstacles[1].sphere"});
        s.obstacles.push_back({CylinderSpec{{60, 0, 0}, Vector3d(0.3, 1, 0.2).normalized(), 10.0, 40.0}, "obstacles[2].cylinder"});
        s.obstacles.push_back({TorusSpec{{0, 60, 0}, Vector3d(1, 0, 1).normalized(), 20.0, 6.0}, "obstacles[3].torus"});
        const std::vector<Vector3d> local = worldtest::torusTriangles(18.0, 7.0, 12, 6);
        const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.5, Vector3d::UnitY()).toRotationMatrix();
        const Vector3d translation(0, 0, 70);
        scene.meshFile = (std::filesystem::temp_directory_path() / ("flexroute_tube_" + std::to_string(::getpid()) + ".stl")).string();
        worldtest::writeBinaryStl(scene.meshFile, local);
        MeshSpec mesh;
        mesh.file = scene.meshFile;
        mesh.rotation = rotation;
        mesh.translation = translation;
        s.obstacles.push_back({mesh, "obstacles[4].mesh"});

        scene.reference.obstacles = s.obstacles;
        scene.reference.meshTriangles.resize(s.obstacles.size());
        scene.reference.meshBoxes.resize(s.obstacles.size());
        for (const Vector3d &c : worldtest::readBinaryStlCorners(scene.meshFile))
        {
            const Vector3d w = rotation * c + translation;
            scene.reference.meshTriangles[4].push_back(w);
            scene.reference.meshBoxes[4].extend(w);
        }
        auto around = [](const Vector3d &c, double half) {
            return Eigen::AlignedBox3d(c - Vector3d::Constant(half), c + Vector3d::Constant(half));
        };
        scene.regions = {around({-60, 0, 0}, 35), around({0, -60, 0}, 25), around({60, 0, 0}, 35), around({0, 60, 0}, 35),
                         around({0, 0, 70}, 35)};
        return scene;
    }

    /** The minimum of d along the piece, bracketed: true min in [lower, upper]; upper is attained. */
    struct Bracket
    {
        double lower, upper;
    };

    Bracket referenceMinimum(const worldtest::ReferenceWorld &world, const CurvePiece &piece, double tolerance)
    {
        auto f = [&](double s) { return world.distance(worldtest::piecePoint(piece, s)); };
        struct Iv
        {
            double a, b, fa, fb;
        };
        std::vector<Iv> stack{{0.0, piece.length, f(0.0), f(piece.length)}};
        double upper = std::min(stack[0].fa, stack[0].fb);
        double lower = std::numeric_limits<double>::infinity();
        while (!stack.empty())
        {
            const Iv iv = stack.back();
            stack.pop_back();
            const double lb = 0.5 * (iv.fa + iv.fb - (iv.b - iv.a));
            if (lb >= upper - tolerance)
            {
                lower = std::min(lower, lb);
                continue;
            }
            const double m = 0.5 * (iv.a + iv.b), fm = f(m);
            upper = std::min(upper, fm);
            stack.push_back({m, iv.b, fm, iv.fb});
            stack.push_back({iv.a, m, iv.fa, fm});
        }
        return {std::min(lower, upper), upper};
    }

    Vector3d randomUnit(std::mt19937 &rng)
    {
        std::normal_distribution<double> n(0.0, 1.0);
        Vector3d v(n(rng), n(rng), n(rng));
        return v.normalized();
    }
}  // namespace

namespace
{
    void checkTubeCases(MeshBvhType narrowPhase, int cases, unsigned seed)
    {
        const Scene scene = makeScene();
        WorldOptions options;
        options.threads = 2;
        options.meshBvh = narrowPhase;
        const auto world = World::build(scene.scenario, options);
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        int colliding = 0, free = 0, nearThreshold = 0, falseCollisions = 0;
        for (int c = 0; c < cases; ++c)
        {
            const Eigen::AlignedBox3d &region = scene.regions[c % scene.regions.size()];
            const Vector3d start = region.min() + region.sizes().cwiseProduct(Vector3d(unit(rng), unit(rng), unit(rng)));
            const Vector3d tangent = randomUnit(rng);
            CurvePiece piece;
            if (c % 2 == 0)
                piece = worldtest::makeLinePiece(start, tangent, 1.0 + 40.0 * unit(rng));
            else
            {
                const Vector3d towards = randomUnit(rng).cross(tangent).normalized();
                piece = worldtest::makeArcPiece(start, tangent, towards, 4.0 + 26.0 * unit(rng), 0.05 + 3.0 * unit(rng));
            }
            const Bracket truth = referenceMinimum(scene.reference, piece, 1e-3);
            // Half the cases get a radius within 2 % of the true clearance (the hard ones), the rest a random one.
            double radius = 0.5 + 8.0 * unit(rng);
            if (c % 4 < 2 && truth.upper > 0.5)
                radius = truth.upper * (0.98 + 0.04 * unit(rng));
            const bool reportedFree = world->isPieceFree(piece, radius);
            if (reportedFree)
            {
                ++free;
                // The attained minimum below the radius proves a collision.
                ASSERT_GE(truth.upper, radius) << "false free: case " << c << ", radius " << radius;
            }
            else
            {
                ++colliding;
                ASSERT_LT(truth.lower, radius * (1.0 + World::kTubeTolerance))
                    << "collision beyond the tolerance: case " << c << ", radius " << radius << ", true min >= " << truth.lower;
                if (truth.lower >= radius)
                    ++falseCollisions;
            }
            if (std::abs(truth.upper - radius) < 0.01 * radius)
                ++nearThreshold;
    }
    EXPECT_GT(free, cases / 5);
    EXPECT_GT(colliding, cases / 5);
    EXPECT_GT(nearThreshold, cases / 10);
    // The tolerance is used only in a small fraction of the near-threshold cases.
    EXPECT_LT(falseCollisions, nearThreshold / 2);
    std::remove(scene.meshFile.c_str());
    }
}  // namespace

// The sanitized build (FLEXROUTE_SANITIZED, about 5x slower) checks the same assertions on a tenth
// of the random cases.
#ifdef FLEXROUTE_SANITIZED
constexpr int kSampleDivisor = 10;
#else
constexpr int kSampleDivisor = 1;
#endif

TEST(WorldTube, NoFalseFreeAndFalseCollisionsOnlyWithinTolerance)
{
    checkTubeCases(MeshBvhType::Exact, 100000 / kSampleDivisor, 12345);
}

TEST(WorldTube, FclNarrowPhasesAreConservativeToo)
{
    checkTubeCases(MeshBvhType::FclAabb, 10000 / kSampleDivisor, 777);
    checkTubeCases(MeshBvhType::FclObbrss, 10000 / kSampleDivisor, 778);
}

TEST(WorldTube, DistanceAlongPiecesMatchesReference)
{
    const Scene scene = makeScene();
    const auto world = World::build(scene.scenario);
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int c = 0; c < 400; ++c)
    {
        const Eigen::AlignedBox3d &region = scene.regions[c % scene.regions.size()];
        const Vector3d start = region.min() + region.sizes().cwiseProduct(Vector3d(unit(rng), unit(rng), unit(rng)));
        const Vector3d tangent = randomUnit(rng);
        const CurvePiece piece = c % 2 == 0 ? worldtest::makeLinePiece(start, tangent, 30.0 * unit(rng) + 1.0)
                                            : worldtest::makeArcPiece(start, tangent, randomUnit(rng).cross(tangent).normalized(),
                                                                    20.0, 1.0 + unit(rng));
        const Bracket truth = referenceMinimum(scene.reference, piece, 1e-5);
        const double d = world->pieceDistance(piece);
        // The returned value is attained and within the tolerance above the true minimum.
        EXPECT_GE(d, truth.lower - 1e-9);
        EXPECT_LE(d, truth.upper + World::kDistanceTolerance + 1e-9);
    }
    std::remove(scene.meshFile.c_str());
}
