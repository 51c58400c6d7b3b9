#include "AsWritten.h"

#include <Eigen/Geometry>
#include <cmath>

#include "flexroute/common/Constants.h"

namespace flexroute::detail
{
    double asWrittenNumber(double value)
    {
        return std::isfinite(value) ? value : kInfinity;
    }

    CurvePiece lineAsWritten(const Eigen::Vector3d &start, const Eigen::Vector3d &end, double length)
    {
        CurvePiece piece;
        piece.type = CurvePiece::Type::Line;
        piece.start = start;
        piece.end = end;
        piece.length = length;
        const Eigen::Vector3d chord = end - start;
        const double norm = chord.norm();
        piece.startTangent = norm > 0.0 ? Eigen::Vector3d(chord / norm) : Eigen::Vector3d::Zero();
        piece.endTangent = piece.startTangent;
        piece.radius = kInfinity;
        return piece;
    }

    CurvePiece arcAsWritten(const Eigen::Vector3d &start, const Eigen::Vector3d &end, const Eigen::Vector3d &center,
                            const Eigen::Vector3d &normal, double radius, double angle, double length)
    {
        CurvePiece piece;
        piece.type = CurvePiece::Type::Arc;
        piece.start = start;
        piece.end = end;
        piece.center = center;
        piece.normal = normal;
        piece.radius = radius;
        piece.angle = angle;
        piece.length = length;
        const Eigen::Vector3d n = normal.norm() > 0.0 ? normal.normalized() : normal;
        const Eigen::Vector3d tStart = n.cross(start - center), tEnd = n.cross(end - center);
        piece.startTangent = tStart.norm() > 0.0 ? Eigen::Vector3d(tStart.normalized()) : Eigen::Vector3d::Zero();
        piece.endTangent = tEnd.norm() > 0.0 ? Eigen::Vector3d(tEnd.normalized()) : Eigen::Vector3d::Zero();
        return piece;
    }

    CurvePiece asWritten(const CurvePiece &piece)
    {
        if (piece.isArc())
            return arcAsWritten(piece.start, piece.end, piece.center, piece.normal, piece.radius, piece.angle,
                                piece.length);
        return lineAsWritten(piece.start, piece.end, piece.length);
    }

    std::vector<CurvePiece> asWritten(const std::vector<CurvePiece> &pieces)
    {
        std::vector<CurvePiece> out;
        out.reserve(pieces.size());
        for (const CurvePiece &piece : pieces)
            out.push_back(asWritten(piece));
        return out;
    }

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
}  // namespace flexroute::detail
