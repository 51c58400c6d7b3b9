#ifndef FLEXROUTE_SCENES_MESHBUILDER_H
#define FLEXROUTE_SCENES_MESHBUILDER_H

#include "flexroute/scenes/TriangleSoup.h"

#include <Eigen/Core>

#include <vector>

namespace flexroute::scenes
{
    /** \brief Tessellates simple solids and surfaces into a TriangleSoup: subdivided boxes, parametric
        surfaces, surfaces of revolution (cylinders, pulleys, bolts), tubes swept along a polyline with
        rotation-minimising frames, and zigzag fin strips. Every emitted triangle's corners depend
        only on the arguments, so the output is deterministic. */
    class MeshBuilder
    {
    public:
        /** \brief Builds into \e soup, which must outlive the builder. */
        explicit MeshBuilder(TriangleSoup &soup) : soup_(soup)
        {
        }

        /** \brief A solid box with centre \e center, half sizes \e halfSize along the columns of the
            rotation \e axes; each face is split into square-ish cells of at most \e cellSize.
            \throws flexroute::InvalidArgument for a non-positive half size or cell size. */
        void box(const Eigen::Vector3d &center, const Eigen::Vector3d &halfSize, const Eigen::Matrix3d &axes,
                 double cellSize);

        /** \brief An axis-aligned box from \e low to \e high (see box()). */
        void alignedBox(const Eigen::Vector3d &low, const Eigen::Vector3d &high, double cellSize);

        /** \brief The grid surface f(u, v) for u, v in [0, 1], \e nu by \e nv quads (each >= 1). */
        template <typename Surface>
        void surface(const Surface &f, int nu, int nv)
        {
            std::vector<Eigen::Vector3d> previous(static_cast<std::size_t>(nv) + 1), current(previous.size());
            for (int j = 0; j <= nv; ++j)
                previous[static_cast<std::size_t>(j)] = f(0.0, double(j) / nv);
            for (int i = 1; i <= nu; ++i)
            {
                const double u = double(i) / nu;
                for (int j = 0; j <= nv; ++j)
                    current[static_cast<std::size_t>(j)] = f(u, double(j) / nv);
                for (std::size_t j = 0; j < static_cast<std::size_t>(nv); ++j)
                    soup_.addQuad(previous[j], current[j], current[j + 1], previous[j + 1]);
                previous.swap(current);
            }
        }

        /** \brief The surface of revolution of \e profile, a list of (radius, height) points with
            radius >= 0, around the line through \e base along \e axis, in \e segments sectors. A profile
            point with radius 0 closes the surface there with a fan, so a closed profile
            (0, h0) ... (0, h1) gives a closed solid. Six segments give a hexagonal prism (bolt heads).
            \throws flexroute::InvalidArgument for a zero axis, fewer than 3 segments, fewer than 2 profile
            points or a negative radius. */
        void revolve(const Eigen::Vector3d &base, const Eigen::Vector3d &axis,
                     const std::vector<Eigen::Vector2d> &profile, int segments, double startAngle = 0.0);

        /** \brief A solid capped cylinder of \e radius from \e base along \e axis for \e length. */
        void cylinder(const Eigen::Vector3d &base, const Eigen::Vector3d &axis, double radius, double length,
                      int segments);

        /** \brief A tube of \e radius with \e sides facets swept along the polyline \e centerLine
            (rotation-minimising frames, so it does not twist), closed with flat end caps if \e capped.
            \throws flexroute::InvalidArgument for fewer than 2 points, coincident consecutive points,
            fewer than 3 sides or a non-positive radius. */
        void tube(const std::vector<Eigen::Vector3d> &centerLine, double radius, int sides, bool capped);

        /** \brief A corrugated fin strip: a zigzag surface that starts at \e origin, advances along
            \e along for \e length in half-waves of \e pitch / 2, alternates between heights 0 and
            \e height along \e up, and extends \e width along \e across.
            \throws flexroute::InvalidArgument for a non-positive length, pitch or width. */
        void zigzagStrip(const Eigen::Vector3d &origin, const Eigen::Vector3d &along, const Eigen::Vector3d &up,
                         const Eigen::Vector3d &across, double length, double height, double width, double pitch);

        /** \brief A unit vector perpendicular to the non-zero vector \e axis (deterministic choice). */
        static Eigen::Vector3d perpendicular(const Eigen::Vector3d &axis);

    private:
        TriangleSoup &soup_;
    };
}  // namespace flexroute::scenes

#endif
