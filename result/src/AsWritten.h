// Internal: the values route.json can hold, shared by the builder, the reader and the verifier so that
// a built result, the same result read back from its file, and what the verifier rebuilds agree exactly.
#ifndef FLEXROUTE_RESULT_ASWRITTEN_H
#define FLEXROUTE_RESULT_ASWRITTEN_H

#include <vector>

#include "flexroute/geometry/CurvePiece.h"

namespace flexroute::detail
{
    /** \brief A real figure as route.json holds it: itself when finite, else +inf (written as null). */
    double asWrittenNumber(double value);

    /** \brief A line from the keys route.json writes (start, end, length); tangent = the chord's direction. */
    CurvePiece lineAsWritten(const Eigen::Vector3d &start, const Eigen::Vector3d &end, double length);

    /** \brief An arc from the keys route.json writes; tangents = normal × (point − center), normalised. */
    CurvePiece arcAsWritten(const Eigen::Vector3d &start, const Eigen::Vector3d &end, const Eigen::Vector3d &center,
                            const Eigen::Vector3d &normal, double radius, double angle, double length);

    /** \brief \e piece reduced to the keys route.json writes, its tangents derived from them again. */
    CurvePiece asWritten(const CurvePiece &piece);

    /** \brief asWritten() of every piece. */
    std::vector<CurvePiece> asWritten(const std::vector<CurvePiece> &pieces);

    /** \brief Curvature at s of the chain \e pieces: of the piece holding s, the earlier one at a joint. */
    double curvatureAt(const std::vector<CurvePiece> &pieces, double s);
}  // namespace flexroute::detail

#endif
