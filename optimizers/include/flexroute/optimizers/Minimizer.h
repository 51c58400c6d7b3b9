#ifndef FLEXROUTE_OPTIMIZERS_MINIMIZER_H
#define FLEXROUTE_OPTIMIZERS_MINIMIZER_H

#include <string>

#include "flexroute/optimizers/MinimizationProblem.h"
#include "flexroute/optimizers/MinimizerResult.h"

namespace flexroute
{
    /** \brief An outer optimiser over a few bounded design variables (paper §4.3): NelderMead or
        IpoptMinimizer. Implementations are deterministic: the same problem gives the same result bit
        for bit. */
    class Minimizer
    {
    public:
        virtual ~Minimizer() = default;

        /** \brief Minimises \e problem from problem.start. Optimisers without constraint support ignore
            the constraints (the caller then penalises them in f).
            \throws InvalidArgument if the problem is invalid (MinimizationProblem::validate()). */
        virtual MinimizerResult minimize(const MinimizationProblem &problem) = 0;

        /** \brief True when g(x) >= 0 is honoured as a constraint. */
        virtual bool supportsConstraints() const = 0;

        /** \brief A short name ("nelder-mead", "ipopt"). */
        virtual std::string name() const = 0;
    };
}  // namespace flexroute

#endif
