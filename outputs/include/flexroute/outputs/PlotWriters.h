#ifndef FLEXROUTE_OUTPUTS_PLOTWRITERS_H
#define FLEXROUTE_OUTPUTS_PLOTWRITERS_H

#include <optional>
#include <string>
#include <vector>

#include "flexroute/result/SampledConfiguration.h"

namespace flexroute
{
    /** \brief clearance.csv: a header comment and `config,s,x,y,z,clearance` rows, one per sample of
        every configuration in order (mm, 6 decimals; "inf" without obstacles). */
    std::string clearanceCsv(const std::vector<SampledConfiguration> &configurations);

    /** \brief clearance.svg: clearance along s as an SVG 1.1 plot written directly — axes with
        ticks and labels, a legend, the zero line, a dashed line at \e requiredClearance when given,
        one polyline per configuration with exactly one point per sample (non-finite clearances are
        drawn at the top of the plot).
        \throws InvalidArgument if no configuration has a sample. */
    std::string clearanceSvg(const std::vector<SampledConfiguration> &configurations,
                             std::optional<double> requiredClearance = std::nullopt);

    /** \brief route.vtp: VTK XML PolyData (ASCII) with one polyline per configuration; PointData
        arrays `clearance`, `curvature`, `s`, `config` (0 = first configuration...) and `tangent`;
        CellData `config`. Non-finite clearances are written as 1e30 (VTK cannot read "inf"). */
    std::string routeVtp(const std::vector<SampledConfiguration> &configurations);
}  // namespace flexroute

#endif
