// loadMesh: a mesh file to its format's loader, chosen by the extension.
#include "dermis/io/mesh/MeshLoader.h"

#include <string>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/base/MessageText.h"
#include "mesh/MeshFormats.h"

namespace dermis::io {
namespace fs = std::filesystem;

Mesh loadMesh(const fs::path& path) {
    const std::string ext = base::lowerExtension(path);
    if (ext == ".gltf" || ext == ".glb") return detail::loadGltf(path);
    if (ext == ".obj") return detail::loadObj(path);
    throw Error("{}: unsupported mesh format {} (expected .gltf, .glb or .obj)",
                base::displayPath(path), base::quotedInput(ext));
}

}  // namespace dermis::io
