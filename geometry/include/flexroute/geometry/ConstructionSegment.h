#ifndef FLEXROUTE_GEOMETRY_CONSTRUCTIONSEGMENT_H
#define FLEXROUTE_GEOMETRY_CONSTRUCTIONSEGMENT_H

#include <array>

#include <Eigen/Core>

#include "flexroute/geometry/CurvePiece.h"
#include "flexroute/geometry/Pose.h"

namespace flexroute
{
    /** \brief A construction segment C_i of the paper's Eq. 11: a straight line L_i, or a bend
        (L_i^0, R_i, L_i^1) — a straight leg, a circular arc of radius r, a straight leg.

        Two equivalent views are offered. The arc view (legIn(), radius(), turningAngle(), legOut(),
        pieces()) is what the rod and the collision test consume. The corner view (corner(),
        cornerDistanceIn(), cornerDistanceOut()) is what the grid router thinks in: the corner is where
        the two legs' lines meet, and the tangent length from the corner to either end of the arc is
        r·tan(θ/2) for the turning angle θ. A bend's turning angle lies in (0, π).

        Segments are immutable values; construction validates its arguments. */
    class ConstructionSegment
    {
    public:
        /** \brief A zero-length line at the origin heading +x (so that arrays can be default built). */
        ConstructionSegment();

        /** \brief A straight line from \e start along \e direction (normalised) of \e length >= 0.
            \throws InvalidArgument on a non-finite start, a zero direction or a negative length. */
        static ConstructionSegment line(const Eigen::Vector3d &start, const Eigen::Vector3d &direction,
                                        double length);

        /** \brief A bend in arc form: from \e start along \e directionIn for \e legIn, an arc of
            \e radius turning to \e directionOut, then \e legOut along directionOut.
            \throws InvalidArgument if a direction is zero or not finite, radius <= 0, a leg is
            negative, or the turning angle is not in (1e-9, π - 1e-9). */
        static ConstructionSegment bend(const Eigen::Vector3d &start, const Eigen::Vector3d &directionIn,
                                        const Eigen::Vector3d &directionOut, double radius, double legIn,
                                        double legOut);

        /** \brief A bend in corner form: the legs' lines meet at \e corner; the segment starts
            \e distanceIn before the corner along \e directionIn and ends \e distanceOut after it
            along \e directionOut. Each distance must be at least the tangent length r·tan(θ/2).
            \throws InvalidArgument as bend(), or when a distance is shorter than the tangent length. */
        static ConstructionSegment bendAtCorner(const Eigen::Vector3d &corner, const Eigen::Vector3d &directionIn,
                                                const Eigen::Vector3d &directionOut, double radius,
                                                double distanceIn, double distanceOut);

        bool isBend() const { return isBend_; }
        bool isLine() const { return !isBend_; }

        const Eigen::Vector3d &start() const { return start_; }
        const Eigen::Vector3d &startDirection() const { return directionIn_; }
        const Eigen::Vector3d &end() const { return end_; }
        const Eigen::Vector3d &endDirection() const { return directionOut_; }
        Pose startPose() const { return {start_, directionIn_}; }
        Pose endPose() const { return {end_, directionOut_}; }

        /** \brief Total arc length [mm]. */
        double length() const { return length_; }

        /** \brief Arc radius; +inf for a line. */
        double radius() const;
        /** \brief Turning angle θ in (0, π); 0 for a line. */
        double turningAngle() const { return angle_; }
        /** \brief r·tan(θ/2); 0 for a line. */
        double tangentLength() const { return tangentLength_; }
        /** \brief Straight length before the arc (the whole length for a line). */
        double legIn() const { return legIn_; }
        /** \brief Straight length after the arc (0 for a line). */
        double legOut() const { return legOut_; }
        /** \brief Where the legs' lines meet; the end point for a line. */
        Eigen::Vector3d corner() const;
        /** \brief legIn + tangentLength. */
        double cornerDistanceIn() const { return legIn_ + tangentLength_; }
        /** \brief legOut + tangentLength. */
        double cornerDistanceOut() const { return legOut_ + tangentLength_; }

        /** \brief Position, unit tangent and curvature at arc length s (clamped to [0, length]). */
        CurvePoint evaluate(double s) const;

        /** \brief The arc view: [line] for a line; [line?, arc, line?] for a bend, zero-length legs
            omitted. Returns the number of pieces written to \e out (1 to 3). */
        int pieces(std::array<CurvePiece, 3> &out) const;

        /** \brief The segment moved by \e offset (used to translate stencil edges to a node). */
        ConstructionSegment translated(const Eigen::Vector3d &offset) const;

        /** \brief The segment with its start and end points replaced by \e start and \e end, to remove
            round-off when segments are chained (directions, radius and lengths are kept).
            \throws InvalidArgument if either point is not finite or moves by more than 1e-6. */
        ConstructionSegment withEnds(const Eigen::Vector3d &start, const Eigen::Vector3d &end) const;

    private:
        Eigen::Vector3d start_;
        Eigen::Vector3d end_;
        Eigen::Vector3d directionIn_;
        Eigen::Vector3d directionOut_;
        Eigen::Vector3d towards_{Eigen::Vector3d::UnitY()};  // unit, in the bend plane, orthogonal to directionIn_
        bool isBend_{false};
        double radius_{0.0};
        double angle_{0.0};
        double tangentLength_{0.0};
        double legIn_{0.0};
        double legOut_{0.0};
        double length_{0.0};
    };
}  // namespace flexroute

#endif
