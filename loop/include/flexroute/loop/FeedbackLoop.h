#ifndef FLEXROUTE_LOOP_FEEDBACKLOOP_H
#define FLEXROUTE_LOOP_FEEDBACKLOOP_H

#include <atomic>
#include <functional>

#include "flexroute/loop/LoopOptions.h"
#include "flexroute/loop/RoutingLoopResult.h"
#include "flexroute/scenarios/Scenario.h"
#include "flexroute/scenarios/World.h"

namespace flexroute
{
    /** \brief Progress of the routing loop (the loop never prints). */
    struct LoopProgress
    {
        const char *phase{""};  ///< "route", "refine", "feedback", "done"
        int iteration{0};
        LoopWeights weights;
        double elapsed{0.0};    ///< [s] since the loop started
    };

    /** \brief Receives progress; called from the calling thread. */
    using LoopProgressCallback = std::function<void(const LoopProgress &)>;

    /** \brief The closed routing loop of Hermansson et al. (2016), Fig. 2 with Algorithm 2 (§4.4).

        1. NominalRouter with the scenario's routing settings and the current weights (w_L, w_φ, w_N)
           finds the nominal route q0 in \e world.
        2. The route becomes a clamped CosseratRod (scenario.refinement.elements elements, the
           component's material, preformed as the component says, gravity scenario.refinement.gravity,
           contact with \e world's exact closest-point queries), and LocalRefiner tunes λ and the two
           port twists with Nelder–Mead or Ipopt (scenario.refinement.optimizer), gravity ramped,
           φ = World::clearanceCost as in routing.
        3. Algorithm 2: if r < r_min somewhere, w_r += ε and w_L = max(0, w_L − ε); else if the
           component touches (W^C > 0 or min clearance < 0), w_φ += ε; else q* is acceptable. With
           revised weights the loop goes back to 1, until acceptable, an incremented weight exceeds
           options.weightLimit (then the last pass stands) or scenario.refinement.feedbackIterations
           updates were made.

        Without a refinement block, with `enabled: false`, without a material or when the rod would
        need more than options.refineMemoryLimit (refinementMemoryEstimate), only step 1 runs and the
        status is NominalOnly with a message saying why.

        Limits: \e cancel (may be null) reaches the router and the refiner down to every Newton
        iteration of the inner solves, so a raised flag ends the call within one iteration
        (status Cancelled; the result is then not meant to be used). When options.refineTimeLimit
        (over all refinements of the call) runs out, the refinement under way returns the best
        full-gravity configuration it has evaluated, no further feedback pass starts, and the status
        is TimeLimit with a message naming the pass and gravity stage and whether the reported
        configuration is acceptable; if not even the start design's equilibrium was found, the
        previous pass stands or, in the first pass, the nominal route only (refined = false).
        The router runs with options.threads (its R³ sweep). Deterministic, except where a time limit
        cuts a computation short.
        \throws InvalidArgument if the options are invalid, ScenarioError/InvalidArgument as the
        router, rod and refiner constructors for bad settings. */
    RoutingLoopResult runRoutingLoop(const Scenario &scenario, const World &world, const LoopOptions &options = {},
                                     const std::atomic<bool> *cancel = nullptr,
                                     const LoopProgressCallback &progress = {});
}  // namespace flexroute

#endif
