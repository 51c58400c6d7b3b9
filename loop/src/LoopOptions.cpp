#include "flexroute/loop/LoopOptions.h"

#include <cmath>
#include <string>

#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        void require(bool ok, const char *field, double value)
        {
            if (!ok)
                throw InvalidArgument(std::string("LoopOptions::") + field + " out of range: " + std::to_string(value));
        }
    }  // namespace

    void LoopOptions::validate() const
    {
        require(std::isfinite(bendWeight) && bendWeight >= 0.0, "bendWeight", bendWeight);
        require(std::isfinite(weightLimit) && weightLimit > 0.0, "weightLimit", weightLimit);
        require(std::isfinite(bendRadiusSlack) && bendRadiusSlack >= 0.0 && bendRadiusSlack < 1.0, "bendRadiusSlack",
                bendRadiusSlack);
        require(std::isfinite(sampleSpacing) && sampleSpacing > 0.0, "sampleSpacing", sampleSpacing);
        require(refineTimeLimit > 0.0, "refineTimeLimit", refineTimeLimit);
        require(refineMemoryLimit > 0, "refineMemoryLimit", static_cast<double>(refineMemoryLimit));
        require(threads >= 1, "threads", threads);
        refiner.validate();
        nelderMead.validate();
        ipopt.validate();
    }

    std::size_t refinementMemoryEstimate(int elements, int archiveSize)
    {
        require(elements >= 1, "elements (refinementMemoryEstimate)", elements);
        require(archiveSize >= 1, "archiveSize (refinementMemoryEstimate)", archiveSize);
        // Per element: a RodState is 56 bytes (position + quaternion); the solver's gradient, block
        // Hessian and LDLT factor take about 2 KB (6 DOF, neighbour blocks, two copies); the
        // configurations and results kept by the refiner and the loop (about 12 copies of ~200
        // bytes) and the reported samples another 3 KB. Doubled, for what the estimate misses.
        constexpr std::size_t kStateBytes = 56;
        constexpr std::size_t kOtherBytes = 5 * 1024;
        const std::size_t perElement = 2 * (static_cast<std::size_t>(archiveSize) * kStateBytes + kOtherBytes);
        return (static_cast<std::size_t>(elements) + 1) * perElement;
    }
}  // namespace flexroute
