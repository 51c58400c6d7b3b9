#include "flexroute/geometry/Route.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "flexroute/common/Errors.h"
#include "flexroute/geometry/Tolerance.h"

namespace flexroute
{
    namespace
    {
        /** Rules hold up to round-off: kGeometryTolerance absolute plus kRuleTolerance relative. */
        bool below(double actual, double required)
        {
            return actual < required - (kGeometryTolerance + kRuleTolerance * required);
        }

        std::string fixed3(double value)
        {
            char buffer[48];
            std::snprintf(buffer, sizeof buffer, "%.3f", value);
            return buffer;
        }
    }  // namespace

    std::string RuleViolation::message() const
    {
        switch (rule)
        {
            case Rule::BendRadiusBelowMinimum:
                return "bend radius at s=" + fixed3(arcLength) + " is " + formatNumber(actual) +
                       " mm, required >= " + formatNumber(required) + " mm (r_min)";
            case Rule::BendRadiusNotAllowed:
                return "bend radius at s=" + fixed3(arcLength) + " is " + formatNumber(actual) +
                       " mm, not an allowed bend radius (nearest " + formatNumber(required) + " mm)";
            case Rule::InteriorStraightTooShort:
                return "straight run at s=" + fixed3(arcLength) + " is " + formatNumber(actual) +
                       " mm, required >= " + formatNumber(required) + " mm";
            case Rule::EndStraightTooShort:
                return "end straight run at s=" + fixed3(arcLength) + " is " + formatNumber(actual) +
                       " mm, required >= " + formatNumber(required) + " mm";
        }
        return "unknown rule violation";
    }

    Route::Route(std::vector<ConstructionSegment> segments)
    {
        segments_.reserve(segments.size());
        for (const ConstructionSegment &segment : segments)
            append(segment);
    }

    void Route::append(const ConstructionSegment &segment)
    {
        if (!segments_.empty())
        {
            const ConstructionSegment &last = segments_.back();
            const double gap = (segment.start() - last.end()).norm();
            const double turn = (segment.startDirection() - last.endDirection()).norm();
            if (!(gap <= kGeometryTolerance) || !(turn <= kGeometryTolerance))
                throw InvalidArgument("route joint " + std::to_string(segments_.size()) + " is not C1: position gap " +
                                      formatNumber(gap) + " mm, tangent gap " + formatNumber(turn));
        }
        segmentStart_.push_back(length_);
        segments_.push_back(segment);
        length_ += segment.length();
    }

    void Route::append(const Route &other)
    {
        for (const ConstructionSegment &segment : other.segments_)
            append(segment);
    }

    int Route::bendCount() const
    {
        return static_cast<int>(std::count_if(segments_.begin(), segments_.end(),
                                              [](const ConstructionSegment &s) { return s.isBend(); }));
    }

    Pose Route::startPose() const
    {
        if (segments_.empty())
            throw InvalidArgument("startPose() of an empty route");
        return segments_.front().startPose();
    }

    Pose Route::endPose() const
    {
        if (segments_.empty())
            throw InvalidArgument("endPose() of an empty route");
        return segments_.back().endPose();
    }

    CurvePoint Route::evaluate(double s) const
    {
        if (segments_.empty())
            throw InvalidArgument("evaluate(" + formatNumber(s) + ") on an empty route");
        if (!(s > 0.0))
            s = 0.0;
        if (s > length_)
            s = length_;
        // The last segment whose start is <= s.
        auto it = std::upper_bound(segmentStart_.begin(), segmentStart_.end(), s);
        std::size_t index = static_cast<std::size_t>(it - segmentStart_.begin());
        index = index == 0 ? 0 : index - 1;
        return segments_[index].evaluate(s - segmentStart_[index]);
    }

    std::vector<CurvePiece> Route::pieces() const
    {
        std::vector<CurvePiece> result;
        std::array<CurvePiece, 3> buffer;
        for (const ConstructionSegment &segment : segments_)
        {
            const int count = segment.pieces(buffer);
            for (int i = 0; i < count; ++i)
            {
                const CurvePiece &piece = buffer[static_cast<std::size_t>(i)];
                if (!(piece.length > 0.0))
                    continue;
                if (!piece.isArc() && !result.empty() && !result.back().isArc())
                {
                    CurvePiece &previous = result.back();
                    previous.length += piece.length;
                    previous.end = piece.end;
                    continue;
                }
                result.push_back(piece);
            }
        }
        return result;
    }

    double Route::minBendRadius() const
    {
        double smallest = std::numeric_limits<double>::infinity();
        for (const ConstructionSegment &segment : segments_)
            if (segment.isBend())
                smallest = std::min(smallest, segment.radius());
        return smallest;
    }

    StraightRuns Route::straightRuns() const
    {
        StraightRuns runs;
        runs.shortestInterior = std::numeric_limits<double>::infinity();
        double current = 0.0;
        for (const ConstructionSegment &segment : segments_)
        {
            if (!segment.isBend())
            {
                current += segment.length();
                continue;
            }
            current += segment.legIn();
            if (runs.arcCount == 0)
                runs.first = current;
            else
                runs.shortestInterior = std::min(runs.shortestInterior, current);
            ++runs.arcCount;
            current = segment.legOut();
        }
        runs.last = current;
        if (runs.arcCount == 0)
            runs.first = current;
        return runs;
    }

    std::vector<CurveSample> Route::sample(double maxSpacing) const
    {
        if (!std::isfinite(maxSpacing) || maxSpacing <= 0.0)
            throw InvalidArgument("sample spacing " + formatNumber(maxSpacing) + " must be finite and > 0");
        std::vector<CurveSample> samples;
        if (segments_.empty())
            return samples;
        const double intervals = std::ceil(length_ / maxSpacing);
        if (intervals > 1e8)
            throw InvalidArgument("sample spacing " + formatNumber(maxSpacing) + " gives more than 1e8 samples");
        const std::size_t count = std::max<std::size_t>(1, static_cast<std::size_t>(intervals));
        samples.reserve(count + 1);
        for (std::size_t i = 0; i <= count; ++i)
        {
            const double s = i == count ? length_ : length_ * static_cast<double>(i) / static_cast<double>(count);
            CurveSample sample;
            static_cast<CurvePoint &>(sample) = evaluate(s);
            sample.s = s;
            samples.push_back(sample);
            if (length_ == 0.0)
                break;
        }
        return samples;
    }

    std::vector<RuleViolation> Route::checkManufacturing(const ManufacturingRules &rules) const
    {
        std::vector<RuleViolation> violations;
        const double lMin = rules.minStraightLength();
        double s = 0.0;
        double runStart = 0.0;
        double run = 0.0;
        int arcs = 0;
        for (const ConstructionSegment &segment : segments_)
        {
            if (!segment.isBend())
            {
                run += segment.length();
                s += segment.length();
                continue;
            }
            run += segment.legIn();
            const double arcStart = s + segment.legIn();
            if (arcs == 0 && below(run, 0.5 * lMin))
                violations.push_back({RuleViolation::Rule::EndStraightTooShort, runStart, run, 0.5 * lMin});
            if (arcs > 0 && below(run, lMin))
                violations.push_back({RuleViolation::Rule::InteriorStraightTooShort, runStart, run, lMin});
            const double r = segment.radius();
            if (below(r, rules.minBendRadius()))
                violations.push_back({RuleViolation::Rule::BendRadiusBelowMinimum, arcStart, r, rules.minBendRadius()});
            else if (!rules.isAllowedRadius(r))
            {
                const auto &radii = rules.bendRadii();
                double nearest = radii.front();
                for (double allowed : radii)
                    if (std::abs(allowed - r) < std::abs(nearest - r))
                        nearest = allowed;
                violations.push_back({RuleViolation::Rule::BendRadiusNotAllowed, arcStart, r, nearest});
            }
            ++arcs;
            s += segment.length();
            run = segment.legOut();
            runStart = s - run;
        }
        if (arcs > 0 && below(run, 0.5 * lMin))
            violations.push_back({RuleViolation::Rule::EndStraightTooShort, runStart, run, 0.5 * lMin});
        return violations;
    }

    std::pair<double, double> Route::maxJointError() const
    {
        double gap = 0.0;
        double angle = 0.0;
        for (std::size_t i = 1; i < segments_.size(); ++i)
        {
            const ConstructionSegment &a = segments_[i - 1];
            const ConstructionSegment &b = segments_[i];
            gap = std::max(gap, (b.start() - a.end()).norm());
            const Eigen::Vector3d &u = a.endDirection();
            const Eigen::Vector3d &v = b.startDirection();
            angle = std::max(angle, std::atan2(u.cross(v).norm(), u.dot(v)));
        }
        return {gap, angle};
    }
}  // namespace flexroute
