#ifndef FLEXROUTE_MESHES_SRC_OBJREADER_H
#define FLEXROUTE_MESHES_SRC_OBJREADER_H

#include <string>
#include <string_view>

#include "flexroute/meshes/TriangleMesh.h"

#include "MeshFile.h"

namespace flexroute
{
    /** \brief Reads the geometry of Wavefront OBJ files without assimp: `v x y z [w | r g b]`
        vertices and `f` faces whose corners are `i`, `i/t`, `i//n` or `i/t/n` (1-based; negative
        indices count back from the last vertex so far). Faces of more than three corners become
        fans. Everything else (texture coordinates, normals, groups, smoothing, `l` and `p`
        elements, materials) carries no surface and is skipped: `mtllib` files are never opened.
        A line ending in a backslash continues on the next. '#' starts a comment. */
    class ObjReader
    {
    public:
        /** \brief The triangles of the OBJ file \e text (read from \e path).
            \throws InputError with key path \e keyPath + ".file" naming the line and what is
            wrong (a coordinate or index that does not parse, an index of 0 or out of range), or the
            triangle/vertex cap of \e budget. */
        static TriangleMesh parse(std::string_view text, const std::string &path, const std::string &keyPath,
                                  const mesh_file::Budget &budget);
    };
}  // namespace flexroute

#endif
