#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/geometry/Steering.h"

using flexroute::ConstructionSegment;
using flexroute::InvalidArgument;
using flexroute::kPi;
using flexroute::ManufacturingRules;
using flexroute::Pose;
using flexroute::Route;
using flexroute::SteeredPath;
using flexroute::Steering;

namespace
{
    // The sanitized build (FLEXROUTE_SANITIZED, about 5x slower) checks the same assertions on a
    // fifth of the random pairs in the two heaviest tests (the thresholds scale with the count).
#ifdef FLEXROUTE_SANITIZED
    constexpr int kSampleDivisor = 5;
#else
    constexpr int kSampleDivisor = 1;
#endif

    Eigen::Vector3d randomUnit(std::mt19937_64 &rng)
    {
        std::normal_distribution<double> normal(0.0, 1.0);
        Eigen::Vector3d v;
        do
            v = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
        while (v.norm() < 1e-3);
        return v.normalized();
    }

    Eigen::Vector3d randomPoint(std::mt19937_64 &rng, double halfSide)
    {
        std::uniform_real_distribution<double> u(-halfSide, halfSide);
        return {u(rng), u(rng), u(rng)};
    }

    /** Asserts every property a steered path must have; returns a description of the first failure. */
    ::testing::AssertionResult isValidSteeredPath(const SteeredPath &path, const Pose &a, const Pose &b,
                                                   const ManufacturingRules &rules)
    {
        if (!path.connected())
            return ::testing::AssertionFailure() << "not connected";
        if (path.kind == SteeredPath::Kind::Identity)
            return (a.position - b.position).norm() <= 1e-9 ? ::testing::AssertionSuccess()
                                                             : ::testing::AssertionFailure() << "false identity";
        Route route = path.toRoute();  // throws if a joint is not C1 to 1e-9
        const double tol = 1e-9;
        if ((route.segments().front().start() - a.position).norm() > tol)
            return ::testing::AssertionFailure() << "start misses by " << (route.segments().front().start() - a.position).norm();
        if ((route.segments().back().end() - b.position).norm() > tol)
            return ::testing::AssertionFailure() << "end misses by " << (route.segments().back().end() - b.position).norm();
        if ((route.evaluate(0.0).tangent - a.direction).norm() > tol)
            return ::testing::AssertionFailure() << "start tangent";
        if ((route.evaluate(route.length()).tangent - b.direction).norm() > tol)
            return ::testing::AssertionFailure() << "end tangent";
        if ((route.evaluate(route.length()).position - b.position).norm() > tol)
            return ::testing::AssertionFailure() << "evaluated end misses";
        // C1 at every joint, checked by evaluating both sides of it.
        for (std::size_t i = 1; i < route.segmentCount(); ++i)
        {
            const ConstructionSegment &prev = route.segments()[i - 1];
            const ConstructionSegment &next = route.segments()[i];
            const auto endPrev = prev.evaluate(prev.length());
            const auto startNext = next.evaluate(0.0);
            if ((endPrev.position - startNext.position).norm() > tol || (endPrev.tangent - startNext.tangent).norm() > tol)
                return ::testing::AssertionFailure() << "joint " << i << " not C1";
        }
        for (const ConstructionSegment &segment : route.segments())
            if (segment.isBend() && !rules.isAllowedRadius(segment.radius()))
                return ::testing::AssertionFailure() << "radius " << segment.radius() << " not allowed";
        const auto violations = route.checkManufacturing(rules);
        if (!violations.empty())
            return ::testing::AssertionFailure() << violations.front().message();
        if (path.length != route.length())
            return ::testing::AssertionFailure() << "distance " << path.length << " != route length " << route.length();
        // Independent length check: the chord sum of fine samples (within the arc sag).
        const auto samples = route.sample(0.5);
        double chords = 0.0;
        for (std::size_t i = 1; i < samples.size(); ++i)
            chords += (samples[i].position - samples[i - 1].position).norm();
        if (!(chords <= route.length() + 1e-9 && chords >= route.length() * (1.0 - 1e-4) - 1e-9))
            return ::testing::AssertionFailure() << "chord sum " << chords << " vs length " << route.length();
        return ::testing::AssertionSuccess();
    }

    /** Independent two-bend length for corner distances t1, t2 (corners on the two tangent lines), or +inf. */
    double referenceTwoBendLength(const Pose &a, const Pose &b, double r1, double r2, double lMin, double t1, double t2)
    {
        const Eigen::Vector3d c1 = a.position + t1 * a.direction;
        const Eigen::Vector3d c2 = b.position - t2 * b.direction;
        const double d = (c2 - c1).norm();
        if (d < 1e-9)
            return INFINITY;
        const Eigen::Vector3d m = (c2 - c1) / d;
        const double th1 = std::acos(std::clamp(a.direction.dot(m), -1.0, 1.0));
        const double th2 = std::acos(std::clamp(m.dot(b.direction), -1.0, 1.0));
        if (th1 < 1e-8 || th2 < 1e-8 || th1 > kPi - 0.01 || th2 > kPi - 0.01)  // the documented angle cap
            return INFINITY;
        const double T1 = r1 * std::tan(th1 / 2), T2 = r2 * std::tan(th2 / 2);
        if (t1 < T1 + lMin / 2 || t2 < T2 + lMin / 2 || d < T1 + T2 + lMin)
            return INFINITY;
        return (t1 - T1) + r1 * th1 + (d - T1 - T2) + r2 * th2 + (t2 - T2);
    }

    /** Brute-force minimum over a grid of (t1, t2) and the allowed radii, refined once around the best cell. */
    double bruteForceTwoBend(const Pose &a, const Pose &b, const ManufacturingRules &rules)
    {
        const double lMin = rules.minStraightLength();
        const double range = 3.0 * ((b.position - a.position).norm() + 4.0 * rules.bendRadii().back() + 2.0 * lMin);
        double best = INFINITY;
        for (double r1 : rules.bendRadii())
            for (double r2 : rules.bendRadii())
            {
                const int n = 160;
                const double step = range / n;
                double bestHere = INFINITY, bt1 = 0, bt2 = 0;
                for (int i = 0; i <= n; ++i)
                    for (int j = 0; j <= n; ++j)
                    {
                        const double len = referenceTwoBendLength(a, b, r1, r2, lMin, i * step, j * step);
                        if (len < bestHere)
                        {
                            bestHere = len;
                            bt1 = i * step;
                            bt2 = j * step;
                        }
                    }
                if (std::isfinite(bestHere))
                {
                    const int m = 60;
                    const double fine = 4.0 * step / m;
                    for (int i = 0; i <= m; ++i)
                        for (int j = 0; j <= m; ++j)
                        {
                            const double t1 = bt1 - 2 * step + i * fine, t2 = bt2 - 2 * step + j * fine;
                            if (t1 >= 0 && t2 >= 0)
                                bestHere = std::min(bestHere, referenceTwoBendLength(a, b, r1, r2, lMin, t1, t2));
                        }
                }
                best = std::min(best, bestHere);
            }
        return best;
    }
}  // namespace

TEST(Steering, IdentityForEqualPoses)
{
    Steering steering(ManufacturingRules(10.0, 5.0));
    const Pose a = Pose::make({1, 2, 3}, {0, 0, 1});
    const SteeredPath path = steering.steer(a, a);
    EXPECT_EQ(path.kind, SteeredPath::Kind::Identity);
    EXPECT_EQ(path.length, 0.0);
    EXPECT_TRUE(path.toRoute().empty());
}

TEST(Steering, StraightWhenAligned)
{
    const ManufacturingRules rules(10.0, 5.0);
    Steering steering(rules);
    const Pose a = Pose::make({1, 2, 3}, {1, 1, 0});
    const Pose b = Pose::make(Eigen::Vector3d(1, 2, 3) + 0.7 * Eigen::Vector3d(1, 1, 0).normalized(), {1, 1, 0});
    const SteeredPath path = steering.steer(a, b);
    ASSERT_EQ(path.kind, SteeredPath::Kind::Straight);
    EXPECT_NEAR(path.length, 0.7, 1e-12);  // shorter than l_min/2 is fine for a bend-free path
    EXPECT_TRUE(isValidSteeredPath(path, a, b, rules));
}

TEST(Steering, SingleBendRightAngleUsesLongestFittingRadius)
{
    // Corner at (100, 0, 0); legs 100 and 60: radius 40 fits (T = 40, needs 40 + 5), 80 does not (needs 85).
    const ManufacturingRules rules(20.0, 10.0, {20.0, 40.0, 80.0});
    Steering steering(rules);
    const Pose a = Pose::make({0, 0, 0}, {1, 0, 0});
    const Pose b = Pose::make({100, 60, 0}, {0, 1, 0});
    const SteeredPath path = steering.steer(a, b);
    ASSERT_EQ(path.kind, SteeredPath::Kind::OneBend);
    ASSERT_EQ(path.count, 1);
    EXPECT_DOUBLE_EQ(path.segments[0].radius(), 40.0);
    EXPECT_NEAR(path.segments[0].tangentLength(), 40.0, 1e-12);
    EXPECT_NEAR(path.length, 100.0 + 60.0 - 2 * 40.0 + 40.0 * kPi / 2, 1e-9);
    EXPECT_NEAR((path.segments[0].corner() - Eigen::Vector3d(100, 0, 0)).norm(), 0.0, 1e-9);
    EXPECT_TRUE(isValidSteeredPath(path, a, b, rules));
}

TEST(Steering, PlanarSBendIsSymmetricTwoBend)
{
    // Parallel directions, lateral offset: the symmetric S-bend; its midpoint lies at the centre by symmetry.
    const ManufacturingRules rules(30.0, 10.0);
    Steering steering(rules);
    const Pose a = Pose::make({0, 0, 0}, {1, 0, 0});
    const Pose b = Pose::make({300, 80, 0}, {1, 0, 0});
    const SteeredPath path = steering.steer(a, b);
    ASSERT_EQ(path.kind, SteeredPath::Kind::TwoBend);
    EXPECT_TRUE(isValidSteeredPath(path, a, b, rules));
    const Route route = path.toRoute();
    const auto mid = route.evaluate(route.length() / 2);
    EXPECT_NEAR((mid.position - Eigen::Vector3d(150, 40, 0)).norm(), 0.0, 1e-6);
    // Both turning angles are equal and the planar path stays in z = 0.
    EXPECT_NEAR(path.segments[0].turningAngle(), path.segments[2].turningAngle(), 1e-9);
    for (const auto &sample : route.sample(5.0))
        EXPECT_NEAR(sample.position.z(), 0.0, 1e-9);
    // Closed form: symmetric legs t = l_min/2 + r·tan(θ/2) with tan θ = 80 / (300 - 2t); solve by bisection.
    const double r = 30.0, h = 5.0;
    double lo = 0.0, hi = 0.5;  // θ
    for (int i = 0; i < 200; ++i)
    {
        const double theta = 0.5 * (lo + hi);
        const double t = h + r * std::tan(theta / 2);
        (std::atan2(80.0, 300.0 - 2 * t) > theta ? lo : hi) = theta;
    }
    const double theta = 0.5 * (lo + hi);
    const double t = h + r * std::tan(theta / 2), T = r * std::tan(theta / 2);
    const double d = std::hypot(80.0, 300.0 - 2 * t);
    EXPECT_NEAR(path.length, 2 * (t - T) + 2 * r * theta + (d - 2 * T), 1e-9);
    EXPECT_NEAR(path.segments[0].turningAngle(), theta, 1e-9);
    EXPECT_NEAR(path.segments[0].legIn(), h, 1e-9);
    EXPECT_LE(path.length, bruteForceTwoBend(a, b, rules) + 1e-9);
}

TEST(Steering, GoalBehindStartGrowsLegs)
{
    const ManufacturingRules rules(20.0, 10.0);
    Steering steering(rules);
    const Pose a = Pose::make({0, 0, 0}, {1, 0, 0});
    const Pose b = Pose::make({-100, 150, 0}, {1, 0, 0});
    const SteeredPath path = steering.steer(a, b);
    ASSERT_TRUE(path.connected());
    EXPECT_TRUE(isValidSteeredPath(path, a, b, rules));
    EXPECT_LE(path.length, bruteForceTwoBend(a, b, rules) + 1e-6);
}

TEST(Steering, AntiparallelCollinearIsNotConnected)
{
    Steering steering(ManufacturingRules(20.0, 10.0));
    const Pose a = Pose::make({0, 0, 0}, {1, 0, 0});
    const Pose b = Pose::make({100, 0, 0}, {-1, 0, 0});
    const SteeredPath path = steering.steer(a, b);
    EXPECT_EQ(path.kind, SteeredPath::Kind::None);
    EXPECT_TRUE(std::isinf(path.length));
    EXPECT_TRUE(std::isinf(steering.distance(a, b)));
}

TEST(Steering, RandomPairsAreValidAndMostlyConnected)
{
    const ManufacturingRules rules(40.0, 10.0, {40.0, 60.0});
    Steering steering(rules);
    std::mt19937_64 rng(20260512);
    const int pairs = 10000 / kSampleDivisor;
    int connected = 0;
    for (int i = 0; i < pairs; ++i)
    {
        const Pose a = Pose::make(randomPoint(rng, 250.0), randomUnit(rng));
        const Pose b = Pose::make(randomPoint(rng, 250.0), randomUnit(rng));
        const SteeredPath path = steering.steer(a, b);
        if (!path.connected())
            continue;
        ++connected;
        ASSERT_TRUE(isValidSteeredPath(path, a, b, rules)) << "pair " << i;
        ASSERT_DOUBLE_EQ(path.length, steering.distance(a, b));
    }
    const double fraction = static_cast<double>(connected) / pairs;
    std::printf("[ info ] random pairs connected: %d / %d (%.4f)\n", connected, pairs, fraction);
    EXPECT_GE(fraction, 0.98);
}

TEST(Steering, CoplanarMeetingPairsGiveOneBend)
{
    const ManufacturingRules rules(20.0, 10.0, {20.0, 35.0});
    Steering steering(rules);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> legs(60.0, 400.0);
    int oneBend = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const Eigen::Vector3d corner = randomPoint(rng, 300.0);
        const Eigen::Vector3d da = randomUnit(rng), db = randomUnit(rng);
        const double theta = std::acos(da.dot(db));
        if (theta > 2.5 || theta < 0.05)
            continue;
        const Pose a = Pose::make(corner - legs(rng) * da, da);
        const Pose b = Pose::make(corner + legs(rng) * db, db);
        const SteeredPath path = steering.steer(a, b);
        ASSERT_TRUE(isValidSteeredPath(path, a, b, rules)) << i;
        const double tangentMax = 35.0 * std::tan(theta / 2) + 5.0;
        if ((a.position - corner).norm() >= tangentMax + 1e-6 && (b.position - corner).norm() >= tangentMax + 1e-6)
        {
            ASSERT_EQ(path.kind, SteeredPath::Kind::OneBend) << i;
            EXPECT_DOUBLE_EQ(path.segments[0].radius(), 35.0);  // the larger radius cuts more
            ++oneBend;
        }
    }
    EXPECT_GT(oneBend, 1000);
}

TEST(Steering, TwoBendMatchesBruteForce)
{
    // The independent reference for "shortest": a brute-force grid over the corner distances (t1, t2) and
    // the radii. Known limitation: the search is local, so a rare pair ends a little above the grid
    // optimum. Asserted: >= 98 % of the pairs no longer than the grid (1e-6 relative), every pair within
    // 0.5 % of it; pairs the steering cannot connect have no feasible grid point either.
    const ManufacturingRules rules(30.0, 10.0, {30.0, 50.0});
    Steering steering(rules);
    std::mt19937_64 rng(99);
    int compared = 0, matching = 0;
    double worstRatio = 0.0;
    const int pairs = 300 / kSampleDivisor;
    for (int i = 0; i < pairs; ++i)
    {
        const Pose a = Pose::make(randomPoint(rng, 200.0), randomUnit(rng));
        const Pose b = Pose::make(randomPoint(rng, 200.0), randomUnit(rng));
        const SteeredPath path = steering.steer(a, b);
        const double reference = bruteForceTwoBend(a, b, rules);
        if (!path.connected())
        {
            EXPECT_TRUE(std::isinf(reference)) << "pair " << i << ": brute force found " << reference;
            continue;
        }
        if (path.kind != SteeredPath::Kind::TwoBend)
            continue;
        ++compared;
        matching += path.length <= reference * (1 + 1e-6) ? 1 : 0;
        worstRatio = std::max(worstRatio, path.length / reference);
        EXPECT_LE(path.length, reference * (1 + 5e-3)) << "pair " << i;
    }
    std::printf("[ info ] general two-bend pairs no longer than brute force: %d / %d, worst ratio %.5f\n", matching,
                compared, worstRatio);
    EXPECT_GT(compared, 250 / kSampleDivisor);
    EXPECT_GE(matching, 0.98 * compared);
}

TEST(Steering, PlanarUTurnMatchesClosedForm)
{
    // Antiparallel with a 100 mm offset: corners 25 ahead (T = r = 20 for 90°, plus l_min/2 = 5), m = +y.
    const ManufacturingRules rules(20.0, 10.0);
    Steering steering(rules);
    const Pose a = Pose::make({0, 0, 0}, {1, 0, 0});
    const Pose b = Pose::make({0, 100, 0}, {-1, 0, 0});
    const SteeredPath path = steering.steer(a, b);
    ASSERT_EQ(path.kind, SteeredPath::Kind::TwoBend);
    EXPECT_TRUE(isValidSteeredPath(path, a, b, rules));
    EXPECT_NEAR(path.length, 5 + 20 * kPi / 2 + (100 - 40) + 20 * kPi / 2 + 5, 1e-9);
    EXPECT_NEAR((path.segments[0].corner() - Eigen::Vector3d(25, 0, 0)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((path.segments[2].corner() - Eigen::Vector3d(25, 100, 0)).norm(), 0.0, 1e-9);
    EXPECT_LE(path.length, bruteForceTwoBend(a, b, rules) + 1e-9);
}

TEST(Steering, PlanarPairsAreValidAndNearlyShortest)
{
    // Coplanar pairs whose tangent lines do not meet with long enough legs (the degenerate, in-plane case).
    // Known limitation: the two-bend search is local; in planar pairs that need a large detour (goal
    // close behind the start) it can miss the grid optimum by a few percent. Asserted: all routes
    // valid and planar, >= 95 % of them within 1e-6 of the brute force, none more than 10 % longer.
    const ManufacturingRules rules(25.0, 8.0);
    Steering steering(rules);
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> angle(-kPi, kPi), coordinate(-150.0, 150.0);
    int compared = 0, matching = 0;
    double worstRatio = 1.0;
    for (int i = 0; i < 150; ++i)
    {
        const double aa = angle(rng), ab = angle(rng);
        const Pose a = Pose::make({coordinate(rng), coordinate(rng), 0}, {std::cos(aa), std::sin(aa), 0});
        const Pose b = Pose::make({coordinate(rng), coordinate(rng), 0}, {std::cos(ab), std::sin(ab), 0});
        const SteeredPath path = steering.steer(a, b);
        const double reference = bruteForceTwoBend(a, b, rules);
        if (!path.connected())
        {
            EXPECT_TRUE(std::isinf(reference)) << "pair " << i << ": brute force found " << reference;
            continue;
        }
        ASSERT_TRUE(isValidSteeredPath(path, a, b, rules)) << "pair " << i;
        for (const auto &sample : path.toRoute().sample(2.0))
            ASSERT_NEAR(sample.position.z(), 0.0, 1e-9) << "planar pair left the plane";
        if (path.kind != SteeredPath::Kind::TwoBend)
            continue;
        ++compared;
        matching += path.length <= reference * (1 + 1e-6) ? 1 : 0;
        worstRatio = std::max(worstRatio, path.length / reference);
        EXPECT_LE(path.length, 1.10 * reference) << "pair " << i;
    }
    std::printf("[ info ] planar two-bend pairs within 1e-6 of brute force: %d / %d, worst ratio %.4f\n", matching,
                compared, worstRatio);
    EXPECT_GT(compared, 100);
    EXPECT_GE(matching, 0.95 * compared);
}

TEST(Steering, ZeroMinimumStraightAndSingleRadius)
{
    const ManufacturingRules rules(15.0, 0.0);
    Steering steering(rules);
    std::mt19937_64 rng(5);
    for (int i = 0; i < 60; ++i)
    {
        const Pose a = Pose::make(randomPoint(rng, 100.0), randomUnit(rng));
        const Pose b = Pose::make(randomPoint(rng, 100.0), randomUnit(rng));
        const SteeredPath path = steering.steer(a, b);
        if (!path.connected())
            continue;
        ASSERT_TRUE(isValidSteeredPath(path, a, b, rules)) << i;
        if (path.kind == SteeredPath::Kind::TwoBend)
        {
            EXPECT_LE(path.length, bruteForceTwoBend(a, b, rules) * (1 + 1e-6)) << i;
        }
    }
}

TEST(Steering, SameInputSameOutputBitForBit)
{
    const ManufacturingRules rules(40.0, 10.0, {40.0, 60.0});
    std::mt19937_64 rng(11);
    for (int i = 0; i < 200; ++i)
    {
        const Pose a = Pose::make(randomPoint(rng, 250.0), randomUnit(rng));
        const Pose b = Pose::make(randomPoint(rng, 250.0), randomUnit(rng));
        const SteeredPath first = Steering(rules).steer(a, b);
        const SteeredPath second = Steering(rules).steer(a, b);
        ASSERT_EQ(first.kind, second.kind);
        ASSERT_EQ(first.length, second.length);
        for (int k = 0; k < first.count; ++k)
            ASSERT_EQ(first.segments[k].end(), second.segments[k].end());
    }
}

TEST(Steering, BadInputThrowsNamingTheValue)
{
    Steering steering(ManufacturingRules(10.0, 5.0));
    Pose good = Pose::make({0, 0, 0}, {1, 0, 0});
    Pose zeroDirection{{1, 1, 1}, {0, 0, 0}};
    Pose nanPosition{{NAN, 0, 0}, {1, 0, 0}};
    Pose infDirection{{1, 1, 1}, {INFINITY, 0, 0}};
    try
    {
        steering.steer(good, zeroDirection);
        FAIL() << "no throw";
    }
    catch (const InvalidArgument &e)
    {
        EXPECT_NE(std::string(e.what()).find("goal direction"), std::string::npos) << e.what();
    }
    try
    {
        steering.steer(nanPosition, good);
        FAIL() << "no throw";
    }
    catch (const InvalidArgument &e)
    {
        EXPECT_NE(std::string(e.what()).find("nan"), std::string::npos) << e.what();
    }
    try
    {
        steering.steer(good, infDirection);
        FAIL() << "no throw";
    }
    catch (const InvalidArgument &e)
    {
        EXPECT_NE(std::string(e.what()).find("inf"), std::string::npos) << e.what();
    }
}
