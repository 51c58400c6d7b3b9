#include "flexroute/scenes/TriangleSoup.h"

#include "flexroute/scenes/FileOutput.h"
#include "flexroute/common/Errors.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace flexroute::scenes
{
    namespace
    {
        constexpr std::size_t headerBytes = 80;
        constexpr std::size_t recordBytes = 50;

        bool hostIsLittleEndian()
        {
            const std::uint32_t probe = 1;
            unsigned char first = 0;
            std::memcpy(&first, &probe, 1);
            return first == 1;
        }

        /** Writes \e value as 4 little-endian bytes at \e out. */
        void putLittleEndian(char *out, std::uint32_t value)
        {
            for (int i = 0; i < 4; ++i)
                out[i] = static_cast<char>((value >> (8 * i)) & 0xffu);
        }

        void putFloat(char *out, float value, bool littleEndianHost)
        {
            if (littleEndianHost)
            {
                std::memcpy(out, &value, 4);
                return;
            }
            std::uint32_t bits = 0;
            std::memcpy(&bits, &value, 4);
            putLittleEndian(out, bits);
        }

        /** Unit normal of the float triangle at \e p (9 floats), or zero when it is degenerate. */
        void triangleNormal(const float *p, float normal[3])
        {
            const double ux = double(p[3]) - p[0], uy = double(p[4]) - p[1], uz = double(p[5]) - p[2];
            const double vx = double(p[6]) - p[0], vy = double(p[7]) - p[1], vz = double(p[8]) - p[2];
            const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
            if (!(length > 1e-300))
            {
                normal[0] = normal[1] = normal[2] = 0.0f;
                return;
            }
            normal[0] = static_cast<float>(nx / length);
            normal[1] = static_cast<float>(ny / length);
            normal[2] = static_cast<float>(nz / length);
        }
    }  // namespace

    void TriangleSoup::reserve(std::size_t triangles)
    {
        coordinates_.reserve(9 * triangles);
    }

    void TriangleSoup::addTriangle(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c)
    {
        for (const Eigen::Vector3d *corner : {&a, &b, &c})
            for (int i = 0; i < 3; ++i)
                coordinates_.push_back(static_cast<float>((*corner)[i]));
    }

    void TriangleSoup::addQuad(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                               const Eigen::Vector3d &d)
    {
        addTriangle(a, b, c);
        addTriangle(a, c, d);
    }

    void TriangleSoup::append(const TriangleSoup &other)
    {
        coordinates_.insert(coordinates_.end(), other.coordinates_.begin(), other.coordinates_.end());
    }

    AxisAlignedBox TriangleSoup::bounds() const
    {
        AxisAlignedBox box;
        for (std::size_t i = 0; i + 2 < coordinates_.size(); i += 3)
            box.extend(Eigen::Vector3d(coordinates_[i], coordinates_[i + 1], coordinates_[i + 2]));
        return box;
    }

    void TriangleSoup::checkStlHeader(const std::string &header) const
    {
        if (header.compare(0, 5, "solid") == 0)
            throw InvalidArgument("STL header '" + header + "' starts with \"solid\", which marks ASCII STL");
        if (size() > std::numeric_limits<std::uint32_t>::max())
            throw InvalidArgument("binary STL holds at most 2^32 - 1 triangles, got " + std::to_string(size()));
    }

    void TriangleSoup::encodeStlPreamble(const std::string &header, char *out) const
    {
        std::memset(out, ' ', headerBytes);
        std::memcpy(out, header.data(), std::min(header.size(), headerBytes));
        putLittleEndian(out + headerBytes, static_cast<std::uint32_t>(size()));
    }

    void TriangleSoup::encodeStlRecords(std::size_t first, std::size_t last, char *out) const
    {
        const bool littleEndianHost = hostIsLittleEndian();
        for (std::size_t t = first; t < last; ++t, out += recordBytes)
        {
            const float *p = &coordinates_[9 * t];
            float normal[3];
            triangleNormal(p, normal);
            if (littleEndianHost)
            {
                std::memcpy(out, normal, 12);
                std::memcpy(out + 12, p, 36);
            }
            else
            {
                for (int i = 0; i < 3; ++i)
                    putFloat(out + 4 * i, normal[i], false);
                for (int i = 0; i < 9; ++i)
                    putFloat(out + 12 + 4 * i, p[i], false);
            }
            out[48] = out[49] = '\0';  // attribute byte count
        }
    }

    std::vector<char> TriangleSoup::toBinaryStl(const std::string &header) const
    {
        checkStlHeader(header);
        std::vector<char> image(headerBytes + 4 + recordBytes * size());
        encodeStlPreamble(header, image.data());
        encodeStlRecords(0, size(), image.data() + headerBytes + 4);
        return image;
    }

    void TriangleSoup::writeBinaryStl(const std::string &path, const std::string &header) const
    {
        checkStlHeader(header);
        // Encoded in blocks so that a million triangles need no second 60 MB image in memory.
        constexpr std::size_t block = 65536;
        std::vector<char> buffer(recordBytes * block);
        writeFileAtomically(path, [&](std::ostream &out) {
            encodeStlPreamble(header, buffer.data());
            out.write(buffer.data(), headerBytes + 4);
            for (std::size_t first = 0; first < size(); first += block)
            {
                const std::size_t last = std::min(size(), first + block);
                encodeStlRecords(first, last, buffer.data());
                out.write(buffer.data(), static_cast<std::streamsize>(recordBytes * (last - first)));
            }
        });
    }
}  // namespace flexroute::scenes
