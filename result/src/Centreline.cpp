#include "flexroute/result/Centreline.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "JsonAccess.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    using detail::arrayAt;
    using detail::member;
    using detail::numberAt;
    using detail::numberOrInfAt;
    using detail::vectorAt;

    namespace
    {
        CurvePiece lineFromJson(const nlohmann::json &item, const std::string &path)
        {
            CurvePiece piece;
            piece.type = CurvePiece::Type::Line;
            piece.start = vectorAt(item, "start", path);
            piece.end = vectorAt(item, "end", path);
            piece.length = numberAt(item, "length", path);
            const Eigen::Vector3d chord = piece.end - piece.start;
            const double norm = chord.norm();
            piece.startTangent = norm > 0.0 ? Eigen::Vector3d(chord / norm) : Eigen::Vector3d::Zero();
            piece.endTangent = piece.startTangent;
            piece.radius = std::numeric_limits<double>::infinity();
            return piece;
        }

        CurvePiece arcFromJson(const nlohmann::json &item, const std::string &path)
        {
            CurvePiece piece;
            piece.type = CurvePiece::Type::Arc;
            piece.start = vectorAt(item, "start", path);
            piece.end = vectorAt(item, "end", path);
            piece.center = vectorAt(item, "center", path);
            piece.normal = vectorAt(item, "normal", path);
            piece.radius = numberAt(item, "radius", path);
            piece.angle = numberAt(item, "angle", path);
            piece.length = numberAt(item, "length", path);
            const Eigen::Vector3d n = piece.normal.norm() > 0.0 ? piece.normal.normalized() : piece.normal;
            const Eigen::Vector3d toStart = piece.start - piece.center;
            const Eigen::Vector3d toEnd = piece.end - piece.center;
            const Eigen::Vector3d tStart = n.cross(toStart), tEnd = n.cross(toEnd);
            piece.startTangent = tStart.norm() > 0.0 ? Eigen::Vector3d(tStart.normalized()) : Eigen::Vector3d::Zero();
            piece.endTangent = tEnd.norm() > 0.0 ? Eigen::Vector3d(tEnd.normalized()) : Eigen::Vector3d::Zero();
            return piece;
        }

        /** Curvature at s of the chain \e pieces (the piece holding s; the later one at a joint's far side). */
        double curvatureAt(const std::vector<CurvePiece> &pieces, double s)
        {
            double offset = 0.0;
            for (const CurvePiece &piece : pieces)
            {
                if (s <= offset + piece.length)
                    return piece.isArc() && piece.radius > 0.0 ? 1.0 / piece.radius : 0.0;
                offset += piece.length;
            }
            return 0.0;
        }

        Configuration samplesFromJson(const nlohmann::json &part, const std::string &path, const std::string &name,
                                      const std::vector<CurvePiece> *pieces)
        {
            Configuration configuration{name, {}};
            const nlohmann::json &samples = arrayAt(part, "samples", path);
            configuration.samples.reserve(samples.size());
            for (std::size_t i = 0; i < samples.size(); ++i)
            {
                const std::string itemPath = path + ".samples[" + std::to_string(i) + "]";
                const nlohmann::json &item = samples[i];
                CentrelineSample sample;
                sample.s = numberAt(item, "s", itemPath);
                sample.position = vectorAt(item, "position", itemPath);
                sample.tangent = vectorAt(item, "tangent", itemPath);
                sample.clearance = numberOrInfAt(item, "clearance", itemPath);
                if (item.contains("curvature"))
                    sample.curvature = numberAt(item, "curvature", itemPath);
                else if (pieces)
                    sample.curvature = curvatureAt(*pieces, sample.s);
                configuration.samples.push_back(sample);
            }
            return configuration;
        }
    }  // namespace

    std::vector<CurvePiece> piecesFromRouteJson(const nlohmann::json &route)
    {
        const nlohmann::json &nominal = member(route, "nominal", "");
        const nlohmann::json &segments = arrayAt(nominal, "segments", "nominal");
        std::vector<CurvePiece> pieces;
        pieces.reserve(segments.size());
        for (std::size_t i = 0; i < segments.size(); ++i)
        {
            const std::string path = "nominal.segments[" + std::to_string(i) + "]";
            const nlohmann::json &type = member(segments[i], "type", path);
            if (type == "line")
                pieces.push_back(lineFromJson(segments[i], path));
            else if (type == "arc")
                pieces.push_back(arcFromJson(segments[i], path));
            else
                throw InvalidArgument(path + ".type: must be \"line\" or \"arc\", got " + type.dump());
        }
        return pieces;
    }

    std::vector<Configuration> configurationsFromRouteJson(const nlohmann::json &route)
    {
        const std::vector<CurvePiece> pieces = piecesFromRouteJson(route);
        std::vector<Configuration> configurations;
        configurations.push_back(samplesFromJson(route["nominal"], "nominal", "nominal", &pieces));
        if (route.contains("refined") && route["refined"].is_object())
            configurations.push_back(samplesFromJson(route["refined"], "refined", "refined", nullptr));
        return configurations;
    }
}  // namespace flexroute
