#ifndef FLEXROUTE_ROD_SOLVEREPORT_H
#define FLEXROUTE_ROD_SOLVEREPORT_H

#include <string>

#include "flexroute/common/StopToken.h"
#include "flexroute/rod/RodResults.h"

namespace flexroute
{
    /** \brief How an equilibrium solve ended. */
    enum class SolveStatus
    {
        Converged,          ///< residual below the tolerance at full load
        MaxIterations,      ///< the iteration budget ran out
        LineSearchFailed,   ///< no acceptable step along a descent direction
        ContinuationFailed, ///< the load increment fell below its minimum
        Stopped             ///< the StopToken asked to stop (SolveReport::stopReason says why)
    };

    /** \brief What an EquilibriumSolver call did. On failure the rod keeps the last converged
        (finite) state and \e energy / \e residual describe that state. */
    struct SolveReport
    {
        SolveStatus status{SolveStatus::MaxIterations};
        StopReason stopReason{StopReason::None};  ///< Cancelled or TimeLimit when status is Stopped, else None
        bool warmStart{false};       ///< started from the rod's state (no continuation)
        int iterations{0};           ///< Newton steps over all stages
        int stages{0};               ///< gravity-continuation stages solved
        int factorizations{0};       ///< numeric LDLT factorisations (shift retries included)
        int shifts{0};               ///< Newton steps that needed a diagonal shift
        double loadFactor{0.0};      ///< gravity fraction of the returned state
        double residual{0.0};        ///< relative gradient norm of the returned state
        EnergyParts energy;          ///< energy of the returned state at \e loadFactor [N mm]
        double assemblySeconds{0.0}; ///< energy + gradient + Hessian assembly (contact queries included)
        double lineSearchSeconds{0.0};  ///< energy-only evaluations of the line search (contact included)
        double factorSeconds{0.0};   ///< LDLT factorisation and solve
        double contactSeconds{0.0};  ///< contact queries (part of the two evaluation times above)
        double totalSeconds{0.0};
        std::string message;         ///< one line on how it ended

        /** \brief True when status is Converged. */
        bool converged() const { return status == SolveStatus::Converged; }

        /** \brief True when the solve was stopped by its StopToken (status Stopped). */
        bool stopped() const { return status == SolveStatus::Stopped; }
    };

    /** \brief "converged", "max_iterations", "line_search_failed", "continuation_failed" or "stopped". */
    const char *toString(SolveStatus status);
}  // namespace flexroute

#endif
