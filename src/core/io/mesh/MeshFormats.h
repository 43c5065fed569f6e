#pragma once
// Internal to dermis_io: the entry points of the mesh format loaders, which loadMesh
// (MeshLoader.cpp) dispatches to, and what the loaders share: the messages for a mesh
// without UVs or normals, and a library's error text condensed to one line.
#include <filesystem>
#include <string>

#include "dermis/asset/Mesh.h"

namespace dermis::io::detail {

inline constexpr const char* kNoUvsMessage =
    "{}: mesh has no TEXCOORD_0 / vt; texture-space diffusion needs UVs";
inline constexpr const char* kNoNormalsMessage =
    "{}: mesh has no NORMAL / vn; dermis needs vertex normals (export them with the mesh)";

// A library's multi-line message as one line of at most ~300 characters.
inline std::string condense(const std::string& text) {
    std::string out;
    bool pendingSeparator = false;
    for (char c : text) {
        if (c == '\n' || c == '\r') {
            pendingSeparator = !out.empty();
            continue;
        }
        if (pendingSeparator) {
            out += "; ";
            pendingSeparator = false;
        }
        // Control bytes (from a corrupt file's text quoted by the parser) become '?'.
        const auto u = static_cast<unsigned char>(c);
        out += c == '\t' ? ' ' : (u < 0x20 || u == 0x7f) ? '?' : c;
    }
    while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
    if (out.size() > 300) out = out.substr(0, 297) + "...";
    return out.empty() ? std::string("no reason given") : out;
}

// .gltf / .glb (GltfMesh.cpp): see loadMesh (MeshLoader.h).
Mesh loadGltf(const std::filesystem::path& path);

// .obj (ObjLoader.cpp): see loadMesh (MeshLoader.h).
Mesh loadObj(const std::filesystem::path& path);

}  // namespace dermis::io::detail
