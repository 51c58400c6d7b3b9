#ifndef FLEXROUTE_GEOMETRY_CURVEPIECE_H
#define FLEXROUTE_GEOMETRY_CURVEPIECE_H

#include <Eigen/Core>

namespace flexroute
{
    /** \brief A point of an arc-length parametrised centre-line. */
    struct CurvePoint
    {
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        Eigen::Vector3d tangent{Eigen::Vector3d::UnitX()};  ///< unit tangent
        double curvature{0.0};                              ///< 1/mm; 0 on lines
    };

    /** \brief A sampled point: the curve point and its arc length s from the start of the route. */
    struct CurveSample : CurvePoint
    {
        double s{0.0};
    };

    /** \brief One primitive of a centre-line: a straight line or a circular arc (the "arc view" the
        rod, the JSON writer and the collision test use).

        A line runs from \e start along \e startTangent for \e length. An arc turns right-handedly about
        the unit \e normal around \e center with \e radius through \e angle (in (0, π)); its length is
        radius · angle. */
    struct CurvePiece
    {
        enum class Type
        {
            Line,
            Arc
        };

        Type type{Type::Line};
        Eigen::Vector3d start{Eigen::Vector3d::Zero()};
        Eigen::Vector3d end{Eigen::Vector3d::Zero()};
        Eigen::Vector3d startTangent{Eigen::Vector3d::UnitX()};
        Eigen::Vector3d endTangent{Eigen::Vector3d::UnitX()};
        double length{0.0};
        // Arc only (radius is +inf and angle 0 for a line):
        Eigen::Vector3d center{Eigen::Vector3d::Zero()};
        Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
        double radius{0.0};
        double angle{0.0};

        /** \brief A line piece. \e direction must be unit length, \e length >= 0. */
        static CurvePiece makeLine(const Eigen::Vector3d &start, const Eigen::Vector3d &direction, double length);

        /** \brief An arc piece leaving \e start with unit tangent \e startTangent, turning towards the
            unit direction \e towards (orthogonal to startTangent) with \e radius through \e angle. */
        static CurvePiece makeArc(const Eigen::Vector3d &start, const Eigen::Vector3d &startTangent,
                                  const Eigen::Vector3d &towards, double radius, double angle);

        bool isArc() const { return type == Type::Arc; }

        /** \brief Position, tangent and curvature at arc length s in [0, length] (clamped). */
        CurvePoint evaluate(double s) const;
    };
}  // namespace flexroute

#endif
