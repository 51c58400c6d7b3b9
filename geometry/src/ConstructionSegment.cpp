#include "flexroute/geometry/ConstructionSegment.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        constexpr double kMinTurningAngle = 1e-9;
        constexpr double kMaxEndMove = 1e-6;

        void requireLength(double value, const char *what)
        {
            if (!std::isfinite(value) || value < 0.0)
                throw InvalidArgument(std::string(what) + " = " + formatNumber(value) + " must be finite and >= 0");
        }

        /** A corner distance may undercut the tangent length by round-off only; the leg is then 0. */
        double legFromCornerDistance(double distance, double tangentLength, const char *what)
        {
            if (!std::isfinite(distance))
                throw InvalidArgument(std::string(what) + " = " + formatNumber(distance) + " is not finite");
            const double leg = distance - tangentLength;
            const double slack = 1e-9 + 1e-12 * tangentLength;
            if (leg < -slack)
                throw InvalidArgument(std::string(what) + " = " + formatNumber(distance) +
                                      " is shorter than the tangent length " + formatNumber(tangentLength));
            // Legs that are round-off (e.g. r·tan(45°) = r - 1 ulp) are zero, so the arc view omits them.
            return leg > 1e-12 * std::max(1.0, distance) ? leg : 0.0;
        }
    }  // namespace

    ConstructionSegment::ConstructionSegment()
      : start_(Eigen::Vector3d::Zero())
      , end_(Eigen::Vector3d::Zero())
      , directionIn_(Eigen::Vector3d::UnitX())
      , directionOut_(Eigen::Vector3d::UnitX())
    {
    }

    ConstructionSegment ConstructionSegment::line(const Eigen::Vector3d &start, const Eigen::Vector3d &direction,
                                                  double length)
    {
        requireFinite(start, "line start");
        requireLength(length, "line length");
        ConstructionSegment segment;
        segment.start_ = start;
        segment.directionIn_ = normalizedDirection(direction, "line direction");
        segment.directionOut_ = segment.directionIn_;
        segment.legIn_ = length;
        segment.length_ = length;
        segment.end_ = start + length * segment.directionIn_;
        return segment;
    }

    /** Shared by both bend factories: everything but the end points and legs. */
    static void makeBendShape(const Eigen::Vector3d &directionIn, const Eigen::Vector3d &directionOut,
                                             double radius, double &angle, double &tangentLength,
                                             Eigen::Vector3d &towards, Eigen::Vector3d &dIn, Eigen::Vector3d &dOut)
    {
        dIn = normalizedDirection(directionIn, "bend direction in");
        dOut = normalizedDirection(directionOut, "bend direction out");
        if (!std::isfinite(radius) || radius <= 0.0)
            throw InvalidArgument("bend radius " + formatNumber(radius) + " must be finite and > 0");
        const double cosine = dIn.dot(dOut);
        const Eigen::Vector3d orthogonal = dOut - cosine * dIn;
        angle = std::atan2(dIn.cross(dOut).norm(), cosine);
        if (!(angle > kMinTurningAngle && angle < kPi - kMinTurningAngle))
            throw InvalidArgument("bend turning angle " + formatNumber(angle) + " rad is not in (1e-9, pi - 1e-9)");
        towards = orthogonal.normalized();
        tangentLength = radius * std::tan(0.5 * angle);
    }

    ConstructionSegment ConstructionSegment::bend(const Eigen::Vector3d &start, const Eigen::Vector3d &directionIn,
                                                  const Eigen::Vector3d &directionOut, double radius, double legIn,
                                                  double legOut)
    {
        requireFinite(start, "bend start");
        requireLength(legIn, "bend leg in");
        requireLength(legOut, "bend leg out");
        ConstructionSegment segment;
        makeBendShape(directionIn, directionOut, radius, segment.angle_, segment.tangentLength_, segment.towards_,
                      segment.directionIn_, segment.directionOut_);
        segment.isBend_ = true;
        segment.radius_ = radius;
        segment.start_ = start;
        segment.legIn_ = legIn;
        segment.legOut_ = legOut;
        segment.length_ = legIn + radius * segment.angle_ + legOut;
        const Eigen::Vector3d corner = start + (legIn + segment.tangentLength_) * segment.directionIn_;
        segment.end_ = corner + (segment.tangentLength_ + legOut) * segment.directionOut_;
        return segment;
    }

    ConstructionSegment ConstructionSegment::bendAtCorner(const Eigen::Vector3d &corner,
                                                          const Eigen::Vector3d &directionIn,
                                                          const Eigen::Vector3d &directionOut, double radius,
                                                          double distanceIn, double distanceOut)
    {
        requireFinite(corner, "bend corner");
        ConstructionSegment segment;
        makeBendShape(directionIn, directionOut, radius, segment.angle_, segment.tangentLength_, segment.towards_,
                      segment.directionIn_, segment.directionOut_);
        segment.legIn_ = legFromCornerDistance(distanceIn, segment.tangentLength_, "bend corner distance in");
        segment.legOut_ = legFromCornerDistance(distanceOut, segment.tangentLength_, "bend corner distance out");
        segment.isBend_ = true;
        segment.radius_ = radius;
        segment.length_ = segment.legIn_ + radius * segment.angle_ + segment.legOut_;
        segment.start_ = corner - distanceIn * segment.directionIn_;
        segment.end_ = corner + distanceOut * segment.directionOut_;
        return segment;
    }

    double ConstructionSegment::radius() const
    {
        return isBend_ ? radius_ : std::numeric_limits<double>::infinity();
    }

    Eigen::Vector3d ConstructionSegment::corner() const
    {
        if (!isBend_)
            return end_;
        return start_ + cornerDistanceIn() * directionIn_;
    }

    CurvePoint ConstructionSegment::evaluate(double s) const
    {
        CurvePoint point;
        if (!(s > 0.0))
            s = 0.0;
        if (s > length_)
            s = length_;
        if (!isBend_ || s <= legIn_)
        {
            point.position = start_ + s * directionIn_;
            point.tangent = directionIn_;
            return point;
        }
        const double arcLength = radius_ * angle_;
        if (s < legIn_ + arcLength)
        {
            const double phi = (s - legIn_) / radius_;
            const double c = std::cos(phi);
            const double sn = std::sin(phi);
            const Eigen::Vector3d arcStart = start_ + legIn_ * directionIn_;
            point.position = arcStart + radius_ * (sn * directionIn_ + (1.0 - c) * towards_);
            point.tangent = c * directionIn_ + sn * towards_;
            point.curvature = 1.0 / radius_;
            return point;
        }
        point.position = end_ - (length_ - s) * directionOut_;
        point.tangent = directionOut_;
        return point;
    }

    int ConstructionSegment::pieces(std::array<CurvePiece, 3> &out) const
    {
        if (!isBend_)
        {
            out[0] = CurvePiece::makeLine(start_, directionIn_, length_);
            out[0].end = end_;
            return 1;
        }
        int count = 0;
        const Eigen::Vector3d arcStart = start_ + legIn_ * directionIn_;
        const Eigen::Vector3d arcEnd = end_ - legOut_ * directionOut_;
        if (legIn_ > 0.0)
        {
            out[count] = CurvePiece::makeLine(start_, directionIn_, legIn_);
            out[count].end = arcStart;
            ++count;
        }
        out[count] = CurvePiece::makeArc(arcStart, directionIn_, towards_, radius_, angle_);
        out[count].end = arcEnd;  // the corner-based point is exact; the trigonometric one carries round-off
        out[count].endTangent = directionOut_;
        ++count;
        if (legOut_ > 0.0)
        {
            out[count] = CurvePiece::makeLine(arcEnd, directionOut_, legOut_);
            out[count].end = end_;
            ++count;
        }
        return count;
    }

    ConstructionSegment ConstructionSegment::translated(const Eigen::Vector3d &offset) const
    {
        requireFinite(offset, "translation offset");
        ConstructionSegment moved = *this;
        moved.start_ += offset;
        moved.end_ += offset;
        return moved;
    }

    ConstructionSegment ConstructionSegment::withEnds(const Eigen::Vector3d &start, const Eigen::Vector3d &end) const
    {
        requireFinite(start, "snapped start");
        requireFinite(end, "snapped end");
        const double startMove = (start - start_).norm();
        const double endMove = (end - end_).norm();
        if (startMove > kMaxEndMove || endMove > kMaxEndMove)
            throw InvalidArgument("snapping a segment end moves it by " + formatNumber(std::max(startMove, endMove)) +
                                  " > 1e-6");
        ConstructionSegment snapped = *this;
        snapped.start_ = start;
        snapped.end_ = end;
        return snapped;
    }
}  // namespace flexroute
