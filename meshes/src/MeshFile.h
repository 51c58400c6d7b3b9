#ifndef FLEXROUTE_MESHES_SRC_MESHFILE_H
#define FLEXROUTE_MESHES_SRC_MESHFILE_H

// Internal: reading the files a mesh consists of (the mesh file itself, a glTF's buffers) safely,
// and the caps every mesh reader keeps to.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "flexroute/meshes/MeshReader.h"

namespace flexroute::mesh_file
{
    /** \brief What a reader may still produce and read: the limits of MeshLimits, less what earlier
        files of the same mesh used. */
    struct Budget
    {
        std::uintmax_t bytes;
        std::size_t triangles;      ///< still allowed (the scenario's earlier meshes used the rest)
        std::size_t vertices;
        std::size_t triangleLimit;  ///< MeshLimits::maxTriangles, for messages
    };

    /** \brief The budget of a fresh mesh under \e limits. */
    inline Budget budgetOf(const MeshLimits &limits)
    {
        return {limits.maxBytes, limits.maxTriangles, limits.maxVertices, limits.triangleLimit};
    }

    /** \brief "'<path>'" for messages (the file named as given). */
    std::string quotedPath(const std::string &path);

    /** \brief The whole of the regular file \e path, \e what ("mesh file", "glTF buffer file") in
        messages. The file is opened without blocking and checked with fstat before any byte is
        read, so a FIFO, a device or a directory is refused (never waited on), and a file larger
        than \e budget.bytes is refused before anything is allocated; the bytes read are taken
        from the budget.
        \throws InputError (key path \e keyPath + ".file") naming the file and the problem. */
    std::string readRegularFile(const std::string &path, const std::string &what, Budget &budget,
                                const std::string &keyPath);

    /** \brief Why \e path cannot be read as a file ("does not exist", "is a loop of symbolic
        links", "is a FIFO", ...), or "" when it is a regular file. */
    std::string whyNotARegularFile(const std::string &path);

    /** \brief Throws MeshTriangleLimitError when \e count exceeds \e budget.triangles. */
    void requireTriangles(std::uintmax_t count, const Budget &budget, const std::string &path,
                          const std::string &keyPath);
    /** \brief Throws the "more than N vertices" error when \e count exceeds \e budget.vertices. */
    void requireVertices(std::uintmax_t count, const Budget &budget, const std::string &path,
                         const std::string &keyPath);
}  // namespace flexroute::mesh_file

#endif
