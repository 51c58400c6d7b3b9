#include "flexroute/optimizers/BoxBounds.h"

#include <cmath>
#include <string>
#include <utility>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        std::string variable(int i, const char *what, double value)
        {
            return "BoxBounds: variable " + std::to_string(i) + " " + what + " " + formatNumber(value);
        }
    }  // namespace

    BoxBounds::BoxBounds(Eigen::VectorXd lower, Eigen::VectorXd upper, Eigen::VectorXd scale)
      : lower_(std::move(lower)), upper_(std::move(upper)), scale_(std::move(scale))
    {
        if (upper_.size() != lower_.size() || scale_.size() != lower_.size())
            throw InvalidArgument("BoxBounds: sizes differ (lower " + std::to_string(lower_.size()) + ", upper " +
                                  std::to_string(upper_.size()) + ", scale " + std::to_string(scale_.size()) + ")");
        for (int i = 0; i < size(); ++i)
        {
            if (!std::isfinite(lower_[i]))
                throw InvalidArgument(variable(i, "has a non-finite lower bound", lower_[i]));
            if (!std::isfinite(upper_[i]))
                throw InvalidArgument(variable(i, "has a non-finite upper bound", upper_[i]));
            if (lower_[i] > upper_[i])
                throw InvalidArgument(variable(i, "has lower bound above upper bound", lower_[i]) + " > " +
                                      formatNumber(upper_[i]));
            if (!(scale_[i] > 0.0) || !std::isfinite(scale_[i]))
                throw InvalidArgument(variable(i, "needs a finite scale > 0, got", scale_[i]));
        }
    }

    void BoxBounds::checkPoint(const Eigen::VectorXd &x, const char *what) const
    {
        if (x.size() != size())
            throw InvalidArgument(std::string("BoxBounds: ") + what + " has " + std::to_string(x.size()) +
                                  " components, expected " + std::to_string(size()));
        for (int i = 0; i < size(); ++i)
            if (!std::isfinite(x[i]))
                throw InvalidArgument(std::string("BoxBounds: ") + what + " component " + std::to_string(i) +
                                      " is not finite: " + formatNumber(x[i]));
    }

    Eigen::VectorXd BoxBounds::project(const Eigen::VectorXd &x) const
    {
        if (x.size() != size())
            throw InvalidArgument("BoxBounds::project: point has " + std::to_string(x.size()) +
                                  " components, expected " + std::to_string(size()));
        return x.cwiseMax(lower_).cwiseMin(upper_);
    }

    bool BoxBounds::contains(const Eigen::VectorXd &x) const
    {
        return x.size() == size() && (x.array() >= lower_.array()).all() && (x.array() <= upper_.array()).all();
    }

    Eigen::VectorXd BoxBounds::toScaled(const Eigen::VectorXd &x) const { return x.cwiseQuotient(scale_); }

    Eigen::VectorXd BoxBounds::fromScaled(const Eigen::VectorXd &z) const { return z.cwiseProduct(scale_); }
}  // namespace flexroute
