#include "flexroute/statespace/S2StateSpace.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <ostream>

#include <Eigen/Geometry>
#include <ompl/base/ProjectionEvaluator.h>

#include "flexroute/common/Constants.h"
#include "flexroute/geometry/Pose.h"

namespace flexroute
{
    namespace
    {
        // Below this |component of b orthogonal to a| the great circle through a and b is not unique.
        constexpr double kDegenerateSine = 1e-12;

        using StateType = S2StateSpace::StateType;

        const StateType *asS2(const ompl::base::State *state)
        {
            return static_cast<const StateType *>(state);
        }

        StateType *asS2(ompl::base::State *state)
        {
            return static_cast<StateType *>(state);
        }

        void store(ompl::base::State *state, const Eigen::Vector3d &v)
        {
            double *values = asS2(state)->values;
            values[0] = v.x();
            values[1] = v.y();
            values[2] = v.z();
        }

        /** Projects an S² state onto its three coordinates. */
        class S2CoordinateProjection : public ompl::base::ProjectionEvaluator
        {
        public:
            explicit S2CoordinateProjection(const ompl::base::StateSpace *space) : ProjectionEvaluator(space)
            {
            }

            unsigned int getDimension() const override
            {
                return 3;
            }

            void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
            {
                const double *values = asS2(state)->values;
                projection << values[0], values[1], values[2];
            }

            void defaultCellSizes() override
            {
                cellSizes_.assign(3, 0.2);
                bounds_.resize(3);
                bounds_.setLow(-1.0);
                bounds_.setHigh(1.0);
            }
        };
    }  // namespace

    // ---------------------------------------------------------------- StateType

    void S2StateSpace::StateType::set(const Eigen::Vector3d &direction)
    {
        const Eigen::Vector3d unit = normalizedDirection(direction, "S2 state direction");
        values[0] = unit.x();
        values[1] = unit.y();
        values[2] = unit.z();
    }

    // ---------------------------------------------------------------- sampler

    S2StateSampler::S2StateSampler(const ompl::base::StateSpace *space) : StateSampler(space)
    {
    }

    void S2StateSampler::sampleUniform(ompl::base::State *state)
    {
        Eigen::Vector3d v;
        do
            v = Eigen::Vector3d(rng_.gaussian01(), rng_.gaussian01(), rng_.gaussian01());
        while (v.squaredNorm() < 1e-24);
        store(state, v.normalized());
    }

    void S2StateSampler::sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance)
    {
        const Eigen::Vector3d centre = asS2(near)->vector();
        const double radius = std::clamp(std::isnan(distance) ? 0.0 : distance, 0.0, kPi);
        // Equal-area: the cosine of the polar angle is uniform in [cos radius, 1].
        const double cosPolar = 1.0 - rng_.uniform01() * (1.0 - std::cos(radius));
        const double sinPolar = std::sqrt(std::max(0.0, 1.0 - cosPolar * cosPolar));
        const double azimuth = rng_.uniformReal(-kPi, kPi);
        const Eigen::Vector3d e1 = S2StateSpace::orthogonalUnit(centre);
        const Eigen::Vector3d e2 = centre.cross(e1);
        const Eigen::Vector3d v =
            cosPolar * centre + sinPolar * (std::cos(azimuth) * e1 + std::sin(azimuth) * e2);
        store(state, v.normalized());
    }

    void S2StateSampler::sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev)
    {
        const Eigen::Vector3d centre = asS2(mean)->vector();
        const Eigen::Vector3d e1 = S2StateSpace::orthogonalUnit(centre);
        const Eigen::Vector3d e2 = centre.cross(e1);
        const Eigen::Vector3d tangent = rng_.gaussian(0.0, stdDev) * e1 + rng_.gaussian(0.0, stdDev) * e2;
        store(state, S2StateSpace::exponentialMap(centre, tangent));
    }

    // ---------------------------------------------------------------- space

    S2StateSpace::S2StateSpace()
    {
        setName("S2" + getName());
        type_ = ompl::base::STATE_SPACE_TYPE_COUNT + 1;
    }

    unsigned int S2StateSpace::getDimension() const
    {
        return 2;
    }

    double S2StateSpace::getMaximumExtent() const
    {
        return kPi;
    }

    double S2StateSpace::getMeasure() const
    {
        return 4.0 * kPi;
    }

    void S2StateSpace::enforceBounds(ompl::base::State *state) const
    {
        if (satisfiesBounds(state))
            return;
        asS2(state)->set(asS2(state)->vector());
    }

    bool S2StateSpace::satisfiesBounds(const ompl::base::State *state) const
    {
        const Eigen::Vector3d v = asS2(state)->vector();
        return v.allFinite() && std::abs(v.norm() - 1.0) <= kUnitTolerance;
    }

    void S2StateSpace::copyState(ompl::base::State *destination, const ompl::base::State *source) const
    {
        std::memcpy(asS2(destination)->values, asS2(source)->values, sizeof(StateType::values));
    }

    double S2StateSpace::distance(const ompl::base::State *state1, const ompl::base::State *state2) const
    {
        const Eigen::Vector3d a = asS2(state1)->vector();
        const Eigen::Vector3d b = asS2(state2)->vector();
        return std::atan2(a.cross(b).norm(), a.dot(b));
    }

    bool S2StateSpace::equalStates(const ompl::base::State *state1, const ompl::base::State *state2) const
    {
        const double *a = asS2(state1)->values;
        const double *b = asS2(state2)->values;
        for (int i = 0; i < 3; ++i)
            if (std::abs(a[i] - b[i]) > 2.0 * std::numeric_limits<double>::epsilon())
                return false;
        return true;
    }

    Eigen::Vector3d S2StateSpace::orthogonalUnit(const Eigen::Vector3d &a)
    {
        // The coordinate axis least aligned with a gives a well-conditioned orthogonal complement.
        int axis = 0;
        for (int i = 1; i < 3; ++i)
            if (std::abs(a[i]) < std::abs(a[axis]))
                axis = i;
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
        return (e - a.dot(e) * a).normalized();
    }

    Eigen::Vector3d S2StateSpace::exponentialMap(const Eigen::Vector3d &a, const Eigen::Vector3d &v)
    {
        const double angle = v.norm();
        if (!(angle > 0.0) || !std::isfinite(angle))
            return a;
        return (std::cos(angle) * a + std::sin(angle) * (v / angle)).normalized();
    }

    Eigen::Vector3d S2StateSpace::slerp(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double t)
    {
        const double cosine = a.dot(b);
        const double angle = std::atan2(a.cross(b).norm(), cosine);
        const Eigen::Vector3d perpendicular = b - cosine * a;
        const double sine = perpendicular.norm();
        Eigen::Vector3d towards;
        if (sine > kDegenerateSine)
            towards = perpendicular / sine;
        else if (cosine > 0.0)
            return ((1.0 - t) * a + t * b).normalized();  // (nearly) equal: the chord is the arc
        else
            towards = orthogonalUnit(a);  // antipodal: every great circle through a is shortest
        return (std::cos(t * angle) * a + std::sin(t * angle) * towards).normalized();
    }

    void S2StateSpace::interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                                   ompl::base::State *state) const
    {
        if (t == 0.0)
        {
            copyState(state, from);
            return;
        }
        if (t == 1.0)
        {
            copyState(state, to);
            return;
        }
        // Read both inputs before writing: state may alias from or to.
        const Eigen::Vector3d a = asS2(from)->vector();
        const Eigen::Vector3d b = asS2(to)->vector();
        store(state, slerp(a, b, t));
    }

    unsigned int S2StateSpace::getSerializationLength() const
    {
        return sizeof(StateType::values);
    }

    void S2StateSpace::serialize(void *serialization, const ompl::base::State *state) const
    {
        std::memcpy(serialization, asS2(state)->values, sizeof(StateType::values));
    }

    void S2StateSpace::deserialize(ompl::base::State *state, const void *serialization) const
    {
        std::memcpy(asS2(state)->values, serialization, sizeof(StateType::values));
    }

    double *S2StateSpace::getValueAddressAtIndex(ompl::base::State *state, unsigned int index) const
    {
        return index < 3 ? &asS2(state)->values[index] : nullptr;
    }

    ompl::base::StateSamplerPtr S2StateSpace::allocDefaultStateSampler() const
    {
        return std::make_shared<S2StateSampler>(this);
    }

    ompl::base::State *S2StateSpace::allocState() const
    {
        return new StateType();
    }

    void S2StateSpace::freeState(ompl::base::State *state) const
    {
        delete asS2(state);
    }

    void S2StateSpace::registerProjections()
    {
        registerDefaultProjection(std::make_shared<S2CoordinateProjection>(this));
    }

    void S2StateSpace::printState(const ompl::base::State *state, std::ostream &out) const
    {
        out << "S2State [";
        if (state != nullptr)
        {
            const double *values = asS2(state)->values;
            out << values[0] << ' ' << values[1] << ' ' << values[2];
        }
        else
            out << "nullptr";
        out << ']' << std::endl;
    }

    void S2StateSpace::printSettings(std::ostream &out) const
    {
        out << "S2 state space '" << getName() << "' (unit 3-vectors, great-circle distance)" << std::endl;
    }
}  // namespace flexroute
