#ifndef FLEXROUTE_REFINEMENT_REFINEMENTRESULT_H
#define FLEXROUTE_REFINEMENT_REFINEMENTRESULT_H

#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexroute/optimizers/MinimizerResult.h"
#include "flexroute/rod/RodResults.h"
#include "flexroute/rod/RodState.h"
#include "flexroute/common/StopToken.h"

namespace flexroute
{
    /** \brief The terms of the refinement objective (paper Eq. 23) of one configuration [mm-based]. */
    struct ObjectiveParts
    {
        double length{0.0};             ///< Σ ds_i, deformed centre-line length [mm]
        double clearanceIntegral{0.0};  ///< Σ φ(p_i) ds_i [mm]
        double bendViolation{0.0};      ///< Σ min(0, r_i − r_min)² ds_i [mm³]
    };

    /** \brief A deformed configuration with its design values and the figures the refinement judges. */
    struct RefinedConfiguration
    {
        Eigen::VectorXd x;              ///< design values (λ, twist Q_S, twist Q_G, ...)
        double f{0.0};                  ///< objective at full gravity (+inf if the solve failed)
        bool converged{false};          ///< the inner solve converged
        RodState state;                 ///< the rod's configuration (mm)
        RodResults results;             ///< per node: positions, curvature, clearance (mm)
        ObjectiveParts parts;
        double minClearance{0.0};       ///< [mm]
        double minBendRadius{0.0};      ///< [mm]
        double contactEnergy{0.0};      ///< W^C [J]
        bool feasible{false};           ///< converged, minClearance >= 0 and minBendRadius >= r_min
    };

    /** \brief One optimiser run of the gravity ramp. */
    struct RefinementStage
    {
        double gravityFactor{1.0};
        MinimizerResult minimizer;
    };

    /** \brief What LocalRefiner::refine returns: q (before, at the start design) and q* (after). */
    struct RefinementResult
    {
        std::string optimizer;                 ///< Minimizer::name()
        RefinedConfiguration before;           ///< q: the start design at full gravity
        RefinedConfiguration after;            ///< q*: the refined design at full gravity
        std::vector<RefinementStage> stages;   ///< gravity ramp, last = full gravity (fewer when stopped)
        /** None when every stage ran; Cancelled / TimeLimit when refine() was stopped early (then
            \e after is the best full-gravity configuration evaluated before the stop). */
        StopReason stopReason{StopReason::None};
        int evaluations{0};                    ///< objective evaluations requested by the optimisers
        int innerSolves{0};                    ///< equilibrium solves (cached repeats excluded)
        int failedSolves{0};                   ///< inner solves that did not converge
        double seconds{0.0};                   ///< wall time of refine()
    };
}  // namespace flexroute

#endif
