#include "flexroute/optimizers/MinimizationProblem.h"

#include <string>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    void MinimizationProblem::validate() const
    {
        if (!objective)
            throw InvalidArgument("MinimizationProblem: objective is missing");
        if (bounds.size() == 0)
            throw InvalidArgument("MinimizationProblem: no design variables");
        bounds.checkPoint(start, "start");
        if (constraintCount < 0)
            throw InvalidArgument("MinimizationProblem: constraintCount must be >= 0, got " +
                                  std::to_string(constraintCount));
        if (constraintCount > 0 && !constraints)
            throw InvalidArgument("MinimizationProblem: constraintCount " + std::to_string(constraintCount) +
                                  " but no constraint function");
    }
}  // namespace flexroute
