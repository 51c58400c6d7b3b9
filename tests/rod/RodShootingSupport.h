#ifndef FLEXROUTE_TESTS_ROD_RODSHOOTINGSUPPORT_H
#define FLEXROUTE_TESTS_ROD_RODSHOOTINGSUPPORT_H

// Independent references for the rod tests: the continuous static Cosserat (Reissner / Simo) rod as a
// boundary-value problem, solved by shooting (classical RK4 in arc length, Newton on the end
// conditions with a finite-difference Jacobian). Written here, not in the library: it shares no
// code or discretisation with CosseratRod (it integrates the continuum equations, SI units).

#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace flexroute::test
{
    /** Section and load of a straight (unstressed when straight) rod, SI units. */
    struct ShootingRod
    {
        double length{1.0};                                  // [m]
        double bending{1.0};                                 // EI [N m²]
        double torsion{1.0};                                 // GJ [N m²]
        double axial{1.0e9};                                 // EA [N]
        double shear{1.0e9};                                 // GA [N]
        Eigen::Vector3d load{Eigen::Vector3d::Zero()};       // distributed force per reference length [N/m]
        int steps{4000};                                     // RK4 steps over the length
    };

    /** Planar Reissner rod in the x–z plane, θ from x towards z: state (x, z, θ, n_x, n_z, m). Returns
        the state at every RK4 step (steps + 1 entries). */
    inline std::vector<Eigen::Matrix<double, 6, 1>> integratePlanar(const ShootingRod &rod,
                                                                    const Eigen::Matrix<double, 6, 1> &start)
    {
        using State = Eigen::Matrix<double, 6, 1>;
        const double qx = rod.load.x(), qz = rod.load.z();
        auto derivative = [&](const State &y) {
            const double c = std::cos(y[2]), s = std::sin(y[2]);
            const double axialForce = y[3] * c + y[4] * s;   // n · d3
            const double shearForce = -y[3] * s + y[4] * c;  // n · d1, d1 = (−sin θ, cos θ)
            const double stretch = 1.0 + axialForce / rod.axial;
            const double shear = shearForce / rod.shear;
            const double dx = stretch * c - shear * s;
            const double dz = stretch * s + shear * c;
            State d;
            d << dx, dz, y[5] / rod.bending, -qx, -qz, -(dx * y[4] - dz * y[3]);
            return d;
        };
        const double h = rod.length / rod.steps;
        std::vector<State> path{start};
        State y = start;
        for (int k = 0; k < rod.steps; ++k)
        {
            const State k1 = derivative(y);
            const State k2 = derivative(y + 0.5 * h * k1);
            const State k3 = derivative(y + 0.5 * h * k2);
            const State k4 = derivative(y + h * k3);
            y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            path.push_back(y);
        }
        return path;
    }

    /** 3D rod: state (r, quaternion of the frame [d1 d2 d3] as w x y z, n, m), all world frame except
        the quaternion; r' = R (e3 + C_Γ⁻¹ Rᵀ n), R' = R [C_Ω⁻¹ Rᵀ m]×, n' = −f, m' = −r' × n. */
    using SpatialState = Eigen::Matrix<double, 13, 1>;

    inline std::vector<SpatialState> integrateSpatial(const ShootingRod &rod, const SpatialState &start)
    {
        auto derivative = [&](const SpatialState &y) {
            const Eigen::Quaterniond q(y[3], y[4], y[5], y[6]);
            const Eigen::Matrix3d frame = q.normalized().toRotationMatrix();
            const Eigen::Vector3d n = y.segment<3>(7), m = y.segment<3>(10);
            const Eigen::Vector3d nb = frame.transpose() * n, mb = frame.transpose() * m;
            const Eigen::Vector3d strain(nb.x() / rod.shear, nb.y() / rod.shear, 1.0 + nb.z() / rod.axial);
            const Eigen::Vector3d curvature(mb.x() / rod.bending, mb.y() / rod.bending, mb.z() / rod.torsion);
            const Eigen::Vector3d dr = frame * strain;
            // q' = ½ q ⊗ (0, κ)
            const Eigen::Quaterniond dq = q * Eigen::Quaterniond(0.0, curvature.x(), curvature.y(), curvature.z());
            SpatialState d;
            d.segment<3>(0) = dr;
            d.segment<4>(3) << 0.5 * dq.w(), 0.5 * dq.x(), 0.5 * dq.y(), 0.5 * dq.z();
            d.segment<3>(7) = -rod.load;
            d.segment<3>(10) = -dr.cross(n);
            return d;
        };
        const double h = rod.length / rod.steps;
        std::vector<SpatialState> path{start};
        SpatialState y = start;
        for (int k = 0; k < rod.steps; ++k)
        {
            const SpatialState k1 = derivative(y);
            const SpatialState k2 = derivative(y + 0.5 * h * k1);
            const SpatialState k3 = derivative(y + 0.5 * h * k2);
            const SpatialState k4 = derivative(y + h * k3);
            y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            path.push_back(y);
        }
        return path;
    }

    /** Newton's method on F(x) = 0 with a central finite-difference Jacobian; returns |F| at the end. */
    template <int Size>
    double newtonSolve(const std::function<Eigen::Matrix<double, Size, 1>(const Eigen::Matrix<double, Size, 1> &)> &f,
                       Eigen::Matrix<double, Size, 1> &x, const Eigen::Matrix<double, Size, 1> &scale,
                       int iterations = 30)
    {
        using Vector = Eigen::Matrix<double, Size, 1>;
        Vector value = f(x);
        for (int it = 0; it < iterations && value.norm() > 1e-13; ++it)
        {
            Eigen::Matrix<double, Size, Size> jacobian;
            for (int k = 0; k < Size; ++k)
            {
                Vector step = Vector::Zero();
                step[k] = 1e-6 * scale[k];
                jacobian.col(k) = (f(x + step) - f(x - step)) / (2.0 * step[k]);
            }
            const Vector delta = jacobian.fullPivLu().solve(-value);
            // Halve a step that does not lower |F| (a damped Newton: robust from a rough guess).
            double alpha = 1.0;
            Vector trial = x + delta;
            Vector trialValue = f(trial);
            for (int k = 0; k < 30 && !(trialValue.norm() < value.norm()); ++k)
            {
                alpha *= 0.5;
                trial = x + alpha * delta;
                trialValue = f(trial);
            }
            x = trial;
            value = trialValue;
        }
        return value.norm();
    }

    /** The rotation vector taking frame \e a to frame \e b (body frame of a). */
    inline Eigen::Vector3d frameError(const Eigen::Quaterniond &a, const Eigen::Quaterniond &b)
    {
        Eigen::Quaterniond d = a.conjugate() * b;
        if (d.w() < 0.0)
            d.coeffs() = -d.coeffs();
        const Eigen::AngleAxisd angleAxis(d);
        return angleAxis.angle() * angleAxis.axis();
    }

    /** A frame [d1 d2 d3] with d3 = \e tangent (normalised) and d1 ⊥ d3 in the plane of d3 and \e up
        (orthogonalised), turned by \e roll about d3. */
    inline Eigen::Quaterniond frameAlong(const Eigen::Vector3d &tangent, const Eigen::Vector3d &up, double roll = 0.0)
    {
        const Eigen::Vector3d d3 = tangent.normalized();
        const Eigen::Vector3d d1 = (up - up.dot(d3) * d3).normalized();
        Eigen::Matrix3d frame;
        frame.col(0) = d1;
        frame.col(1) = d3.cross(d1);
        frame.col(2) = d3;
        return Eigen::Quaterniond(frame) * Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()));
    }

    /** The clamped–clamped 3D BVP: from \e startPosition / \e startFrame to \e endPosition / \e endFrame
        [m]; \e guess = (n(0), m(0)) is improved in place. Returns the path (steps + 1 states) and sets
        \e residual to the final |end conditions|. */
    inline std::vector<SpatialState> solveClampedSpatial(const ShootingRod &rod, const Eigen::Vector3d &startPosition,
                                                         const Eigen::Quaterniond &startFrame,
                                                         const Eigen::Vector3d &endPosition,
                                                         const Eigen::Quaterniond &endFrame,
                                                         Eigen::Matrix<double, 6, 1> &guess, double &residual)
    {
        using Vector6 = Eigen::Matrix<double, 6, 1>;
        auto startState = [&](const Vector6 &x) {
            SpatialState y;
            y.segment<3>(0) = startPosition;
            y.segment<4>(3) << startFrame.w(), startFrame.x(), startFrame.y(), startFrame.z();
            y.segment<3>(7) = x.head<3>();
            y.segment<3>(10) = x.tail<3>();
            return y;
        };
        auto endConditions = [&](const Vector6 &x) {
            const SpatialState end = integrateSpatial(rod, startState(x)).back();
            const Eigen::Quaterniond q(end[3], end[4], end[5], end[6]);
            Vector6 f;
            f.head<3>() = (end.head<3>() - endPosition) / rod.length;
            f.tail<3>() = frameError(q.normalized(), endFrame);
            return f;
        };
        Vector6 scale;
        const double force = rod.bending / (rod.length * rod.length) + rod.load.norm() * rod.length;
        scale << force, force, force, force * rod.length, force * rod.length, force * rod.length;
        residual = newtonSolve<6>(endConditions, guess, scale);
        return integrateSpatial(rod, startState(guess));
    }
}  // namespace flexroute::test

#endif
