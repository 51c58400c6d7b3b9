#include "flexroute/geometry/CurvePiece.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace flexroute
{
    CurvePiece CurvePiece::makeLine(const Eigen::Vector3d &start, const Eigen::Vector3d &direction, double length)
    {
        CurvePiece piece;
        piece.type = Type::Line;
        piece.start = start;
        piece.startTangent = direction;
        piece.endTangent = direction;
        piece.length = length;
        piece.end = start + length * direction;
        piece.center = start;
        piece.radius = std::numeric_limits<double>::infinity();
        piece.angle = 0.0;
        return piece;
    }

    CurvePiece CurvePiece::makeArc(const Eigen::Vector3d &start, const Eigen::Vector3d &startTangent,
                                   const Eigen::Vector3d &towards, double radius, double angle)
    {
        CurvePiece piece;
        piece.type = Type::Arc;
        piece.start = start;
        piece.startTangent = startTangent;
        piece.radius = radius;
        piece.angle = angle;
        piece.length = radius * angle;
        piece.center = start + radius * towards;
        piece.normal = startTangent.cross(towards).normalized();
        const double c = std::cos(angle);
        const double s = std::sin(angle);
        piece.end = piece.center + radius * (s * startTangent - c * towards);
        piece.endTangent = c * startTangent + s * towards;
        return piece;
    }

    CurvePoint CurvePiece::evaluate(double s) const
    {
        s = std::clamp(s, 0.0, length);
        CurvePoint point;
        if (type == Type::Line)
        {
            point.position = start + s * startTangent;
            point.tangent = startTangent;
            point.curvature = 0.0;
            return point;
        }
        const Eigen::Vector3d towards = (center - start) / radius;
        const double phi = s / radius;
        const double c = std::cos(phi);
        const double sn = std::sin(phi);
        point.position = center + radius * (sn * startTangent - c * towards);
        point.tangent = c * startTangent + sn * towards;
        point.curvature = 1.0 / radius;
        return point;
    }
}  // namespace flexroute
