#include "flexroute/outputs/BendTable.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "flexroute/common/Format.h"
#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        bool sameCircle(const CurvePiece &a, const CurvePiece &b)
        {
            const double scale = std::max(1.0, a.radius);
            return std::abs(a.radius - b.radius) <= 1e-9 * scale && (a.center - b.center).norm() <= 1e-9 * scale &&
                   (a.normal.normalized() - b.normal.normalized()).norm() <= 1e-9 && a.angle + b.angle < kPi - 1e-9;
        }

        /** Drops empty pieces, merges consecutive lines and consecutive arcs on one circle. */
        std::vector<CurvePiece> normalise(const std::vector<CurvePiece> &pieces)
        {
            std::vector<CurvePiece> out;
            for (const CurvePiece &piece : pieces)
            {
                if (!std::isfinite(piece.length) || !piece.start.allFinite() || !piece.end.allFinite() ||
                    (piece.isArc() && !(std::isfinite(piece.radius) && std::isfinite(piece.angle))))
                    throw InvalidArgument("bend table: piece " + std::to_string(&piece - pieces.data()) +
                                          " holds a non-finite value");
                if (!(piece.length > 0.0))
                    continue;
                if (!out.empty() && out.back().isArc() == piece.isArc() &&
                    (!piece.isArc() || sameCircle(out.back(), piece)))
                {
                    CurvePiece &previous = out.back();
                    previous.length += piece.length;
                    previous.end = piece.end;
                    previous.endTangent = piece.endTangent;
                    previous.angle += piece.angle;
                    continue;
                }
                out.push_back(piece);
            }
            return out;
        }

        double signedAngle(const Eigen::Vector3d &from, const Eigen::Vector3d &to, const Eigen::Vector3d &axis)
        {
            const double angle = std::atan2(from.cross(to).dot(axis), from.dot(to));
            return angle <= -kPi + 1e-12 ? kPi : angle;  // (−π, π]: a reversed plane is +180°, whatever the round-off
        }

        std::string degrees(double radians)
        {
            return detail::fixed(radians * 180.0 / kPi);
        }
    }  // namespace

    BendTable computeBendTable(const std::vector<CurvePiece> &input)
    {
        if (input.empty())
            throw InvalidArgument("bend table: the route has no segment");
        const std::vector<CurvePiece> pieces = normalise(input);
        BendTable table;
        table.startPoint = input.front().start;
        table.endPoint = input.back().end;
        double feed = 0.0;
        for (const CurvePiece &piece : pieces)
        {
            if (!piece.isArc())
            {
                feed += piece.length;
                continue;
            }
            Bend bend;
            bend.radius = piece.radius;
            bend.angle = piece.angle;
            bend.feed = feed;
            bend.tangentLength = piece.radius * std::tan(0.5 * piece.angle);
            bend.corner = piece.start + bend.tangentLength * piece.startTangent;
            bend.normal = piece.normal.normalized();
            if (!table.bends.empty())
                bend.rotation = signedAngle(table.bends.back().normal, bend.normal, piece.startTangent);
            table.bends.push_back(bend);
            feed = 0.0;
        }
        table.finalStraight = feed;
        table.cutLength = feed;
        for (const Bend &bend : table.bends)
            table.cutLength += bend.feed + bend.radius * bend.angle;
        return table;
    }

    BendTable computeBendTable(const Route &route)
    {
        return computeBendTable(route.pieces());
    }

    std::string bendTableCsv(const BendTable &table)
    {
        using detail::fixed;
        std::ostringstream out;
        out << "# flexroute bend table; lengths in mm, angles in degrees\n"
               "# XYZ: intersection points of the straight legs (polyline corners), end points included; "
               "clr = centre-line radius of the bend at that corner\n"
               "# LRA: L = straight feed before the bend between tangent points, R = rotation of the bending "
               "plane, A = bend angle; final row = last straight\n"
               "# R sign convention: n_i = unit(d_i x d_(i+1)) for leg directions d; R_i = signed angle from "
               "n_(i-1) to n_i, right-handed about the feed direction d_i; R_1 = 0\n"
               "# cut length = sum L + sum CLR*A\n";
        out << "XYZ,point,x,y,z,clr\n";
        auto point = [&](std::size_t index, const Eigen::Vector3d &p, const std::string &clr) {
            out << "XYZ," << index << ',' << fixed(p.x()) << ',' << fixed(p.y()) << ',' << fixed(p.z()) << ',' << clr
                << '\n';
        };
        point(0, table.startPoint, "");
        for (std::size_t i = 0; i < table.bends.size(); ++i)
            point(i + 1, table.bends[i].corner, fixed(table.bends[i].radius));
        point(table.bends.size() + 1, table.endPoint, "");
        out << "LRA,bend,L,R,A,clr\n";
        for (std::size_t i = 0; i < table.bends.size(); ++i)
        {
            const Bend &bend = table.bends[i];
            out << "LRA," << i + 1 << ',' << fixed(bend.feed) << ',' << degrees(bend.rotation) << ','
                << degrees(bend.angle) << ',' << fixed(bend.radius) << '\n';
        }
        out << "LRA,final," << fixed(table.finalStraight) << ",,,\n";
        out << "CUT,length," << fixed(table.cutLength) << '\n';
        return out.str();
    }
}  // namespace flexroute
