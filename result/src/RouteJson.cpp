#include "flexroute/result/RouteJson.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flexroute
{
    using nlohmann::json;

    json vectorJson(const Eigen::Vector3d &v)
    {
        return json::array({v.x(), v.y(), v.z()});
    }

    namespace
    {
        json pieceJson(const CurvePiece &piece)
        {
            json out{{"type", piece.isArc() ? "arc" : "line"},
                     {"start", vectorJson(piece.start)},
                     {"end", vectorJson(piece.end)}};
            if (piece.isArc())
            {
                out["center"] = vectorJson(piece.center);
                out["normal"] = vectorJson(piece.normal);
                out["radius"] = piece.radius;
                out["angle"] = piece.angle;
            }
            out["length"] = piece.length;
            return out;
        }

        /** The spec's min_straight_length: shortest interior run, end runs counted twice; null without arcs. */
        json minStraightJson(const StraightRuns &runs)
        {
            if (runs.arcCount == 0)
                return nullptr;
            return std::min({runs.shortestInterior, 2.0 * runs.first, 2.0 * runs.last});
        }
    }  // namespace

    json nominalJson(const Route &route, double cost, const Component &component, const World &world)
    {
        json segments = json::array();
        for (const CurvePiece &piece : route.pieces())
            segments.push_back(pieceJson(piece));

        json samples = json::array();
        double minClearance = std::numeric_limits<double>::infinity();
        for (const CurveSample &sample : route.sample(kSampleSpacing))
        {
            const double clearance = world.distance(sample.position) - component.radius;
            minClearance = std::min(minClearance, clearance);
            samples.push_back({{"s", sample.s},
                               {"position", vectorJson(sample.position)},
                               {"tangent", vectorJson(sample.tangent)},
                               {"clearance", clearance}});
        }
        const double minBend = route.minBendRadius();
        return json{{"length", route.length()},
                    {"cost", cost},
                    {"min_bend_radius", std::isfinite(minBend) ? json(minBend) : json(nullptr)},
                    {"min_straight_length", minStraightJson(route.straightRuns())},
                    {"min_clearance", minClearance},
                    {"bends", route.bendCount()},
                    {"segments", std::move(segments)},
                    {"samples", std::move(samples)}};
    }
}  // namespace flexroute
