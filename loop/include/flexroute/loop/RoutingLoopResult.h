#ifndef FLEXROUTE_LOOP_ROUTINGLOOPRESULT_H
#define FLEXROUTE_LOOP_ROUTINGLOOPRESULT_H

#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexroute/planners/RouterResult.h"
#include "flexroute/scenarios/Scenario.h"

namespace flexroute
{
    /** \brief How the routing loop ended: route.json's `refined.status` (docs/route.md). Cancelled and
        TimeLimit are the loop's ends by StopReason and spelled as toString(StopReason). */
    enum class LoopStatus
    {
        Accepted,       ///< the refined configuration is collision-free and within the bend limit
        NotAccepted,    ///< a weight passed the limit or the feedback budget ran out first; the last
                        ///< refined configuration is reported (not acceptable)
        NominalOnly,    ///< the route was found but refinement could not run (message says why)
        NoRoute,        ///< the router found no route (router.status says which kind)
        Cancelled,      ///< the cancellation flag was raised
        TimeLimit,      ///< LoopOptions::refineTimeLimit ran out: the best refined configuration found
                        ///< so far is reported (refined; message says whether it is acceptable), or
                        ///< the nominal route only when no equilibrium had been found yet (!refined)
        Simulated       ///< simulateRoute(): the equilibrium at a given design, no optimisation
    };

    /** \brief "accepted", "not_accepted", "nominal_only", "no_route", "cancelled", "time_limit",
        "simulated". */
    const char *toString(LoopStatus status);

    /** \brief One point of a clearance profile: arc length [mm] and surface clearance [mm]. */
    struct ProfilePoint
    {
        double s{0.0};
        double clearance{0.0};
    };

    /** \brief One centre-line sample of the refined configuration (mm, 1/mm). */
    struct RefinedSample
    {
        double s{0.0};                                         ///< deformed arc length [mm]
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};     ///< [mm]
        Eigen::Vector3d tangent{Eigen::Vector3d::UnitX()};     ///< unit
        double curvature{0.0};                                 ///< [1/mm]
        double clearance{0.0};                                 ///< surface clearance [mm]
    };

    /** \brief The component in equilibrium after refinement (or before, for q). */
    struct RefinedShape
    {
        double lengthScale{1.0};     ///< λ
        double twistStart{0.0};      ///< [rad] at Q_S
        double twistGoal{0.0};       ///< [rad] at Q_G
        double length{0.0};          ///< deformed centre-line length [mm]
        double minBendRadius{0.0};   ///< [mm] (+inf when straight)
        double minClearance{0.0};    ///< [mm]
        double contactEnergy{0.0};   ///< W^C [J]
        double objective{0.0};       ///< f of Eq. 23 (Nelder–Mead) or π (Ipopt) at full gravity
        bool converged{false};       ///< the equilibrium solve converged
        bool feasible{false};        ///< converged, min clearance >= 0 and r >= r_min everywhere (strict)
        std::vector<RefinedSample> samples;  ///< at most LoopOptions::sampleSpacing apart, both ends
        std::vector<ProfilePoint> nodeProfile; ///< clearance at the rod nodes (s = deformed arc length)
    };

    /** \brief The weights Algorithm 2 tunes. */
    struct LoopWeights
    {
        double length{1.0};     ///< w_L
        double clearance{0.0};  ///< w_φ
        double segments{0.0};   ///< w_N (routing only; not tuned)
        double bend{1.0};       ///< w_r (refinement only)
    };

    /** \brief What the feedback decided after an iteration. */
    enum class FeedbackAction
    {
        Accept,       ///< q* acceptable
        BendUpdate,   ///< bend limit violated: w_r += ε, w_L = max(0, w_L − ε)
        ContactUpdate,///< in contact: w_φ += ε
        Stop          ///< no refinement (nominal only, no route or cancelled)
    };

    /** \brief "accept", "bend", "contact", "stop". */
    const char *toString(FeedbackAction action);

    /** \brief One pass route → refine → judge. */
    struct LoopIteration
    {
        int index{0};                 ///< 0 = the first pass (before any feedback)
        LoopWeights weights;          ///< used in this pass
        RouterStatus routerStatus{RouterStatus::NoRoute};
        double nominalLength{0.0};    ///< [mm]
        double nominalCost{0.0};      ///< Eq. 12
        double nominalMinClearance{0.0}; ///< on the rod nodes of q0 [mm]
        double minClearance{0.0};     ///< of q* [mm]
        double minClearanceBefore{0.0}; ///< of q [mm]
        double minBendRadius{0.0};    ///< of q* [mm]
        double contactEnergy{0.0};    ///< W^C of q* [J]
        bool feasible{false};         ///< q* feasible (strict)
        bool acceptable{false};       ///< q* acceptable (with LoopOptions::bendRadiusSlack)
        bool keptStart{false};        ///< q* was rejected for the acceptable start design q
        double optimizerMinClearance{0.0}; ///< min clearance of the optimiser's own q* [mm]
        double objectiveBefore{0.0};  ///< refinement objective at the start design (full gravity)
        double optimizerObjective{0.0}; ///< refinement objective of the optimiser's own q*
        FeedbackAction action{FeedbackAction::Stop};
        int evaluations{0};           ///< objective evaluations of the refinement
        int innerSolves{0};           ///< equilibrium solves of the refinement
        double routeSeconds{0.0};
        double refineSeconds{0.0};
        std::vector<ProfilePoint> profile;  ///< clearance of q* at the rod nodes (Fig. 6f)
    };

    /** \brief Wall times of the loop [s]. */
    struct LoopTimings
    {
        double route{0.0};   ///< all NominalRouter solves
        double refine{0.0};  ///< all refinements
        double total{0.0};
    };

    /** \brief What runRoutingLoop returns. */
    struct RoutingLoopResult
    {
        LoopStatus status{LoopStatus::NoRoute};
        std::string message;
        std::string optimizer;          ///< "nelder-mead" or "ipopt" ("" without refinement)
        RouterResult router;            ///< the final nominal route q0 and its search statistics
        LoopWeights finalWeights;       ///< the weights of the final pass
        bool refined{false};            ///< refinement ran (before / after are meaningful)
        RefinedShape before;            ///< q: the final route sagging at the start design
        RefinedShape after;             ///< q*: after refinement (the `refined` part of route.json)
        std::vector<ProfilePoint> nominalProfile;  ///< q0 at the rod nodes' rest arc length (Fig. 6e)
        double minBendRadiusLimit{0.0}; ///< r_min [mm]
        int feedbackIterations{0};      ///< feedback updates applied (iterations.size() − 1 when refined)
        std::vector<LoopIteration> iterations;
        LoopTimings timings;
    };
}  // namespace flexroute

#endif
