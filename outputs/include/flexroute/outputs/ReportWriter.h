#ifndef FLEXROUTE_OUTPUTS_REPORTWRITER_H
#define FLEXROUTE_OUTPUTS_REPORTWRITER_H

#include <string>
#include <utility>
#include <vector>

#include "flexroute/outputs/ViewerPage.h"
#include "flexroute/result/RouteResult.h"
#include "flexroute/result/RouteVerifier.h"
#include "flexroute/scenarios/Scenario.h"
#include "flexroute/scenarios/World.h"

namespace flexroute
{
    /** \brief report.md: scenario, constraints (radius, clearance, r_min, allowed radii, l_min), the
        status and message of \e result, the figures of its (first) component (length, bends, min bend
        radius, min straight, min clearance, cost; the refined figures when present; "—" where
        route.json has null or no key), the bend table (LRA rows), the rule check (the verification's
        PASS/FAIL lines, when \e verification is given) and the timings (`stats.time`). A result
        without a nominal route gives the status, message and timings only.
        \throws InvalidArgument as computeBendTable() for an empty nominal route. */
    std::string reportMarkdown(const Scenario &scenario, const RouteResult &result,
                               const VerificationReport *verification = nullptr);

    /** \brief Every engineer-facing file of a solved route, as (file name, contents) pairs in a
        fixed order: bends.csv, clearance.csv, clearance.svg, component.stl, component.glb, route.vtp,
        viewer.html, report.md — built from the nominal and, when present, refined part of \e result's
        (one) component, and checked with verifyRoute() for the report's rule check.
        \throws InvalidArgument if \e result has no nominal route, or as the individual writers
        (three.js missing...). */
    std::vector<std::pair<std::string, std::string>> engineerOutputs(const Scenario &scenario, const World &world,
                                                                     const RouteResult &result,
                                                                     const ViewerOptions &viewerOptions = {});
}  // namespace flexroute

#endif
