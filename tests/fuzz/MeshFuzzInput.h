#ifndef FLEXROUTE_TESTS_FUZZ_MESHFUZZINPUT_H
#define FLEXROUTE_TESTS_FUZZ_MESHFUZZINPUT_H

// The layout of a mesh_loader_fuzzer input, shared with the regression test that replays them:
// byte 0 picks the file's extension (byte % 6; '0'..'5' = .stl .obj .ply .off .gltf .glb), the rest
// is the file.

#include <cstddef>

namespace flexroute::fuzzinput
{
    inline const char *const kMeshExtensions[] = {".stl", ".obj", ".ply", ".off", ".gltf", ".glb"};
    inline constexpr std::size_t kMeshExtensionCount = sizeof kMeshExtensions / sizeof kMeshExtensions[0];

    /** The extension byte 0 of an input picks. */
    inline const char *meshExtension(unsigned char first) { return kMeshExtensions[first % kMeshExtensionCount]; }
}  // namespace flexroute::fuzzinput

#endif
