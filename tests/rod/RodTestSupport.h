#ifndef FLEXROUTE_TESTS_ROD_RODTESTSUPPORT_H
#define FLEXROUTE_TESTS_ROD_RODTESTSUPPORT_H

// Helpers of the rod tests: analytic centre-lines (lines and circular arcs sampled at equal arc
// length, independent of the statespace geometry code) and simple property sets.

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flexroute/rod/CenterLine.h"
#include "flexroute/rod/RodProperties.h"

namespace flexroute::test
{
    /** A line (radius 0) or an arc turning about \e axis (unit, ⊥ tangent) with \e radius through length/radius. */
    struct Piece
    {
        double length{0.0};
        double radius{0.0};                                  // 0 for a line
        Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};      // arcs only
    };

    inline Piece line(double length) { return Piece{length, 0.0, Eigen::Vector3d::UnitZ()}; }
    inline Piece arc(double length, double radius, const Eigen::Vector3d &axis) { return Piece{length, radius, axis}; }

    /** Samples a C¹ chain of pieces from \e start along \e tangent at \e elements equal cells [mm]. */
    inline CenterLine sampledCurve(const std::vector<Piece> &pieces, const Eigen::Vector3d &start,
                                   const Eigen::Vector3d &tangent, int elements)
    {
        double total = 0.0;
        for (const Piece &piece : pieces)
            total += piece.length;
        CenterLine line;
        for (int i = 0; i <= elements; ++i)
        {
            double s = total * i / elements;
            Eigen::Vector3d p = start;
            Eigen::Vector3d t = tangent;
            for (const Piece &piece : pieces)
            {
                const double run = std::min(s, piece.length);
                if (piece.radius == 0.0)
                    p += run * t;
                else
                {
                    const Eigen::Vector3d toCenter = piece.axis.cross(t);
                    const double angle = run / piece.radius;
                    const Eigen::Vector3d center = p + piece.radius * toCenter;
                    const Eigen::AngleAxisd turn(angle, piece.axis);
                    p = center + turn * (p - center);
                    t = turn * t;
                }
                s -= run;
                if (s <= 0.0)
                    break;
            }
            line.nodes.push_back(p);
            line.arcLength.push_back(i == elements ? total : total * i / elements);
            if (i == 0)
                line.startTangent = t;
            if (i == elements)
                line.endTangent = t.normalized();
        }
        return line;
    }

    /** A straight centre-line of \e length [mm] along +x from the origin. */
    inline CenterLine straightLine(double length, int elements)
    {
        return sampledCurve({line(length)}, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(),
                            elements);
    }

    /** The paper's hose: EI = 0.48 N m², 0.49 kg/m, outer radius \e radiusMm [mm]; EA, GA of the solid section. */
    inline RodProperties hose(double radiusMm)
    {
        RodProperties properties;
        properties.bendingStiffness = 0.48;
        properties.massPerLength = 0.49;
        properties.radius = radiusMm;
        return properties;
    }

    /** EI = \e bending, GJ = EI / 1.3, EA and GA of the solid section of radius 5 mm (EA = 4 EI / r²),
        mass from α = q L³ / EI. */
    inline RodProperties beamProperties(double bending, double alpha, double lengthMetres, double gravity = 9.81)
    {
        RodProperties properties;
        properties.bendingStiffness = bending;
        properties.massPerLength = alpha * bending / (gravity * lengthMetres * lengthMetres * lengthMetres);
        properties.radius = 5.0;
        return properties;
    }
}  // namespace flexroute::test

#endif
