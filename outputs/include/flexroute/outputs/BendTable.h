#ifndef FLEXROUTE_OUTPUTS_BENDTABLE_H
#define FLEXROUTE_OUTPUTS_BENDTABLE_H

#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexroute/geometry/CurvePiece.h"
#include "flexroute/geometry/Route.h"

namespace flexroute
{
    /** \brief One bend of a bend table (tube-bender view of an arc). */
    struct Bend
    {
        Eigen::Vector3d corner{Eigen::Vector3d::Zero()};  ///< intersection of the two legs' lines (XYZ point)
        double radius{0.0};         ///< centre-line radius CLR [mm]
        double angle{0.0};          ///< A: bend angle [rad], in (0, π)
        double rotation{0.0};       ///< R: plane rotation relative to the previous bend [rad], in (−π, π]
        double feed{0.0};           ///< L: straight between the previous tangent point and this bend [mm]
        double tangentLength{0.0};  ///< CLR·tan(A/2) [mm]
        Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};  ///< n_i = unit(d_i × d_{i+1})
    };

    /** \brief The bend table of a route: XYZ (polyline corners with CLR) and LRA (feed, rotation, angle).

        Sign convention of R: R_i is the signed angle from n_{i−1} to n_i measured right-handedly
        about the tube axis d_i (the direction of the straight feeding bend i); R_1 = 0. */
    struct BendTable
    {
        Eigen::Vector3d startPoint{Eigen::Vector3d::Zero()};
        Eigen::Vector3d endPoint{Eigen::Vector3d::Zero()};
        std::vector<Bend> bends;
        double finalStraight{0.0};  ///< straight after the last bend (the whole length without bends) [mm]
        double cutLength{0.0};      ///< Σ L + final straight + Σ CLR·A [mm]
    };

    /** \brief The bend table of a chain of pieces (C¹, start to goal). Zero-length pieces are ignored,
        consecutive lines merged, and consecutive arcs on the same circle (same center, normal and
        radius, combined angle < π) merged into one bend.
        \throws InvalidArgument if \e pieces is empty or holds a non-finite value. */
    BendTable computeBendTable(const std::vector<CurvePiece> &pieces);

    /** \brief computeBendTable(route.pieces()). \throws InvalidArgument for an empty route. */
    BendTable computeBendTable(const Route &route);

    /** \brief bends.csv: comment header lines (units, the R sign convention), the XYZ rows
        (`XYZ,index,x,y,z,clr`, end points with an empty clr), the LRA rows (`LRA,index,L,R,A,clr`,
        then `LRA,final,L,,,`) and `CUT,length,<cut length>`. Lengths in mm, angles in degrees,
        6 decimals. */
    std::string bendTableCsv(const BendTable &table);
}  // namespace flexroute

#endif
