// Analytic gradient and Hessian against central finite differences in the rotation chart
// p ⊗ exp(θ/2), and rigid-motion invariance of the elastic energy.

#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "RodTestSupport.h"
#include "flexroute/rod/CosseratRod.h"
#include "flexroute/rod/HalfSpaceContact.h"

using namespace flexroute;

namespace
{
    RodProperties testProperties()
    {
        RodProperties properties;
        properties.bendingStiffness = 0.5;
        properties.torsionalStiffness = 0.3;
        properties.axialStiffness = 400.0;
        properties.shearStiffness = 150.0;
        properties.massPerLength = 2.0;
        properties.radius = 10.0;
        properties.contactStiffness = 2.0e5;
        return properties;
    }

    CenterLine curvedLine(int elements)
    {
        return test::sampledCurve({test::line(150.0), test::arc(200.0, 120.0, Eigen::Vector3d(0.0, 0.6, 0.8)), test::line(100.0)},
                                  Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), elements);
    }

    RodState randomState(const CosseratRod &rod, std::mt19937 &random, double positionNoise, double angleNoise)
    {
        std::normal_distribution<double> normal(0.0, 1.0);
        RodState state = rod.initialState();
        for (Eigen::Vector3d &p : state.positions)
            p += positionNoise * Eigen::Vector3d(normal(random), normal(random), normal(random));
        for (Eigen::Quaterniond &q : state.rotations)
        {
            const Eigen::Vector3d axis(normal(random), normal(random), normal(random));
            q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angleNoise * axis.norm(), axis.normalized()));
        }
        return state;
    }

    Eigen::VectorXd unit(int size, int index, double step)
    {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(size);
        e[index] = step;
        return e;
    }

    void checkDerivatives(CosseratRod &rod, const RodState &state)
    {
        const int n = rod.dofCount();
        Eigen::VectorXd gradient;
        BandedHessian hessian(rod.freeBlockCount());
        rod.assemble(state, 1.0, gradient, &hessian);
        const Eigen::MatrixXd analytic = hessian.toDense();
        Eigen::VectorXd steps(n);
        for (int k = 0; k < rod.freeBlockCount(); ++k)
            steps.segment<3>(3 * k).setConstant(rod.isRotationBlock(k) ? 1e-4 : 1e-4 * rod.blockLength(k));
        auto energyAt = [&](const Eigen::VectorXd &step) { return rod.energy(rod.retract(state, step), 1.0); };
        Eigen::VectorXd numericGradient(n);
        for (int i = 0; i < n; ++i)
            numericGradient[i] = (energyAt(unit(n, i, steps[i])) - energyAt(unit(n, i, -steps[i]))) / (2.0 * steps[i]);
        // A pivot block turns about its tangent only: its first two components are inert (no energy).
        auto inert = [&](int i) { return rod.blockKind(i / 3) == CosseratRod::BlockKind::Pivot && i % 3 < 2; };
        const double gradientScale = gradient.lpNorm<Eigen::Infinity>();
        ASSERT_GT(gradientScale, 0.0);
        for (int i = 0; i < n; ++i)
            EXPECT_NEAR(gradient[i], numericGradient[i], 1e-6 * gradientScale) << "gradient entry " << i;
        double hessianScale = 0.0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                if (!inert(i) && !inert(j))
                    hessianScale = std::max(hessianScale, std::abs(analytic(i, j)));
        double worst = 0.0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j <= i; ++j)
            {
                if (inert(i) || inert(j))
                {
                    EXPECT_EQ(analytic(i, j), i == j ? analytic(i, i) : 0.0);
                    continue;
                }
                const Eigen::VectorXd ei = unit(n, i, steps[i]);
                const Eigen::VectorXd ej = unit(n, j, steps[j]);
                const double numeric = (energyAt(ei + ej) - energyAt(ei - ej) - energyAt(ej - ei) + energyAt(-ei - ej)) /
                                       (4.0 * steps[i] * steps[j]);
                worst = std::max(worst, std::abs(numeric - analytic(i, j)) / hessianScale);
            }
        EXPECT_LT(worst, 1e-6);
    }
}  // namespace

TEST(RodDerivatives, GradientAndHessianMatchFiniteDifferencesWithClampsTwistGravityAndContact)
{
    CosseratRod rod(curvedLine(7), testProperties(), true);
    rod.setTwist(CosseratRod::End::Start, 0.4);
    rod.setTwist(CosseratRod::End::Goal, -1.1);
    rod.setLengthScale(1.07);
    rod.setGravity(Eigen::Vector3d(1.0, -2.0, -9.81));
    // A floor that some nodes of the perturbed rod penetrate (centre-lines near y = 0 ± 10 mm).
    const HalfSpaceContact floor(Eigen::Vector3d(0.0, 0.0, -3.0), Eigen::Vector3d(0.2, 0.1, 1.0));
    rod.setContactField(&floor);
    std::mt19937 random(7);
    for (int trial = 0; trial < 3; ++trial)
    {
        const RodState state = randomState(rod, random, 4.0, 0.3);
        int touching = 0;
        for (const Eigen::Vector3d &p : state.positions)
            touching += floor.query(p).distance < 10.0 ? 1 : 0;
        ASSERT_GT(touching, 0);
        checkDerivatives(rod, state);
    }
}

TEST(RodDerivatives, GradientAndHessianMatchWithNodeHoldsForcesAndMoments)
{
    // A clamp hold and a pivot hold at interior nodes, absolute clamp poses, node forces and moments
    // (their Hessian is a central difference of the analytic gradient), gravity.
    CosseratRod rod(curvedLine(9), testProperties(), true);
    rod.setClampPose(CosseratRod::End::Goal, rod.clampPosition(CosseratRod::End::Goal) + Eigen::Vector3d(5.0, -3.0, 2.0),
                     rod.portFrame(CosseratRod::End::Goal) *
                         Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, 1.0, 0.2).normalized())));
    rod.setTwist(CosseratRod::End::Start, 0.3);
    const int clamp = rod.addNodeClamp(3, rod.state().positions[3] + Eigen::Vector3d(0.0, 2.0, 1.0), Eigen::Vector3d(1.0, 0.3, -0.2));
    rod.setNodeClampTwist(clamp, -0.5);
    rod.addNodeClamp(6, rod.state().positions[6], Eigen::Vector3d(0.2, 1.0, 0.4), ClampHold::Pivot);
    rod.addNodeLoad(NodeLoad{2, Eigen::Vector3d(1.0, -2.0, 0.5), Eigen::Vector3d(300.0, -200.0, 100.0)});
    rod.addNodeLoad(NodeLoad{9, Eigen::Vector3d(0.0, 0.0, -3.0), Eigen::Vector3d(-150.0, 50.0, 250.0)});
    rod.addNodeLoad(NodeLoad{0, Eigen::Vector3d::Zero(), Eigen::Vector3d(80.0, 0.0, 0.0)});
    rod.setGravity(Eigen::Vector3d(0.5, -1.0, -9.81));
    std::mt19937 random(5);
    for (int trial = 0; trial < 2; ++trial)
    {
        RodState state = randomState(rod, random, 3.0, 0.3);
        state.pivotAngles[0] += 0.4 * (trial + 1);
        checkDerivatives(rod, state);
    }
}

TEST(RodDerivatives, GradientAndHessianMatchForFreeEndsAndStraightRest)
{
    CosseratRod rod(curvedLine(6), testProperties(), false);
    rod.setClamped(CosseratRod::End::Goal, false);
    std::mt19937 random(11);
    checkDerivatives(rod, randomState(rod, random, 10.0, 0.5));
    rod.setClamped(CosseratRod::End::Start, false);
    checkDerivatives(rod, randomState(rod, random, 10.0, 0.5));
}

TEST(RodDerivatives, ElasticEnergyIsInvariantUnderRigidMotions)
{
    CosseratRod rod(curvedLine(12), testProperties(), true);
    rod.setClamped(CosseratRod::End::Start, false);
    rod.setClamped(CosseratRod::End::Goal, false);
    std::mt19937 random(3);
    const RodState state = randomState(rod, random, 10.0, 0.4);
    EnergyParts before;
    rod.energy(state, 1.0, &before);
    ASSERT_GT(before.elastic(), 1e-3);
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
    const Eigen::Vector3d shift(400.0, -1200.0, 2500.0);  // mm
    RodState moved = state;
    for (Eigen::Vector3d &p : moved.positions)
        p = turn * p + shift;
    for (Eigen::Quaterniond &q : moved.rotations)
        q = turn * q;
    EnergyParts after;
    rod.energy(moved, 1.0, &after);
    EXPECT_NEAR(after.stretchShear, before.stretchShear, 1e-12 * before.elastic());
    EXPECT_NEAR(after.bendTwist, before.bendTwist, 1e-12 * before.elastic());
    // Gravity is not invariant: it sees the shift.
    EXPECT_GT(std::abs(after.gravity - before.gravity), 1.0);
}
