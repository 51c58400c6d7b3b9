#ifndef FLEXROUTE_STATESPACE_S2STATESPACE_H
#define FLEXROUTE_STATESPACE_S2STATESPACE_H

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

#include <Eigen/Core>

namespace flexroute
{
    /** \brief Samples the unit sphere S²: uniformly, uniformly in a spherical cap, and Gaussian in
        the tangent plane (wrapped onto the sphere by the exponential map). */
    class S2StateSampler : public ompl::base::StateSampler
    {
    public:
        /** \brief A sampler for \e space, which must be an S2StateSpace. */
        explicit S2StateSampler(const ompl::base::StateSpace *space);

        /** \brief A direction uniformly distributed on S² (a normalised 3D standard normal vector). */
        void sampleUniform(ompl::base::State *state) override;

        /** \brief A direction uniformly distributed (by area) in the spherical cap of angular radius
            \e distance (clamped to [0, π]) around \e near. \e state may alias \e near. */
        void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;

        /** \brief \e mean moved along a great circle by the length of a 2D tangent-plane Gaussian
            vector with standard deviation \e stdDev per axis (exponential map). \e state may alias
            \e mean. */
        void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;
    };

    /** \brief The unit sphere S² of tangent directions as an OMPL leaf state space.

        A state is a unit 3-vector (x, y, z); its dimension is 2. The distance is the great-circle
        angle atan2(|a×b|, a·b) in [0, π] (well conditioned for every pair), interpolation is slerp
        along the shorter great circle. The space is a metric space with geodesic interpolation and
        passes StateSpace::sanityChecks() with default flags.

        "Bounds" are the unit-norm constraint: satisfiesBounds() accepts |v| = 1 to 1e-9, and
        enforceBounds() normalises (leaving in-bounds states bit-for-bit unchanged). */
    class S2StateSpace : public ompl::base::StateSpace
    {
    public:
        /** \brief A unit 3-vector. The raw \e values may be written directly; call
            S2StateSpace::enforceBounds() afterwards, or use set(), which normalises. */
        class StateType : public ompl::base::State
        {
        public:
            double x() const { return values[0]; }
            double y() const { return values[1]; }
            double z() const { return values[2]; }

            /** \brief The stored vector (as stored: not re-normalised). */
            Eigen::Vector3d vector() const { return {values[0], values[1], values[2]}; }

            /** \brief Stores \e direction / |direction|.
                \throws InvalidArgument naming the vector if it is not finite or (near) zero. */
            void set(const Eigen::Vector3d &direction);

            /** \brief Stores the vector (x, y, z) normalised. \throws InvalidArgument as set(). */
            void setXYZ(double x, double y, double z) { set(Eigen::Vector3d(x, y, z)); }

            double values[3]{1.0, 0.0, 0.0};
        };

        /** \brief Tolerance on | |v| - 1 | accepted by satisfiesBounds(). */
        static constexpr double kUnitTolerance = 1e-9;

        S2StateSpace();
        ~S2StateSpace() override = default;

        /** \brief 2 (S² is a 2-manifold although a state stores three values). */
        unsigned int getDimension() const override;
        /** \brief π, the largest great-circle distance. */
        double getMaximumExtent() const override;
        /** \brief 4π, the area of the unit sphere. */
        double getMeasure() const override;

        /** \brief Normalises the stored vector unless it already satisfies the bounds (then it is left
            untouched). \throws InvalidArgument naming the vector if it is not finite or (near) zero. */
        void enforceBounds(ompl::base::State *state) const override;
        /** \brief True when every value is finite and | |v| - 1 | <= kUnitTolerance. */
        bool satisfiesBounds(const ompl::base::State *state) const override;

        void copyState(ompl::base::State *destination, const ompl::base::State *source) const override;

        /** \brief Great-circle distance atan2(|a×b|, a·b) in [0, π]. */
        double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;

        /** \brief Component-wise equality to 2·DBL_EPSILON. */
        bool equalStates(const ompl::base::State *state1, const ompl::base::State *state2) const override;

        /** \brief Slerp from \e from to \e to: rotation of \e from by t·θ towards \e to in their common
            plane, θ = distance(from, to). t = 0 and t = 1 give the end states exactly. Antipodal pairs
            (no unique great circle) turn about a fixed deterministic axis orthogonal to \e from.
            \e state may alias \e from or \e to. */
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override;

        /** \brief Three doubles. */
        unsigned int getSerializationLength() const override;
        void serialize(void *serialization, const ompl::base::State *state) const override;
        void deserialize(ompl::base::State *state, const void *serialization) const override;

        /** \brief Address of x, y, z for index 0, 1, 2; nullptr otherwise. */
        double *getValueAddressAtIndex(ompl::base::State *state, unsigned int index) const override;

        ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
        ompl::base::State *allocState() const override;
        void freeState(ompl::base::State *state) const override;

        /** \brief Registers the default projection: the three coordinates of the vector. */
        void registerProjections() override;

        void printState(const ompl::base::State *state, std::ostream &out) const override;
        void printSettings(std::ostream &out) const override;

        /** \brief slerp on raw vectors (the kernel of interpolate()); \e a and \e b must be unit. */
        static Eigen::Vector3d slerp(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double t);

        /** \brief A unit vector orthogonal to unit \e a, chosen deterministically. */
        static Eigen::Vector3d orthogonalUnit(const Eigen::Vector3d &a);

        /** \brief \e a rotated by angle |v| along the great circle towards the tangent vector \e v
            (v ⟂ a): the exponential map of S² at a. */
        static Eigen::Vector3d exponentialMap(const Eigen::Vector3d &a, const Eigen::Vector3d &v);
    };
}  // namespace flexroute

#endif
