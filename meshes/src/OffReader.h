#ifndef FLEXROUTE_MESHES_SRC_OFFREADER_H
#define FLEXROUTE_MESHES_SRC_OFFREADER_H

#include <string>
#include <string_view>

#include "flexroute/meshes/TriangleMesh.h"

#include "MeshFile.h"

namespace flexroute
{
    /** \brief Reads Geomview OFF files (ASCII; the OFF, COFF, NOFF, CNOFF, STOFF headers, or no
        header) without assimp: assimp 5.2's OFF importer reads past its buffers on truncated
        files (found by tests/fuzz/mesh_loader_fuzzer).

        Vertex lines contribute their first three numbers (normals, colours and texture
        coordinates after them are ignored); faces with three or more corners become fans, faces
        with fewer carry no surface and are skipped. '#' starts a comment. */
    class OffReader
    {
    public:
        /** \brief True when the first word of \e text is an OFF header keyword. */
        static bool startsWithHeader(std::string_view text);

        /** \brief The triangles of the OFF file \e text (read from \e path).
            \throws InputError with key path \e keyPath + ".file" naming the line and what is
            wrong: 4OFF/nOFF/binary OFF, missing or impossible counts, a truncated vertex or face
            list, a number that does not parse, a face index out of range, or the caps of \e budget. */
        static TriangleMesh parse(std::string_view text, const std::string &path, const std::string &keyPath,
                                  const mesh_file::Budget &budget);
    };
}  // namespace flexroute

#endif
