// Meshes: dermis::io::loadMesh on a .obj file (tinygltf / tinyobjloader, then dermis's
// own validation, conversion and MikkTSpace tangents).
#include <cstddef>
#include <cstdint>

#include "FuzzSupport.h"
#include "dermis/base/Error.h"
#include "dermis/io/mesh/MeshLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto path = dermis::fuzz::writeInput("input.obj", data, size);
    try {
        (void)dermis::io::loadMesh(path);
    } catch (const dermis::Error&) {
    }
    return 0;
}
