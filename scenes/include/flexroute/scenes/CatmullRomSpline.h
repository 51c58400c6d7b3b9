#ifndef FLEXROUTE_SCENES_CATMULLROMSPLINE_H
#define FLEXROUTE_SCENES_CATMULLROMSPLINE_H

#include <Eigen/Core>

#include <vector>

namespace flexroute::scenes
{
    /** \brief A centripetal Catmull-Rom spline (alpha = 1/2) through a list of control points: a smooth
        (C1) curve that passes through every point and, unlike the uniform variant, never forms cusps
        or self-loops within a span. The end spans use mirrored phantom points. */
    class CatmullRomSpline
    {
    public:
        /** \brief The spline through \e points.
            \throws flexroute::InvalidArgument for fewer than 2 points or two consecutive points closer
            than 1e-6 mm. */
        explicit CatmullRomSpline(std::vector<Eigen::Vector3d> points);

        /** \brief Points along the curve, including both ends: each span is cut into
            ceil(chord / step) equal parameter steps.
            \throws flexroute::InvalidArgument for a non-positive step. */
        std::vector<Eigen::Vector3d> sample(double step) const;

    private:
        Eigen::Vector3d evaluate(std::size_t span, double fraction) const;

        std::vector<Eigen::Vector3d> points_;  // with one phantom point at each end
    };
}  // namespace flexroute::scenes

#endif
