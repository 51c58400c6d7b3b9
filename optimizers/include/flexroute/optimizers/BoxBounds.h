#ifndef FLEXROUTE_OPTIMIZERS_BOXBOUNDS_H
#define FLEXROUTE_OPTIMIZERS_BOXBOUNDS_H

#include <Eigen/Core>

namespace flexroute
{
    /** \brief The design-variable box of an outer optimiser: per variable a lower and an upper bound
        and a scale (a change of the variable the objective is about equally sensitive to, e.g. 0.05
        for a length scale λ, π/4 for a twist). The optimisers work in scaled variables z = x / scale. */
    class BoxBounds
    {
    public:
        /** \brief An empty box (no variables). */
        BoxBounds() = default;

        /** \brief \throws InvalidArgument if the sizes differ, a value is not finite, lower > upper or a
            scale is not > 0 (the message names the variable index and value). */
        BoxBounds(Eigen::VectorXd lower, Eigen::VectorXd upper, Eigen::VectorXd scale);

        /** \brief Number of design variables. */
        int size() const { return static_cast<int>(lower_.size()); }

        const Eigen::VectorXd &lower() const { return lower_; }
        const Eigen::VectorXd &upper() const { return upper_; }
        const Eigen::VectorXd &scale() const { return scale_; }

        /** \brief \e x clamped component-wise into the box. \throws InvalidArgument on a size mismatch. */
        Eigen::VectorXd project(const Eigen::VectorXd &x) const;

        /** \brief True when every component of \e x lies in its interval (sizes must match). */
        bool contains(const Eigen::VectorXd &x) const;

        /** \brief z = x / scale. */
        Eigen::VectorXd toScaled(const Eigen::VectorXd &x) const;
        /** \brief x = z · scale. */
        Eigen::VectorXd fromScaled(const Eigen::VectorXd &z) const;

        /** \brief \throws InvalidArgument unless \e x has size() finite components (\e what names it). */
        void checkPoint(const Eigen::VectorXd &x, const char *what) const;

    private:
        Eigen::VectorXd lower_;
        Eigen::VectorXd upper_;
        Eigen::VectorXd scale_;
    };
}  // namespace flexroute

#endif
