#ifndef FLEXROUTE_SCENARIOS_REFINEMENTSETTINGS_H
#define FLEXROUTE_SCENARIOS_REFINEMENTSETTINGS_H

#include <Eigen/Core>

namespace flexroute
{
    /** \brief `refinement.optimizer`. */
    enum class RefinementOptimizer
    {
        NelderMead,
        Ipopt
    };

    /** \brief `refinement:` with the project's defaults. */
    struct RefinementSettings
    {
        bool enabled{true};
        Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< [m/s²]
        RefinementOptimizer optimizer{RefinementOptimizer::NelderMead};
        int elements{100};
        int feedbackIterations{10};
        double epsilon{0.1};
    };
}  // namespace flexroute

#endif
