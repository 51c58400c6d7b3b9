#ifndef FLEXROUTE_SCENES_TRIANGLESOUP_H
#define FLEXROUTE_SCENES_TRIANGLESOUP_H

#include "flexroute/scenes/AxisAlignedBox.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace flexroute::scenes
{
    /** \brief An unindexed list of triangles in single precision, exactly what a binary STL holds.
        Coordinates are rounded to float when added, so every query on the soup sees the values that
        are written to the file. Triangles may be degenerate; no topology is implied. */
    class TriangleSoup
    {
    public:
        /** \brief Reserves room for \e triangles triangles. */
        void reserve(std::size_t triangles);

        /** \brief Appends the triangle (a, b, c); its front side is counter-clockwise. */
        void addTriangle(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c);

        /** \brief Appends the planar or nearly planar quad a-b-c-d as triangles (a, b, c), (a, c, d). */
        void addQuad(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                     const Eigen::Vector3d &d);

        /** \brief Appends every triangle of \e other. */
        void append(const TriangleSoup &other);

        /** \brief The number of triangles. */
        std::size_t size() const
        {
            return coordinates_.size() / 9;
        }

        /** \brief Corner \e corner (0, 1 or 2) of triangle \e triangle, widened to double.
            Precondition: triangle < size(), corner < 3 (not checked). */
        Eigen::Vector3d vertex(std::size_t triangle, int corner) const
        {
            const float *p = &coordinates_[9 * triangle + 3 * static_cast<std::size_t>(corner)];
            return {p[0], p[1], p[2]};
        }

        /** \brief The nine floats of all triangles, triangle after triangle (x, y, z per corner). */
        const std::vector<float> &coordinates() const
        {
            return coordinates_;
        }

        /** \brief The bounding box of all corners (empty for an empty soup). */
        AxisAlignedBox bounds() const;

        /** \brief The binary STL image: an 80-byte header (\e header truncated or padded with spaces;
            it must not start with "solid", which readers take for ASCII STL), the little-endian
            triangle count, then 50 bytes per triangle (unit normal or zero for a degenerate
            triangle, three corners, a zero attribute word).
            \throws flexroute::InvalidArgument if \e header starts with "solid" or the soup holds more
            than 2^32 - 1 triangles. */
        std::vector<char> toBinaryStl(const std::string &header) const;

        /** \brief Writes toBinaryStl(header) to \e path, through a temporary file renamed at the end so
            that no partial file is left behind on failure.
            \throws flexroute::scenes::SceneError if the file cannot be written. */
        void writeBinaryStl(const std::string &path, const std::string &header) const;

    private:
        void checkStlHeader(const std::string &header) const;
        void encodeStlPreamble(const std::string &header, char *out) const;
        void encodeStlRecords(std::size_t first, std::size_t last, char *out) const;

        std::vector<float> coordinates_;
    };
}  // namespace flexroute::scenes

#endif
