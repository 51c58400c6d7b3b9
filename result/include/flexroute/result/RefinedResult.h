#ifndef FLEXROUTE_RESULT_REFINEDRESULT_H
#define FLEXROUTE_RESULT_REFINEDRESULT_H

#include <optional>
#include <string>
#include <vector>

#include "flexroute/common/Constants.h"
#include "flexroute/loop/RoutingLoopResult.h"
#include "flexroute/result/ConfigurationSample.h"
#include "flexroute/result/LoopIterationRecord.h"

namespace flexroute
{
    /** \brief The `refined` part of a component's result: the component in static equilibrium under
        gravity after local refinement and feedback (q*), and how the loop got there.

        Every real figure is +inf where route.json holds null (a straight rod's bend radius, clearance
        without obstacles). */
    struct RefinedResult
    {
        /** \brief `design`: the refined design variables. */
        struct Design
        {
            double lengthScale{1.0};  ///< λ
            double twistStart{0.0};   ///< [rad]
            double twistGoal{0.0};    ///< [rad]
        };

        /** \brief The figures of one equilibrium shape (q* at the top level, q in `before`). */
        struct Figures
        {
            double length{0.0};             ///< deformed centre-line length [mm]
            double minBendRadius{kInfinity};///< [mm]
            double minClearance{kInfinity}; ///< [mm]
            double contactEnergy{0.0};      ///< W^C [J]
            bool feasible{false};           ///< no sample in contact and r >= r_min everywhere
        };

        Design design;
        Figures figures;                          ///< of q*
        int feedbackIterations{0};                ///< feedback updates applied
        std::vector<ConfigurationSample> samples; ///< of q*, with curvature
        // The extra keys of flexroute. A file from another tool need not hold them: read as these
        // defaults then (weights as absent, since the verifier then judges the cost with the scenario's).
        std::string status;     ///< the loop's: "accepted", "not_accepted", "time_limit"
        std::string message;
        std::string optimizer;  ///< "nelder-mead" or "ipopt"
        double objective{kInfinity};  ///< the refinement objective of q*
        std::optional<LoopWeights> weights;  ///< of the final pass (always written by flexroute)
        Figures before;         ///< of q, the final route sagging at the start design
        std::vector<LoopIterationRecord> iterations;  ///< one record per pass
    };
}  // namespace flexroute

#endif
