#ifndef FLEXROUTE_MESHES_SRC_STLREADER_H
#define FLEXROUTE_MESHES_SRC_STLREADER_H

#include <string>
#include <string_view>

#include "flexroute/meshes/TriangleMesh.h"

#include "MeshFile.h"

namespace flexroute
{
    /** \brief Reads STL files, binary and ASCII, without assimp.

        Binary: an 80-byte header, a 32-bit triangle count and 50 bytes per triangle; a file is
        binary exactly when its size is 84 + 50 · count (whatever its header says; exporters write
        "solid" there too). ASCII: `solid [name]`, then facets `facet normal n n n` / `outer loop` /
        `vertex x y z` ... / `endloop` / `endfacet`, and `endsolid [name]`; several solids may
        follow each other. A loop of more than three vertices becomes a fan. Stored normals are
        ignored. */
    class StlReader
    {
    public:
        /** \brief True when \e bytes has the size of a binary STL with the count of its header. */
        static bool isBinary(std::string_view bytes);

        /** \brief The triangles of the STL file \e bytes (read from \e path).
            \throws InputError with key path \e keyPath + ".file" naming the line and what is
            wrong, or the triangle/vertex cap of \e budget. */
        static TriangleMesh parse(std::string_view bytes, const std::string &path, const std::string &keyPath,
                                  const mesh_file::Budget &budget);
    };
}  // namespace flexroute

#endif
