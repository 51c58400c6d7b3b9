#ifndef FLEXROUTE_STATESPACE_POSESTATESPACE_H
#define FLEXROUTE_STATESPACE_POSESTATESPACE_H

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <Eigen/Core>

#include "flexroute/geometry/Pose.h"
#include "flexroute/statespace/S2StateSpace.h"

namespace flexroute
{
    /** \brief R³×S²: a position [mm] and a unit tangent direction, as an OMPL compound space.

        Subspace 0 is a RealVectorStateSpace(3) (the position, bounded by setBounds()), subspace 1 an
        S2StateSpace (the direction). The distance is OMPL's weighted sum |Δp| + w·angle with the
        direction weight w [mm per radian] given at construction. The default projection is the
        position (3D), with cell sizes of 1/20 of the bounds' extent per axis, so that KPIECE, SBL
        and ProjEST run. Passes StateSpace::sanityChecks() with default flags once bounded. */
    class PoseStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        /** \brief A pose state: position() and direction() views of the two components. */
        class StateType : public ompl::base::CompoundState
        {
        public:
            const ompl::base::RealVectorStateSpace::StateType &position() const
            {
                return *as<ompl::base::RealVectorStateSpace::StateType>(0);
            }
            ompl::base::RealVectorStateSpace::StateType &position()
            {
                return *as<ompl::base::RealVectorStateSpace::StateType>(0);
            }
            const S2StateSpace::StateType &direction() const
            {
                return *as<S2StateSpace::StateType>(1);
            }
            S2StateSpace::StateType &direction()
            {
                return *as<S2StateSpace::StateType>(1);
            }
        };

        /** \brief An unbounded R³×S² (call setBounds() before planning or sampling).
            \throws InvalidArgument if \e directionWeight is negative or not finite. */
        explicit PoseStateSpace(double directionWeight = 1.0);
        ~PoseStateSpace() override = default;

        /** \brief Bounds of the position part. \throws ompl::Exception on a bounds of wrong dimension
            or with low > high. */
        void setBounds(const ompl::base::RealVectorBounds &bounds);
        /** \brief Bounds of the position part as the box [low, high]. \throws InvalidArgument if a
            coordinate is not finite or low > high (the message names the axis). */
        void setBounds(const Eigen::Vector3d &low, const Eigen::Vector3d &high);
        const ompl::base::RealVectorBounds &getBounds() const;

        /** \brief The pose stored in \e state (direction as stored, not re-normalised). */
        static Pose getPose(const ompl::base::State *state);
        /** \brief Stores \e position and \e direction / |direction| in \e state.
            \throws InvalidArgument naming the value if the position is not finite or the direction
            is not finite or (near) zero. */
        static void setPose(ompl::base::State *state, const Eigen::Vector3d &position,
                            const Eigen::Vector3d &direction);
        /** \brief Stores \e pose (its direction normalised). \throws InvalidArgument as above. */
        static void setPose(ompl::base::State *state, const Pose &pose)
        {
            setPose(state, pose.position, pose.direction);
        }

        ompl::base::State *allocState() const override;
        void freeState(ompl::base::State *state) const override;

        /** \brief Registers the position projection as the default projection. */
        void registerProjections() override;
    };
}  // namespace flexroute

#endif
