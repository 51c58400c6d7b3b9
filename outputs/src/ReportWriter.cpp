#include "flexroute/outputs/ReportWriter.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "flexroute/common/Format.h"
#include "flexroute/common/Constants.h"
#include "flexroute/outputs/BendTable.h"
#include "flexroute/result/Centreline.h"
#include "flexroute/outputs/PlotWriters.h"
#include "flexroute/outputs/TubeMesh.h"

namespace flexroute
{
    using detail::fixed;
    using detail::general;

    namespace
    {
        std::string value(const nlohmann::json &object, const char *key, int decimals = 3, const char *unit = "")
        {
            if (!object.contains(key) || object[key].is_null())
                return "—";
            const nlohmann::json &v = object[key];
            if (v.is_boolean())
                return v.get<bool>() ? "yes" : "no";
            if (v.is_number_integer())
                return std::to_string(v.get<long long>()) + unit;
            if (v.is_number())
                return fixed(v.get<double>(), decimals) + unit;
            return v.is_string() ? v.get<std::string>() : v.dump();
        }

        void constraints(std::ostringstream &out, const Scenario &scenario)
        {
            const Component &c = scenario.component;
            std::string radii;
            for (double r : c.bendRadii.empty() ? std::vector<double>{c.minBendRadius} : c.bendRadii)
                radii += (radii.empty() ? "" : ", ") + general(r);
            out << "## Constraints\n\n| | |\n|---|---|\n"
                << "| component radius | " << general(c.radius) << " mm |\n"
                << "| clearance | " << general(c.clearance) << " mm (not on the first/last l_min/2) |\n"
                << "| min bend radius r_min | " << general(c.minBendRadius) << " mm |\n"
                << "| allowed bend radii | " << radii << " mm |\n"
                << "| min straight l_min | " << general(c.minStraightLength) << " mm (l_min/2 at the ends) |\n"
                << "| start | " << general(scenario.start.position.x()) << ", " << general(scenario.start.position.y()) << ", "
                << general(scenario.start.position.z()) << " |\n"
                << "| goal | " << general(scenario.goal.position.x()) << ", " << general(scenario.goal.position.y()) << ", "
                << general(scenario.goal.position.z()) << " |\n\n";
        }

        void figures(std::ostringstream &out, const nlohmann::json &route)
        {
            const nlohmann::json &n = route["nominal"];
            out << "## Result\n\n| figure | nominal |" << (route.contains("refined") ? " refined |" : "") << "\n|---|---|"
                << (route.contains("refined") ? "---|" : "") << "\n";
            const nlohmann::json empty = nlohmann::json::object();
            const nlohmann::json &r = route.contains("refined") ? route["refined"] : empty;
            auto row = [&](const char *label, const char *key, const char *unit) {
                out << "| " << label << " | " << value(n, key, 3, unit) << " |";
                if (route.contains("refined"))
                    out << ' ' << value(r, key, 3, unit) << " |";
                out << '\n';
            };
            row("length", "length", " mm");
            row("bends", "bends", "");
            row("min bend radius", "min_bend_radius", " mm");
            row("min straight (ends doubled)", "min_straight_length", " mm");
            row("min clearance", "min_clearance", " mm");
            row("cost (Eq. 12)", "cost", "");
            if (route.contains("refined"))
            {
                row("feasible", "feasible", "");
                row("feedback iterations", "feedback_iterations", "");
                row("contact energy", "contact_energy", "");
            }
            out << '\n';
        }

        void bendTable(std::ostringstream &out, const nlohmann::json &route)
        {
            const BendTable table = computeBendTable(piecesFromRouteJson(route));
            out << "## Bend table (LRA)\n\nR: signed rotation of the bending plane normal n_i = unit(d_i x d_i+1) from "
                   "the previous bend's, right-handed about the feed direction; R_1 = 0. Angles in degrees.\n\n"
                << "| bend | L [mm] | R [deg] | A [deg] | CLR [mm] |\n|---|---|---|---|---|\n";
            for (std::size_t i = 0; i < table.bends.size(); ++i)
            {
                const Bend &b = table.bends[i];
                out << "| " << i + 1 << " | " << fixed(b.feed, 3) << " | " << fixed(b.rotation * 180.0 / kPi, 3) << " | "
                    << fixed(b.angle * 180.0 / kPi, 3) << " | " << fixed(b.radius, 3) << " |\n";
            }
            out << "| final | " << fixed(table.finalStraight, 3) << " | | | |\n\nCut length: " << fixed(table.cutLength, 3)
                << " mm\n\n";
        }

        void timings(std::ostringstream &out, const nlohmann::json &route)
        {
            if (!route.contains("stats") || !route["stats"].contains("time") || !route["stats"]["time"].is_object())
                return;
            out << "## Timings\n\n| phase | time [s] |\n|---|---|\n";
            for (const auto &[phase, seconds] : route["stats"]["time"].items())
                out << "| " << phase << " | " << (seconds.is_number() ? fixed(seconds.get<double>(), 3) : seconds.dump())
                    << " |\n";
            const nlohmann::json &stats = route["stats"];
            out << "\nStrategy " << value(stats, "strategy") << ", sweep " << value(stats, "sweep") << ", heap extractions "
                << value(stats, "heap_extractions") << ", heap size " << value(stats, "heap_size") << ".\n\n";
        }
    }  // namespace

    std::string reportMarkdown(const Scenario &scenario, const nlohmann::json &route, const VerificationReport *verification)
    {
        std::ostringstream out;
        out << "# flexroute report: " << scenario.name << "\n\n";
        if (!scenario.description.empty())
            out << scenario.description << "\n\n";
        out << "Scenario file: `" << (scenario.sourceFile.empty() ? "(built in code)" : scenario.sourceFile) << "`, "
            << scenario.obstacles.size() << " obstacles. Status: **" << value(route, "status") << "**";
        if (route.contains("message") && route["message"].is_string() && !route["message"].get<std::string>().empty())
            out << " — " << route["message"].get<std::string>();
        out << "\n\n";
        constraints(out, scenario);
        if (route.contains("nominal") && route["nominal"].is_object())
        {
            figures(out, route);
            bendTable(out, route);
        }
        if (verification)
        {
            out << "## Rule check (independent verification)\n\n```\n" << verification->text() << "```\n\n";
        }
        timings(out, route);
        return out.str();
    }

    std::vector<std::pair<std::string, std::string>> engineerOutputs(const Scenario &scenario, const World &world,
                                                                     const nlohmann::json &routeJson,
                                                                     const ViewerOptions &viewerOptions)
    {
        const std::vector<Configuration> configurations = configurationsFromRouteJson(routeJson);
        std::vector<TubeMesh> tubes;
        for (const Configuration &configuration : configurations)
            tubes.push_back(makeTubeMesh(configuration, scenario.component.radius));
        const VerificationReport verification = verifyRoute(scenario, world, routeJson);
        std::vector<std::pair<std::string, std::string>> files;
        files.emplace_back("bends.csv", bendTableCsv(computeBendTable(piecesFromRouteJson(routeJson))));
        files.emplace_back("clearance.csv", clearanceCsv(configurations));
        files.emplace_back("clearance.svg", clearanceSvg(configurations, scenario.component.clearance));
        files.emplace_back("component.stl", stlBinary(tubes));
        files.emplace_back("component.glb", glbFile(tubes));
        files.emplace_back("route.vtp", routeVtp(configurations));
        files.emplace_back("viewer.html", viewerHtml(scenario, world, configurations, viewerOptions));
        files.emplace_back("report.md", reportMarkdown(scenario, routeJson, &verification));
        return files;
    }
}  // namespace flexroute
