// Tests of the S² leaf space and the R³×S² compound space.
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"
#include "flexroute/statespace/PoseStateSpace.h"
#include "flexroute/statespace/S2StateSpace.h"

using flexroute::kPi;

namespace ob = ompl::base;

namespace
{
    /** Fixes OMPL's global seed before any sampler exists, for every OMPL test of this executable. */
    class OmplSeedEnvironment : public ::testing::Environment
    {
    public:
        void SetUp() override
        {
            ompl::RNG::setSeed(1);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    };
}  // namespace

::testing::Environment *flexrouteOmplSeedEnvironment = ::testing::AddGlobalTestEnvironment(new OmplSeedEnvironment);

namespace
{
    using flexroute::S2StateSpace;
    using S2State = S2StateSpace::StateType;

    std::shared_ptr<S2StateSpace> makeS2()
    {
        auto space = std::make_shared<S2StateSpace>();
        space->setup();
        return space;
    }

    Eigen::Vector3d vectorOf(const ob::State *state)
    {
        return state->as<S2State>()->vector();
    }

    void setRaw(ob::State *state, double x, double y, double z)
    {
        double *v = state->as<S2State>()->values;
        v[0] = x;
        v[1] = y;
        v[2] = z;
    }

    TEST(S2StateSpace, SanityChecksWithDefaultFlagsPass)
    {
        auto space = makeS2();
        EXPECT_TRUE(space->isMetricSpace());
        EXPECT_NO_THROW(space->sanityChecks());
        EXPECT_EQ(space->getDimension(), 2u);
        EXPECT_DOUBLE_EQ(space->getMaximumExtent(), kPi);
        EXPECT_DOUBLE_EQ(space->getMeasure(), 4.0 * kPi);
    }

    TEST(S2StateSpace, DistanceMatchesHandValues)
    {
        auto space = makeS2();
        ob::ScopedState<S2StateSpace> a(space), b(space);
        a->setXYZ(1, 0, 0);
        b->setXYZ(0, 1, 0);
        EXPECT_NEAR(space->distance(a.get(), b.get()), kPi / 2, 1e-15);
        b->setXYZ(-1, 0, 0);
        EXPECT_NEAR(space->distance(a.get(), b.get()), kPi, 1e-15);
        b->setXYZ(1, 1, 0);
        EXPECT_NEAR(space->distance(a.get(), b.get()), kPi / 4, 1e-15);
        b->setXYZ(0, 0, -3);
        EXPECT_NEAR(space->distance(a.get(), b.get()), kPi / 2, 1e-15);
        b->setXYZ(1, 0, 0);
        EXPECT_EQ(space->distance(a.get(), b.get()), 0.0);
        // Well conditioned at tiny angles, where acos(a·b) would lose all digits.
        b->setXYZ(1, 1e-9, 0);
        EXPECT_NEAR(space->distance(a.get(), b.get()), 1e-9, 1e-22);
        // Symmetric.
        a->setXYZ(0.3, -0.2, 0.9);
        b->setXYZ(-0.5, 0.7, 0.1);
        const double expected = std::acos(a->vector().dot(b->vector()));
        EXPECT_NEAR(space->distance(a.get(), b.get()), expected, 1e-12);
        EXPECT_EQ(space->distance(a.get(), b.get()), space->distance(b.get(), a.get()));
    }

    TEST(S2StateSpace, InterpolateIsSlerpAndAliasSafe)
    {
        auto space = makeS2();
        ob::ScopedState<S2StateSpace> a(space), b(space), out(space);
        a->setXYZ(1, 0, 0);
        b->setXYZ(0, 1, 0);
        space->interpolate(a.get(), b.get(), 1.0 / 3.0, out.get());
        EXPECT_NEAR((vectorOf(out.get()) - Eigen::Vector3d(std::cos(kPi / 6), std::sin(kPi / 6), 0)).norm(), 0.0,
                    1e-15);
        space->interpolate(a.get(), b.get(), 0.0, out.get());
        EXPECT_TRUE(vectorOf(out.get()) == vectorOf(a.get()));
        space->interpolate(a.get(), b.get(), 1.0, out.get());
        EXPECT_TRUE(vectorOf(out.get()) == vectorOf(b.get()));

        // Output aliasing an input gives the same result as a separate output.
        a->setXYZ(0.2, -0.4, 0.9);
        b->setXYZ(-0.7, 0.1, 0.3);
        space->interpolate(a.get(), b.get(), 0.37, out.get());
        ob::ScopedState<S2StateSpace> aliasFrom(a), aliasTo(b);
        space->interpolate(aliasFrom.get(), b.get(), 0.37, aliasFrom.get());
        space->interpolate(a.get(), aliasTo.get(), 0.37, aliasTo.get());
        EXPECT_TRUE(vectorOf(aliasFrom.get()) == vectorOf(out.get()));
        EXPECT_TRUE(vectorOf(aliasTo.get()) == vectorOf(out.get()));
        // The point lies on the great circle at the right angles from both ends.
        const double total = space->distance(a.get(), b.get());
        EXPECT_NEAR(space->distance(a.get(), out.get()), 0.37 * total, 1e-12);
        EXPECT_NEAR(space->distance(out.get(), b.get()), 0.63 * total, 1e-12);
    }

    TEST(S2StateSpace, AntipodalInterpolationIsDeterministicAndGeodesic)
    {
        auto space = makeS2();
        ob::ScopedState<S2StateSpace> a(space), b(space), m1(space), m2(space);
        a->setXYZ(0, 0, 1);
        b->setXYZ(0, 0, -1);
        space->interpolate(a.get(), b.get(), 0.5, m1.get());
        space->interpolate(a.get(), b.get(), 0.5, m2.get());
        EXPECT_TRUE(vectorOf(m1.get()) == vectorOf(m2.get()));
        EXPECT_NEAR(vectorOf(m1.get()).norm(), 1.0, 1e-15);
        EXPECT_NEAR(space->distance(a.get(), m1.get()), kPi / 2, 1e-12);
        EXPECT_NEAR(space->distance(m1.get(), b.get()), kPi / 2, 1e-12);
        space->interpolate(a.get(), b.get(), 0.25, m2.get());
        EXPECT_NEAR(space->distance(a.get(), m2.get()), kPi / 4, 1e-12);
        EXPECT_NEAR(space->distance(m2.get(), m1.get()), kPi / 4, 1e-12);
    }

    TEST(S2StateSpace, UniformSamplerHasZeroMeanAndIsotropicSecondMoments)
    {
        auto space = makeS2();
        auto sampler = space->allocDefaultStateSampler();
        ob::ScopedState<S2StateSpace> s(space);
        const int n = 40000;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        Eigen::Vector3d sumSquares = Eigen::Vector3d::Zero();
        int upperHemisphere = 0;
        for (int i = 0; i < n; ++i)
        {
            sampler->sampleUniform(s.get());
            const Eigen::Vector3d v = s->vector();
            ASSERT_TRUE(space->satisfiesBounds(s.get()));
            sum += v;
            sumSquares += v.cwiseProduct(v);
            upperHemisphere += v.z() > 0.0 ? 1 : 0;
        }
        // Uniform on S²: E[v] = 0, E[v_i²] = 1/3, each coordinate uniform in [-1, 1] (Archimedes).
        // Standard errors: sqrt(1/3/n) = 0.0029, sqrt((1/5 - 1/9)/n) = 0.0015; tolerances are ~6σ.
        EXPECT_LT((sum / n).cwiseAbs().maxCoeff(), 0.018);
        EXPECT_LT(((sumSquares / n).array() - 1.0 / 3.0).abs().maxCoeff(), 0.009);
        EXPECT_NEAR(static_cast<double>(upperHemisphere) / n, 0.5, 0.015);
    }

    TEST(S2StateSpace, UniformNearStaysInCapWithEqualAreaDistribution)
    {
        auto space = makeS2();
        auto sampler = space->allocDefaultStateSampler();
        ob::ScopedState<S2StateSpace> centre(space), s(space);
        centre->setXYZ(0.3, -0.5, 0.8);
        const double radius = 0.6;
        const int n = 20000;
        double sumCos = 0.0;
        for (int i = 0; i < n; ++i)
        {
            sampler->sampleUniformNear(s.get(), centre.get(), radius);
            const double angle = space->distance(centre.get(), s.get());
            ASSERT_LE(angle, radius + 1e-12);
            ASSERT_TRUE(space->satisfiesBounds(s.get()));
            sumCos += std::cos(angle);
        }
        // Equal area in a cap: cos(angle) is uniform in [cos r, 1].
        EXPECT_NEAR(sumCos / n, (1.0 + std::cos(radius)) / 2.0, 0.002);
        // Aliasing the centre is allowed.
        sampler->sampleUniformNear(centre.get(), centre.get(), 0.0);
        EXPECT_NEAR((centre->vector() - Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).norm(), 0.0, 1e-12);
    }

    TEST(S2StateSpace, GaussianSamplerHasRayleighAngle)
    {
        auto space = makeS2();
        auto sampler = space->allocDefaultStateSampler();
        ob::ScopedState<S2StateSpace> mean(space), s(space);
        mean->setXYZ(-0.2, 0.9, 0.1);
        const double sigma = 0.05;
        const int n = 20000;
        double sumAngle = 0.0;
        for (int i = 0; i < n; ++i)
        {
            sampler->sampleGaussian(s.get(), mean.get(), sigma);
            ASSERT_TRUE(space->satisfiesBounds(s.get()));
            sumAngle += space->distance(mean.get(), s.get());
        }
        // The angle is |v| of a 2D Gaussian: Rayleigh with mean sigma·sqrt(π/2).
        EXPECT_NEAR(sumAngle / n, sigma * std::sqrt(kPi / 2.0), 0.002);
    }

    TEST(S2StateSpace, BoundsSerializationAndValueAddresses)
    {
        auto space = makeS2();
        ob::ScopedState<S2StateSpace> s(space), t(space);
        setRaw(s.get(), 2.0, 0.0, 0.0);
        EXPECT_FALSE(space->satisfiesBounds(s.get()));
        space->enforceBounds(s.get());
        EXPECT_TRUE(space->satisfiesBounds(s.get()));
        EXPECT_TRUE(s->vector() == Eigen::Vector3d(1, 0, 0));

        s->setXYZ(0.1, 0.2, -0.3);
        const Eigen::Vector3d before = s->vector();
        space->enforceBounds(s.get());
        EXPECT_TRUE(s->vector() == before);  // bit-exact no-op on unit vectors

        std::vector<char> buffer(space->getSerializationLength());
        ASSERT_EQ(buffer.size(), 3 * sizeof(double));
        space->serialize(buffer.data(), s.get());
        space->deserialize(t.get(), buffer.data());
        EXPECT_TRUE(t->vector() == s->vector());

        for (unsigned int i = 0; i < 3; ++i)
            EXPECT_EQ(space->getValueAddressAtIndex(s.get(), i), &s->values[i]);
        EXPECT_EQ(space->getValueAddressAtIndex(s.get(), 3), nullptr);
        std::vector<double> reals;
        space->copyToReals(reals, s.get());
        ASSERT_EQ(reals.size(), 3u);
        EXPECT_EQ(reals[2], s->z());
        ASSERT_TRUE(space->hasDefaultProjection());
        EXPECT_EQ(space->getDefaultProjection()->getDimension(), 3u);
    }

    TEST(S2StateSpace, BadDirectionsAreNormalisedOrRejectedByName)
    {
        auto space = makeS2();
        ob::ScopedState<S2StateSpace> s(space);
        s->setXYZ(0, 0, 5);
        EXPECT_TRUE(s->vector() == Eigen::Vector3d(0, 0, 1));
        try
        {
            s->setXYZ(0, 0, 0);
            FAIL() << "zero direction accepted";
        }
        catch (const flexroute::InvalidArgument &e)
        {
            EXPECT_NE(std::string(e.what()).find("S2 state direction"), std::string::npos) << e.what();
        }
        EXPECT_THROW(s->setXYZ(std::nan(""), 1, 0), flexroute::InvalidArgument);
        EXPECT_THROW(s->setXYZ(INFINITY, 0, 0), flexroute::InvalidArgument);
        setRaw(s.get(), 0, 0, 0);
        EXPECT_FALSE(space->satisfiesBounds(s.get()));
        EXPECT_THROW(space->enforceBounds(s.get()), flexroute::InvalidArgument);
        setRaw(s.get(), std::nan(""), 0, 0);
        EXPECT_FALSE(space->satisfiesBounds(s.get()));
    }

    // ------------------------------------------------------------------ PoseStateSpace

    using flexroute::PoseStateSpace;

    std::shared_ptr<PoseStateSpace> makePoseSpace(double weight = 1.0)
    {
        auto space = std::make_shared<PoseStateSpace>(weight);
        space->setBounds(Eigen::Vector3d(-100, -50, 0), Eigen::Vector3d(100, 50, 300));
        space->setup();
        return space;
    }

    TEST(PoseStateSpace, SanityChecksWithDefaultFlagsPass)
    {
        auto space = makePoseSpace();
        EXPECT_NO_THROW(space->sanityChecks());
        EXPECT_EQ(space->getDimension(), 5u);
        EXPECT_NEAR(space->getMaximumExtent(), std::sqrt(200.0 * 200 + 100 * 100 + 300 * 300) + kPi, 1e-9);
    }

    TEST(PoseStateSpace, PoseAccessorsRoundTripAndNormalise)
    {
        auto space = makePoseSpace();
        ob::ScopedState<PoseStateSpace> s(space);
        PoseStateSpace::setPose(s.get(), Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0, 3, 4));
        const flexroute::Pose pose = PoseStateSpace::getPose(s.get());
        EXPECT_TRUE(pose.position == Eigen::Vector3d(1, 2, 3));
        EXPECT_NEAR((pose.direction - Eigen::Vector3d(0, 0.6, 0.8)).norm(), 0.0, 1e-15);
        EXPECT_EQ(s->position().values[1], 2.0);
        EXPECT_EQ(s->direction().z(), pose.direction.z());
        EXPECT_TRUE(space->satisfiesBounds(s.get()));

        try
        {
            PoseStateSpace::setPose(s.get(), Eigen::Vector3d(1, 2, 3), Eigen::Vector3d::Zero());
            FAIL() << "zero direction accepted";
        }
        catch (const flexroute::InvalidArgument &e)
        {
            EXPECT_NE(std::string(e.what()).find("direction"), std::string::npos) << e.what();
        }
        try
        {
            PoseStateSpace::setPose(s.get(), Eigen::Vector3d(1, NAN, 3), Eigen::Vector3d::UnitX());
            FAIL() << "NaN position accepted";
        }
        catch (const flexroute::InvalidArgument &e)
        {
            EXPECT_NE(std::string(e.what()).find("position"), std::string::npos) << e.what();
        }
    }

    TEST(PoseStateSpace, DistanceIsWeightedSumOfParts)
    {
        auto space = makePoseSpace(2.0);
        ob::ScopedState<PoseStateSpace> a(space), b(space);
        PoseStateSpace::setPose(a.get(), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::UnitX());
        PoseStateSpace::setPose(b.get(), Eigen::Vector3d(3, 4, 0), Eigen::Vector3d::UnitY());
        EXPECT_NEAR(space->distance(a.get(), b.get()), 5.0 + 2.0 * kPi / 2, 1e-12);
    }

    TEST(PoseStateSpace, DefaultProjectionIsPosition)
    {
        auto space = makePoseSpace();
        ASSERT_TRUE(space->hasDefaultProjection());
        auto projection = space->getDefaultProjection();
        ASSERT_EQ(projection->getDimension(), 3u);
        ob::ScopedState<PoseStateSpace> s(space);
        PoseStateSpace::setPose(s.get(), Eigen::Vector3d(7, -8, 9), Eigen::Vector3d::UnitZ());
        Eigen::VectorXd p(3);
        projection->project(s.get(), p);
        EXPECT_TRUE(p == Eigen::Vector3d(7, -8, 9));
        const std::vector<double> &cells = projection->getCellSizes();
        ASSERT_EQ(cells.size(), 3u);
        EXPECT_DOUBLE_EQ(cells[0], 10.0);
        EXPECT_DOUBLE_EQ(cells[1], 5.0);
        EXPECT_DOUBLE_EQ(cells[2], 15.0);
    }

    TEST(PoseStateSpace, RejectsBadBoundsAndWeights)
    {
        PoseStateSpace space;
        try
        {
            space.setBounds(Eigen::Vector3d(0, 5, 0), Eigen::Vector3d(1, 4, 1));
            FAIL() << "low > high accepted";
        }
        catch (const flexroute::InvalidArgument &e)
        {
            EXPECT_NE(std::string(e.what()).find("bounds on y"), std::string::npos) << e.what();
        }
        EXPECT_THROW(PoseStateSpace(-1.0), flexroute::InvalidArgument);
        EXPECT_THROW(PoseStateSpace(NAN), flexroute::InvalidArgument);
    }
}  // namespace
