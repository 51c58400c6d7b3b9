#include "flexroute/statespace/PoseStateSpace.h"

#include <cmath>
#include <memory>
#include <string>

#include <ompl/base/ProjectionEvaluator.h>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        const char *const kAxisNames[3] = {"x", "y", "z"};

        /** Projects a pose state onto its position; cells are 1/20 of the bounds' extent. */
        class PositionProjection : public ompl::base::ProjectionEvaluator
        {
        public:
            explicit PositionProjection(const PoseStateSpace *space) : ProjectionEvaluator(space), pose_(space)
            {
            }

            unsigned int getDimension() const override
            {
                return 3;
            }

            void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
            {
                const double *p = state->as<PoseStateSpace::StateType>()->position().values;
                projection << p[0], p[1], p[2];
            }

            void defaultCellSizes() override
            {
                const ompl::base::RealVectorBounds &bounds = pose_->getBounds();
                bounds_ = bounds;
                cellSizes_.resize(3);
                for (unsigned int i = 0; i < 3; ++i)
                {
                    const double extent = bounds.high[i] - bounds.low[i];
                    cellSizes_[i] = std::isfinite(extent) && extent > 0.0 ? extent / 20.0 : 1.0;
                }
            }

        private:
            const PoseStateSpace *pose_;
        };
    }  // namespace

    PoseStateSpace::PoseStateSpace(double directionWeight)
    {
        if (!std::isfinite(directionWeight) || directionWeight < 0.0)
            throw InvalidArgument("PoseStateSpace: direction weight must be finite and >= 0, got " +
                                  formatNumber(directionWeight));
        setName("Pose" + getName());
        type_ = ompl::base::STATE_SPACE_TYPE_COUNT + 2;
        addSubspace(std::make_shared<ompl::base::RealVectorStateSpace>(3), 1.0);
        addSubspace(std::make_shared<S2StateSpace>(), directionWeight);
        lock();
    }

    void PoseStateSpace::setBounds(const ompl::base::RealVectorBounds &bounds)
    {
        as<ompl::base::RealVectorStateSpace>(0)->setBounds(bounds);
    }

    void PoseStateSpace::setBounds(const Eigen::Vector3d &low, const Eigen::Vector3d &high)
    {
        ompl::base::RealVectorBounds bounds(3);
        for (int i = 0; i < 3; ++i)
        {
            if (!std::isfinite(low[i]) || !std::isfinite(high[i]) || low[i] > high[i])
                throw InvalidArgument(std::string("PoseStateSpace: bounds on ") + kAxisNames[i] +
                                      " must be finite with low <= high, got [" + formatNumber(low[i]) + ", " +
                                      formatNumber(high[i]) + "]");
            bounds.setLow(i, low[i]);
            bounds.setHigh(i, high[i]);
        }
        setBounds(bounds);
    }

    const ompl::base::RealVectorBounds &PoseStateSpace::getBounds() const
    {
        return as<ompl::base::RealVectorStateSpace>(0)->getBounds();
    }

    Pose PoseStateSpace::getPose(const ompl::base::State *state)
    {
        const auto *pose = state->as<StateType>();
        const double *p = pose->position().values;
        Pose result;
        result.position = Eigen::Vector3d(p[0], p[1], p[2]);
        result.direction = pose->direction().vector();
        return result;
    }

    void PoseStateSpace::setPose(ompl::base::State *state, const Eigen::Vector3d &position,
                                 const Eigen::Vector3d &direction)
    {
        requireFinite(position, "pose position");
        auto *pose = state->as<StateType>();
        pose->direction().set(direction);
        double *p = pose->position().values;
        p[0] = position.x();
        p[1] = position.y();
        p[2] = position.z();
    }

    ompl::base::State *PoseStateSpace::allocState() const
    {
        auto *state = new StateType();
        allocStateComponents(state);
        return state;
    }

    void PoseStateSpace::freeState(ompl::base::State *state) const
    {
        CompoundStateSpace::freeState(state);
    }

    void PoseStateSpace::registerProjections()
    {
        registerDefaultProjection(std::make_shared<PositionProjection>(this));
    }
}  // namespace flexroute
