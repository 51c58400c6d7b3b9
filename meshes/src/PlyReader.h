#ifndef FLEXROUTE_MESHES_SRC_PLYREADER_H
#define FLEXROUTE_MESHES_SRC_PLYREADER_H

#include <string>
#include <string_view>

#include "flexroute/meshes/TriangleMesh.h"

#include "MeshFile.h"

namespace flexroute
{
    /** \brief Reads PLY files (ASCII, binary little- and big-endian) without assimp: assimp 5.2's PLY
        importer hangs on a header without end_header, aborts on a malformed face, leaks on others
        and spends a minute and 7 GiB on a 200-byte file whose face claims 33 million corners (all
        found by tests/fuzz/mesh_loader_fuzzer).

        Takes the x, y, z properties of the "vertex" element and the "vertex_indices" (or
        "vertex_index") list of the "face" element; every other element and property is skipped.
        Faces with three or more corners become fans, faces with fewer carry no surface. Every count
        is checked against the bytes left in the file before anything is allocated for it. */
    class PlyReader
    {
    public:
        /** \brief True when \e text starts with the magic word "ply" (any case, as assimp takes it). */
        static bool startsWithMagic(std::string_view text);

        /** \brief The triangles of the PLY file \e text (read from \e path).
            \throws InputError with key path \e keyPath + ".file" naming what is wrong: a header
            without end_header, an unknown format or type, a missing vertex element or
            coordinate, counts the file cannot hold, a truncated body, a number that does not parse,
            a vertex index out of range, or the caps of \e budget. */
        static TriangleMesh parse(std::string_view text, const std::string &path, const std::string &keyPath,
                                  const mesh_file::Budget &budget);
    };
}  // namespace flexroute

#endif
