#ifndef FLEXROUTE_MESHES_SRC_GLTFREADER_H
#define FLEXROUTE_MESHES_SRC_GLTFREADER_H

#include <string>
#include <string_view>

#include "flexroute/meshes/TriangleMesh.h"

#include "MeshFile.h"

namespace flexroute
{
    /** \brief Reads the triangles of glTF 2.0 files (.gltf JSON, .glb binary) without assimp, on
        nlohmann-json.

        What it reads: the default scene (`scene`, else the first, else every node without a
        parent), its node trees with their transforms (`matrix` or translation/rotation/scale), the
        meshes they place, and of each primitive its POSITION accessor (float, or the integer types
        of KHR_mesh_quantization, normalised or not), its indices (unsigned byte, short or int) and
        its mode (triangles, strip, fan; points and lines carry no surface). Accessors may be
        sparse. Buffers come from the GLB's binary chunk, `data:` URIs (base64) or files beside the
        glTF. Materials, textures, images, animations and skins are ignored; an image is never opened.

        What it refuses, each with a message naming the JSON path: JSON nested deeper than
        kMaxGltfJsonDepth, a node with two parents or a scene root with a parent (glTF node
        hierarchies are disjoint trees, so every node is visited at most once), more than
        kMaxGltfNodes nodes, any count or offset that reaches beyond its buffer, a buffer URI that
        is absolute, has a scheme other than `data:`, or resolves (symbolic links followed) outside
        the reference root, a referenced file that is not a regular file, required extensions that
        change the geometry (Draco, meshopt), and everything beyond the budget. */
    class GltfReader
    {
    public:
        /** \brief True when \e bytes starts with the GLB magic "glTF". */
        static bool isGlb(std::string_view bytes);

        /** \brief The triangles of the glTF or GLB file \e bytes, read from \e path; external
            buffers must lie in the folder tree \e referenceRoot ("" = \e path's folder) and take
            their bytes from \e budget.
            \throws InputError with key path \e keyPath + ".file". */
        static TriangleMesh parse(std::string_view bytes, const std::string &path, const std::string &keyPath,
                                  mesh_file::Budget &budget, const std::string &referenceRoot);
    };
}  // namespace flexroute

#endif
