#ifndef FLEXROUTE_OUTPUTS_REPORTWRITER_H
#define FLEXROUTE_OUTPUTS_REPORTWRITER_H

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "flexroute/scenarios/Scenario.h"
#include "flexroute/scenarios/World.h"
#include "flexroute/result/RouteVerifier.h"
#include "flexroute/outputs/ViewerPage.h"

namespace flexroute
{
    /** \brief report.md: scenario, constraints (radius, clearance, r_min, allowed radii, l_min),
        result figures from \e routeJson (length, bends, min bend radius, min straight, min clearance,
        cost; the refined figures when present), the bend table (LRA rows), the rule check (the
        verification's PASS/FAIL lines, when \e verification is given) and the timings
        (`stats.time`). A route without `nominal` gives the status and message only.
        \throws InvalidArgument as piecesFromRouteJson() for a malformed `nominal`. */
    std::string reportMarkdown(const Scenario &scenario, const nlohmann::json &routeJson,
                               const VerificationReport *verification = nullptr);

    /** \brief Every engineer-facing file of a solved route, as (file name, contents) pairs in a
        fixed order: bends.csv, clearance.csv, clearance.svg, component.stl, component.glb, route.vtp,
        viewer.html, report.md — built from \e routeJson (its `nominal` and, when present, `refined`
        part) and verified with verifyRoute() for the report's rule check.
        \throws InvalidArgument as the individual writers (malformed JSON, three.js missing...). */
    std::vector<std::pair<std::string, std::string>> engineerOutputs(const Scenario &scenario, const World &world,
                                                                     const nlohmann::json &routeJson,
                                                                     const ViewerOptions &viewerOptions = {});
}  // namespace flexroute

#endif
