// Tests of RouteStateSpace: R³×S² with construction-segment motions.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/statespace/RouteStateSpace.h"

#include "StatespaceTestSupport.h"

using flexroute::kInfinity;
using flexroute::kPi;
using flexroute::test::positionOf;

namespace ob = ompl::base;

namespace
{
    using flexroute::ManufacturingRules;
    using flexroute::RouteStateSpace;
    using flexroute::SteeredPath;
    using RouteState = ob::ScopedState<RouteStateSpace>;

    using Mode = RouteStateSpace::InterpolationMode;

    // r_min = 10 (the only die), l_min = 20: end legs >= 10.
    std::shared_ptr<RouteStateSpace> makeRouteSpace(Mode mode = Mode::Exact)
    {
        auto space = std::make_shared<RouteStateSpace>(ManufacturingRules(10.0, 20.0));
        space->setInterpolationMode(mode);
        space->setBounds(Eigen::Vector3d(-200, -200, -200), Eigen::Vector3d(200, 200, 200));
        space->setup();
        return space;
    }

    void setPose(RouteState &s, const Eigen::Vector3d &p, const Eigen::Vector3d &d)
    {
        RouteStateSpace::setPose(s.get(), p, d);
    }

    Eigen::Vector3d directionOf(const ob::State *s)
    {
        return RouteStateSpace::getPose(s).direction;
    }

    bool bitEqual(const RouteStateSpace &space, const ob::State *a, const ob::State *b)
    {
        std::vector<double> ra, rb;
        space.copyToReals(ra, a);
        space.copyToReals(rb, b);
        return ra.size() == rb.size() && std::memcmp(ra.data(), rb.data(), ra.size() * sizeof(double)) == 0;
    }

    /** Random connected pairs from the space's own sampler (seeded by the test environment). */
    struct PairSource
    {
        explicit PairSource(const std::shared_ptr<RouteStateSpace> &space)
          : space_(space), sampler_(space->allocDefaultStateSampler())
        {
        }

        /** Fills a and b with a random pair; returns whether the pair is connected. */
        bool next(RouteState &a, RouteState &b)
        {
            sampler_->sampleUniform(a.get());
            sampler_->sampleUniform(b.get());
            return space_->steer(a.get(), b.get()).connected();
        }

        std::shared_ptr<RouteStateSpace> space_;
        ob::StateSamplerPtr sampler_;
    };

    TEST(RouteStateSpace, SanityChecksWithRelaxedFlagsPass)
    {
        auto space = makeRouteSpace();
        EXPECT_FALSE(space->isMetricSpace());
        EXPECT_FALSE(space->hasSymmetricDistance());
        EXPECT_FALSE(space->hasSymmetricInterpolate());
        EXPECT_NO_THROW(space->sanityChecks());
    }

    TEST(RouteStateSpace, DefaultFlagsWouldFailBecauseInterpolationIsNotGeodesic)
    {
        // Documents why sanityChecks() drops flags: OMPL's unrelaxed checks reject this space.
        auto space = makeRouteSpace();
        const unsigned int allButSymmetryAndTriangle =
            ~static_cast<unsigned int>(ob::StateSpace::STATESPACE_DISTANCE_SYMMETRIC |
                                       ob::StateSpace::STATESPACE_TRIANGLE_INEQUALITY);
        EXPECT_THROW(space->ob::StateSpace::sanityChecks(std::numeric_limits<double>::epsilon(),
                                                         std::numeric_limits<float>::epsilon(),
                                                         allButSymmetryAndTriangle),
                     ompl::Exception);
    }

    TEST(RouteStateSpace, StraightPairHandValues)
    {
        auto space = makeRouteSpace();
        RouteState a(space), b(space), out(space);
        setPose(a, {0, 0, 0}, {1, 0, 0});
        setPose(b, {100, 0, 0}, {1, 0, 0});
        EXPECT_NEAR(space->distance(a.get(), b.get()), 100.0, 1e-9);
        space->interpolate(a.get(), b.get(), 0.3, out.get());
        EXPECT_NEAR((positionOf(out.get()) - Eigen::Vector3d(30, 0, 0)).norm(), 0.0, 1e-9);
        EXPECT_NEAR((directionOf(out.get()) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
    }

    TEST(RouteStateSpace, NinetyDegreeBendHandValues)
    {
        // From the origin along +x to (50, 50, 0) along +y with r = 10: corner (50, 0, 0), tangent
        // length 10, legs 40 + 40, arc 10·π/2 centred at (40, 10, 0).
        auto space = makeRouteSpace();
        RouteState a(space), b(space), out(space);
        setPose(a, {0, 0, 0}, {1, 0, 0});
        setPose(b, {50, 50, 0}, {0, 1, 0});
        const double length = 80.0 + 5.0 * kPi;
        ASSERT_NEAR(space->distance(a.get(), b.get()), length, 1e-9);

        space->interpolate(a.get(), b.get(), 20.0 / length, out.get());
        EXPECT_NEAR((positionOf(out.get()) - Eigen::Vector3d(20, 0, 0)).norm(), 0.0, 1e-9);
        EXPECT_NEAR((directionOf(out.get()) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-9);

        const double s = std::sqrt(0.5);
        space->interpolate(a.get(), b.get(), (40.0 + 2.5 * kPi) / length, out.get());
        EXPECT_NEAR((positionOf(out.get()) - Eigen::Vector3d(40 + 10 * s, 10 - 10 * s, 0)).norm(), 0.0, 1e-9);
        EXPECT_NEAR((directionOf(out.get()) - Eigen::Vector3d(s, s, 0)).norm(), 0.0, 1e-9);

        space->interpolate(a.get(), b.get(), (length - 20.0) / length, out.get());
        EXPECT_NEAR((positionOf(out.get()) - Eigen::Vector3d(50, 30, 0)).norm(), 0.0, 1e-9);
        EXPECT_NEAR((directionOf(out.get()) - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-9);
    }

    TEST(RouteStateSpace, InterpolationEndsAreExactCopies)
    {
        auto space = makeRouteSpace();
        PairSource pairs(space);
        RouteState a(space), b(space), out(space);
        for (int i = 0; i < 2000; ++i)
        {
            pairs.next(a, b);
            space->interpolate(a.get(), b.get(), 0.0, out.get());
            ASSERT_TRUE(bitEqual(*space, out.get(), a.get()));
            space->interpolate(a.get(), b.get(), 1.0, out.get());
            ASSERT_TRUE(bitEqual(*space, out.get(), b.get()));
            EXPECT_EQ(space->distance(a.get(), a.get()), 0.0);
        }
    }

    TEST(RouteStateSpace, InterpolatedStatesLieOnSteeredRouteAtArcLength)
    {
        auto space = makeRouteSpace();
        PairSource pairs(space);
        RouteState a(space), b(space), out(space);
        const double ts[] = {1e-6, 0.1, 0.25, 0.5, 0.77, 0.999999};
        int connected = 0;
        for (int i = 0; i < 3000; ++i)
        {
            if (!pairs.next(a, b))
                continue;
            ++connected;
            const double length = space->distance(a.get(), b.get());
            const flexroute::Route route = space->steeredRoute(a.get(), b.get());
            ASSERT_NEAR(route.length(), length, 1e-9 * std::max(1.0, length));
            // The route joins the two poses.
            ASSERT_NEAR((route.startPose().position - positionOf(a.get())).norm(), 0.0, 1e-9);
            ASSERT_NEAR((route.endPose().position - positionOf(b.get())).norm(), 0.0, 1e-9);
            for (double t : ts)
            {
                space->interpolate(a.get(), b.get(), t, out.get());
                const flexroute::CurvePoint expected = route.evaluate(t * length);
                ASSERT_NEAR((positionOf(out.get()) - expected.position).norm(), 0.0, 1e-9) << "t=" << t;
                ASSERT_NEAR((directionOf(out.get()) - expected.tangent).norm(), 0.0, 1e-9) << "t=" << t;
                ASSERT_TRUE(space->getSubspace(1)->satisfiesBounds(out->components[1]));
            }
        }
        EXPECT_GT(connected, 1000);  // the property must be exercised on many pairs
    }

    TEST(RouteStateSpace, DistanceEqualsSteeredRouteLengthOrInfinity)
    {
        auto space = makeRouteSpace();
        PairSource pairs(space);
        RouteState a(space), b(space);
        for (int i = 0; i < 3000; ++i)
        {
            const bool connected = pairs.next(a, b);
            const double d = space->distance(a.get(), b.get());
            if (!connected)
            {
                EXPECT_EQ(d, kInfinity);
                EXPECT_TRUE(space->steeredRoute(a.get(), b.get()).empty());
                continue;
            }
            ASSERT_TRUE(std::isfinite(d));
            const flexroute::Route route = space->steeredRoute(a.get(), b.get());
            ASSERT_NEAR(d, route.length(), 1e-9 * std::max(1.0, d));
            // The route is at least as long as the chord: an independent lower bound.
            ASSERT_GE(d + 1e-9, (positionOf(b.get()) - positionOf(a.get())).norm());
        }
    }

    class RouteStateSpaceModes : public ::testing::TestWithParam<Mode>
    {
    };

    TEST_P(RouteStateSpaceModes, CachedInterpolationMatchesFreshInterpolation)
    {
        auto space = makeRouteSpace(GetParam());
        PairSource pairs(space);
        RouteState a(space), b(space), cached(space), fresh(space), c(space), d(space);
        int checked = 0;
        for (int i = 0; i < 300; ++i)
        {
            if (!pairs.next(a, b) || !pairs.next(c, d))
                continue;
            bool firstTime = true;
            SteeredPath path;
            for (int k = 0; k <= 20; ++k)
            {
                const double t = k / 20.0;
                space->interpolate(a.get(), b.get(), t, firstTime, path, cached.get());
                ASSERT_FALSE(firstTime);
                // Interleave another pair so that the implicit per-thread cache is replaced each time.
                space->interpolate(c.get(), d.get(), t, fresh.get());
                space->interpolate(a.get(), b.get(), t, fresh.get());
                ASSERT_TRUE(bitEqual(*space, cached.get(), fresh.get())) << "t=" << t;
            }
            ASSERT_EQ(path.length, space->distance(a.get(), b.get()));
            ++checked;
        }
        EXPECT_GT(checked, 50);
    }

    TEST(RouteStateSpace, ContinuedInterpolationAlongCachedRouteIsMonotoneInArcLength)
    {
        // Walking the cached path: consecutive states are the route's points at increasing arc
        // length, so the arc length between them (route.evaluate) matches t differences.
        auto space = makeRouteSpace();
        RouteState a(space), b(space), s(space);
        setPose(a, {-50, 20, 10}, {0, 0, 1});
        setPose(b, {60, -30, 40}, {1, 0, 0});
        bool firstTime = true;
        SteeredPath path;
        space->interpolate(a.get(), b.get(), 0.5, firstTime, path, s.get());
        ASSERT_TRUE(path.connected());
        const flexroute::Route route = path.toRoute();
        double previous = 0.0;
        for (int k = 1; k <= 50; ++k)
        {
            const double t = k / 50.0;
            space->interpolate(a.get(), b.get(), t, firstTime, path, s.get());
            const double arc = t * path.length;
            EXPECT_NEAR((positionOf(s.get()) - route.evaluate(arc).position).norm(), 0.0, 1e-9);
            // A chord is never longer than the arc between two points of a C¹ curve.
            const Eigen::Vector3d before = route.evaluate(previous).position;
            EXPECT_LE((positionOf(s.get()) - before).norm(), arc - previous + 1e-9);
            previous = arc;
        }
    }

    TEST_P(RouteStateSpaceModes, OutputMayAliasEitherInput)
    {
        auto space = makeRouteSpace(GetParam());
        PairSource pairs(space);
        RouteState a(space), b(space), expected(space), alias(space);
        int checked = 0;
        for (int i = 0; i < 500; ++i)
        {
            if (!pairs.next(a, b))
                continue;
            for (double t : {0.0, 0.3, 0.5, 1.0})
            {
                space->interpolate(a.get(), b.get(), t, expected.get());
                alias = a;
                space->interpolate(alias.get(), b.get(), t, alias.get());
                ASSERT_TRUE(bitEqual(*space, alias.get(), expected.get()));
                alias = b;
                space->interpolate(a.get(), alias.get(), t, alias.get());
                ASSERT_TRUE(bitEqual(*space, alias.get(), expected.get()));
                // Same with the explicitly cached path.
                bool firstTime = true;
                SteeredPath path;
                alias = a;
                space->interpolate(alias.get(), b.get(), t, firstTime, path, alias.get());
                ASSERT_TRUE(bitEqual(*space, alias.get(), expected.get()));
            }
            ++checked;
        }
        EXPECT_GT(checked, 100);
    }

    INSTANTIATE_TEST_SUITE_P(BothInterpolationModes, RouteStateSpaceModes,
                             ::testing::Values(Mode::Exact, Mode::ForwardToSteerable));

    TEST(RouteStateSpace, DefaultModeIsForwardToSteerable)
    {
        RouteStateSpace space(ManufacturingRules(10.0, 20.0));
        EXPECT_EQ(space.getInterpolationMode(), Mode::ForwardToSteerable);
    }

    TEST(RouteStateSpace, ForwardToSteerableHandValuesOnTheBend)
    {
        // The 90° bend of NinetyDegreeBendHandValues: its arc spans s in [40, 40 + 5π]; with
        // l_min/2 = 10 the tails from s in (30, 50 + 5π) are not steerable, so such t move on to
        // s = 50 + 5π, the point (50, 20, 0) heading +y.
        auto space = makeRouteSpace(Mode::ForwardToSteerable);
        RouteState a(space), b(space), out(space);
        setPose(a, {0, 0, 0}, {1, 0, 0});
        setPose(b, {50, 50, 0}, {0, 1, 0});
        const double length = 80.0 + 5.0 * kPi;
        space->interpolate(a.get(), b.get(), 20.0 / length, out.get());
        EXPECT_NEAR((positionOf(out.get()) - Eigen::Vector3d(20, 0, 0)).norm(), 0.0, 1e-9);
        for (double s : {35.0, 45.0, 40.0 + 5.0 * kPi, 49.0 + 5.0 * kPi})
        {
            space->interpolate(a.get(), b.get(), s / length, out.get());
            EXPECT_NEAR((positionOf(out.get()) - Eigen::Vector3d(50, 20, 0)).norm(), 0.0, 1e-5) << s;
            EXPECT_NEAR((directionOf(out.get()) - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-9) << s;
        }
        space->interpolate(a.get(), b.get(), (length - 5.0) / length, out.get());
        EXPECT_NEAR((positionOf(out.get()) - Eigen::Vector3d(50, 45, 0)).norm(), 0.0, 1e-9);
    }

    TEST(RouteStateSpace, ForwardToSteerableAlwaysMakesProgressAlongTheRoute)
    {
        auto space = makeRouteSpace(Mode::ForwardToSteerable);
        PairSource pairs(space);
        RouteState a(space), b(space), m(space);
        const double half = 0.5 * space->rules().minStraightLength();
        int checked = 0;
        for (int i = 0; i < 2000; ++i)
        {
            if (!pairs.next(a, b))
                continue;
            const SteeredPath path = space->steer(a.get(), b.get());
            if (path.count == 0)
                continue;
            const flexroute::Route route = path.toRoute();
            // Arc intervals from the route's own arc view, independent of the space's segment walk.
            std::vector<std::pair<double, double>> arcs;
            double offset = 0.0;
            for (const flexroute::CurvePiece &piece : route.pieces())
            {
                if (piece.isArc())
                    arcs.emplace_back(offset, offset + piece.length);
                offset += piece.length;
            }
            for (double t : {0.1, 0.3, 0.6, 0.9})
            {
                const double s = space->interpolationArcLength(path, RouteStateSpace::getPose(b.get()), t);
                ASSERT_GE(s, t * path.length - 1e-12);
                ASSERT_LE(s, path.length);
                space->interpolate(a.get(), b.get(), t, m.get());
                if (s == path.length)
                {
                    ASSERT_TRUE(bitEqual(*space, m.get(), b.get()));
                    continue;
                }
                ASSERT_NEAR((positionOf(m.get()) - route.evaluate(s).position).norm(), 0.0, 1e-9);
                for (const auto &arc : arcs)
                    ASSERT_FALSE(s > arc.first - half && s < arc.second + half) << "s=" << s << " near an arc";
                // The promise: the tail is no longer than the rest of the route.
                ASSERT_LE(space->distance(m.get(), b.get()), (1.0 - t) * path.length + 1e-9 * path.length);
            }
            ++checked;
        }
        EXPECT_GT(checked, 1000);
    }

    TEST(RouteStateSpace, ValidSegmentCountGrowsWithRouteLength)
    {
        auto space = makeRouteSpace();
        const double segment = space->getLongestValidSegmentLength();
        // Extent of the compound: |(400, 400, 400)| + 1·π; OMPL's default fraction is 1 %.
        ASSERT_NEAR(segment, 0.01 * (400.0 * std::sqrt(3.0) + kPi), 1e-9);
        RouteState a(space), b(space), c(space);
        setPose(a, {0, 0, 0}, {1, 0, 0});
        setPose(b, {100, 0, 0}, {1, 0, 0});
        setPose(c, {50, 50, 0}, {0, 1, 0});
        EXPECT_EQ(space->validSegmentCount(a.get(), b.get()), static_cast<unsigned int>(std::ceil(100.0 / segment)));
        EXPECT_EQ(space->validSegmentCount(a.get(), c.get()),
                  static_cast<unsigned int>(std::ceil((80.0 + 5.0 * kPi) / segment)));
        EXPECT_EQ(space->validSegmentCount(a.get(), a.get()), 0u);
        space->setValidSegmentCountFactor(3);
        EXPECT_EQ(space->validSegmentCount(a.get(), b.get()),
                  3u * static_cast<unsigned int>(std::ceil(100.0 / segment)));
    }

    TEST(RouteStateSpace, UnconnectedPairHasInfiniteDistanceAndStaysAtStart)
    {
        auto space = makeRouteSpace();
        RouteState a(space), b(space), out(space);
        // 1 mm apart, opposite directions: no route of the family with r = 10 and 10 mm end legs.
        setPose(a, {0, 0, 0}, {1, 0, 0});
        setPose(b, {1, 0, 0}, {-1, 0, 0});
        ASSERT_FALSE(space->steer(a.get(), b.get()).connected());
        EXPECT_EQ(space->distance(a.get(), b.get()), kInfinity);
        space->interpolate(a.get(), b.get(), 0.5, out.get());
        EXPECT_TRUE(bitEqual(*space, out.get(), a.get()));
        space->interpolate(a.get(), b.get(), 1.0, out.get());
        EXPECT_TRUE(bitEqual(*space, out.get(), b.get()));
        EXPECT_EQ(space->validSegmentCount(a.get(), b.get()), 1u);
    }

    TEST(RouteStateSpace, DefaultProjectionIsPositionForKpiece)
    {
        auto space = makeRouteSpace();
        ASSERT_TRUE(space->hasDefaultProjection());
        auto projection = space->getDefaultProjection();
        ASSERT_EQ(projection->getDimension(), 3u);
        RouteState s(space);
        setPose(s, {1, -2, 3}, {0, 1, 0});
        Eigen::VectorXd p(3);
        projection->project(s.get(), p);
        EXPECT_TRUE(p == Eigen::Vector3d(1, -2, 3));
    }

    TEST(RouteStateSpace, NonUnitDirectionsAreNormalisedZeroIsRejectedByName)
    {
        auto space = makeRouteSpace();
        RouteState a(space), b(space), scaled(space);
        setPose(a, {0, 0, 0}, {1, 0, 0});
        setPose(b, {50, 50, 0}, {0, 1, 0});
        // A raw non-unit direction written into the state steers as its normalised direction.
        scaled = b;
        scaled->direction().values[1] = 7.0;
        EXPECT_NEAR(space->distance(a.get(), scaled.get()), space->distance(a.get(), b.get()), 1e-12);
        space->enforceBounds(scaled.get());
        EXPECT_TRUE(directionOf(scaled.get()) == Eigen::Vector3d(0, 1, 0));

        scaled->direction().values[1] = 0.0;
        try
        {
            space->distance(a.get(), scaled.get());
            FAIL() << "zero direction accepted";
        }
        catch (const flexroute::InvalidArgument &e)
        {
            EXPECT_NE(std::string(e.what()).find("route state direction"), std::string::npos) << e.what();
        }
        scaled = b;
        scaled->position().values[0] = std::nan("");
        EXPECT_THROW(space->distance(a.get(), scaled.get()), flexroute::InvalidArgument);
        EXPECT_THROW(space->interpolate(a.get(), scaled.get(), 0.5, b.get()), flexroute::InvalidArgument);
    }

    TEST(RouteStateSpace, ValidSegmentCountBeforeSetupIsRejected)
    {
        RouteStateSpace space(ManufacturingRules(10.0, 20.0));
        RouteState a(ob::StateSpacePtr(&space, [](ob::StateSpace *) {})), b(a);
        setPose(a, {0, 0, 0}, {1, 0, 0});
        setPose(b, {10, 0, 0}, {1, 0, 0});
        EXPECT_THROW(space.validSegmentCount(a.get(), b.get()), flexroute::InvalidArgument);
    }
}  // namespace
