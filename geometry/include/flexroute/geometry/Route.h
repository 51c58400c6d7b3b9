#ifndef FLEXROUTE_GEOMETRY_ROUTE_H
#define FLEXROUTE_GEOMETRY_ROUTE_H

#include <string>
#include <vector>

#include "flexroute/geometry/ConstructionSegment.h"
#include "flexroute/geometry/CurvePiece.h"
#include "flexroute/geometry/ManufacturingRules.h"
#include "flexroute/geometry/Pose.h"

namespace flexroute
{
    /** \brief One broken manufacturing rule, with the actual and the required value. */
    struct RuleViolation
    {
        enum class Rule
        {
            BendRadiusBelowMinimum,  ///< an arc radius < r_min
            BendRadiusNotAllowed,    ///< an arc radius that is not one of the allowed bend radii
            InteriorStraightTooShort,///< a straight run between two arcs < l_min
            EndStraightTooShort      ///< the first or last straight run < l_min / 2
        };
        Rule rule;
        double arcLength;  ///< s where the offending run or arc starts
        double actual;
        double required;
        /** \brief A one-line description, e.g. "straight run at s=120.000 is 7.5 mm, required >= 10 mm". */
        std::string message() const;
    };

    /** \brief The straight runs of a route, consecutive lines merged (Eq. 7's l). */
    struct StraightRuns
    {
        int arcCount{0};
        double first{0.0};   ///< straight length before the first arc (whole length if no arc)
        double last{0.0};    ///< straight length after the last arc (whole length if no arc)
        double shortestInterior{0.0};  ///< shortest run between two arcs; +inf if fewer than two arcs
    };

    /** \brief A route: a C¹ chain of construction segments from a start pose to an end pose (§3.3). */
    class Route
    {
    public:
        Route() = default;

        /** \brief Builds a route from segments.
            \throws InvalidArgument if consecutive segments do not share end point and tangent to
            kGeometryTolerance (the message names the joint and the gap). */
        explicit Route(std::vector<ConstructionSegment> segments);

        /** \brief Appends a segment. \throws InvalidArgument as the constructor. */
        void append(const ConstructionSegment &segment);

        /** \brief Appends all segments of \e other (whose start must match this route's end). */
        void append(const Route &other);

        const std::vector<ConstructionSegment> &segments() const { return segments_; }
        bool empty() const { return segments_.empty(); }
        std::size_t segmentCount() const { return segments_.size(); }
        /** \brief Number of bend segments. */
        int bendCount() const;

        Pose startPose() const;
        Pose endPose() const;

        /** \brief Total arc length [mm]. */
        double length() const { return length_; }

        /** \brief Position, tangent, curvature at arc length s (clamped to [0, length]). */
        CurvePoint evaluate(double s) const;

        /** \brief The arc view of the whole route: lines and arcs, consecutive collinear lines merged,
            zero-length pieces dropped. */
        std::vector<CurvePiece> pieces() const;

        /** \brief Smallest arc radius; +inf when the route has no bend. */
        double minBendRadius() const;

        /** \brief First, last and shortest interior straight runs (consecutive lines merged). */
        StraightRuns straightRuns() const;

        /** \brief Samples from s = 0 to s = length, both ends included, at most \e maxSpacing apart
            (uniform spacing). \throws InvalidArgument if maxSpacing <= 0 or not finite. */
        std::vector<CurveSample> sample(double maxSpacing) const;

        /** \brief Checks Eq. 7 with the l_min/2 rule at both ends; empty when all rules hold. */
        std::vector<RuleViolation> checkManufacturing(const ManufacturingRules &rules) const;

        /** \brief Largest position gap and tangent angle [rad] over all joints (0 for C¹ routes). */
        std::pair<double, double> maxJointError() const;

    private:
        std::vector<ConstructionSegment> segments_;
        std::vector<double> segmentStart_;  // arc length at the start of each segment
        double length_{0.0};
    };
}  // namespace flexroute

#endif
