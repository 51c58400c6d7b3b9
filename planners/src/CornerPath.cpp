#include "flexroute/planners/CornerPath.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "flexroute/common/Constants.h"
#include "flexroute/common/Errors.h"

namespace flexroute
{
    namespace
    {
        /** ConstructionSegment's range of bend angles. */
        constexpr double kSmallestBendAngle = 1e-9;
        /** How far a corner may lie off its port ray (ConstructionSegment::withEnds' snapping limit). */
        constexpr double kLargestRayOffset = 1e-6;

        Eigen::Vector3d onRay(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, const Eigen::Vector3d &p)
        {
            return origin + std::max(0.0, (p - origin).dot(direction)) * direction;
        }

        double distanceToLine(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, const Eigen::Vector3d &p)
        {
            const Eigen::Vector3d offset = p - origin;
            return (offset - offset.dot(direction) * direction).norm();
        }
    }  // namespace

    CornerPath::CornerPath(const Pose &start, const Pose &goal, std::vector<Corner> corners)
      : start_(start), goal_(goal), corners_(std::move(corners))
    {
        if (corners_.size() >= 2)
        {
            corners_.front().point = onRay(start_.position, start_.direction, corners_.front().point);
            corners_.back().point = onRay(goal_.position, -goal_.direction, corners_.back().point);
        }
    }

    CornerPath CornerPath::of(const Route &route)
    {
        if (route.empty())
            throw InvalidArgument("CornerPath::of: the route is empty");
        std::vector<Corner> corners;
        for (const CurvePiece &piece : route.pieces())
            if (piece.isArc())
                corners.push_back({piece.start + piece.radius * std::tan(0.5 * piece.angle) * piece.startTangent,
                                   piece.radius});
        return CornerPath(route.startPose(), route.endPose(), std::move(corners));
    }

    const Eigen::Vector3d &CornerPath::vertex(std::size_t k) const
    {
        if (k == 0)
            return start_.position;
        if (k > corners_.size())
            return goal_.position;
        return corners_[k - 1].point;
    }

    Eigen::Vector3d CornerPath::legDirection(std::size_t k) const
    {
        if (k == 0)
            return start_.direction;
        if (k >= corners_.size())
            return goal_.direction;
        return (vertex(k + 1) - vertex(k)).normalized();
    }

    double CornerPath::legLength(std::size_t k) const
    {
        return (vertex(k + 1) - vertex(k)).norm();
    }

    double CornerPath::turningAngle(std::size_t i) const
    {
        if (i == 0 || i > corners_.size())
            return 0.0;
        const Eigen::Vector3d in = legDirection(i - 1), out = legDirection(i);
        return std::atan2(in.cross(out).norm(), in.dot(out));
    }

    double CornerPath::tangentLength(std::size_t i) const
    {
        if (i == 0 || i > corners_.size())
            return 0.0;
        return corners_[i - 1].radius * std::tan(0.5 * turningAngle(i));
    }

    double CornerPath::straightLength(std::size_t k) const
    {
        return legLength(k) - tangentLength(k) - tangentLength(k + 1);
    }

    double CornerPath::requiredStraight(std::size_t k, double minStraightLength) const
    {
        if (corners_.empty())
            return 0.0;
        return k == 0 || k == corners_.size() ? 0.5 * minStraightLength : minStraightLength;
    }

    double CornerPath::straightSlack(double minStraightLength) const
    {
        if (corners_.empty())
            return kInfinity;
        double slack = kInfinity;
        for (std::size_t k = 0; k < legCount(); ++k)
            slack = std::min(slack, straightLength(k) - requiredStraight(k, minStraightLength));
        return slack;
    }

    double CornerPath::length() const
    {
        double total = 0.0;
        for (std::size_t k = 0; k < legCount(); ++k)
            total += straightLength(k);
        for (std::size_t i = 1; i <= corners_.size(); ++i)
            total += corners_[i - 1].radius * turningAngle(i);
        return total;
    }

    std::optional<Route> CornerPath::toRoute() const
    {
        const std::size_t n = corners_.size();
        try
        {
            if (n == 0)
            {
                const Eigen::Vector3d offset = goal_.position - start_.position;
                const double along = offset.dot(start_.direction);
                if (!(along > 0.0) || (goal_.direction - start_.direction).norm() > kLargestRayOffset ||
                    distanceToLine(start_.position, start_.direction, goal_.position) > kLargestRayOffset)
                    return std::nullopt;
                const ConstructionSegment line = ConstructionSegment::line(start_.position, start_.direction, along);
                return Route({line.withEnds(start_.position, goal_.position)});
            }
            if (distanceToLine(start_.position, start_.direction, corners_.front().point) > kLargestRayOffset ||
                distanceToLine(goal_.position, goal_.direction, corners_.back().point) > kLargestRayOffset)
                return std::nullopt;
            std::vector<double> straight(n + 1);
            for (std::size_t k = 0; k <= n; ++k)
            {
                straight[k] = straightLength(k);
                if (!(straight[k] >= 0.0))
                    return std::nullopt;
            }
            std::vector<ConstructionSegment> segments;
            segments.reserve(n);
            for (std::size_t i = 1; i <= n; ++i)
            {
                const double angle = turningAngle(i);
                if (!(angle > kSmallestBendAngle && angle < kPi - kSmallestBendAngle))
                    return std::nullopt;
                const double tangent = tangentLength(i);
                const double in = tangent + (i == 1 ? straight[0] : 0.5 * straight[i - 1]);
                const double out = tangent + (i == n ? straight[n] : 0.5 * straight[i]);
                const ConstructionSegment bend = ConstructionSegment::bendAtCorner(
                    corners_[i - 1].point, legDirection(i - 1), legDirection(i), corners_[i - 1].radius, in, out);
                const Eigen::Vector3d begin = i == 1 ? start_.position : segments.back().end();
                const Eigen::Vector3d end = i == n ? goal_.position : bend.end();
                segments.push_back(bend.withEnds(begin, end));
            }
            return Route(std::move(segments));
        }
        catch (const InvalidArgument &)
        {
            return std::nullopt;
        }
    }
}  // namespace flexroute
