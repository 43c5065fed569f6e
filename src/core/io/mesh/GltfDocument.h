#pragma once
// Internal to dermis_io: a glTF document read into a tinygltf model (text or binary) after
// the document checks (nesting depth, extensionsRequired, buffer and image URIs, limits),
// node transforms, and accessors read with every byte range bounds-checked. Used by the
// glTF mesh and rig builders (GltfMesh.cpp, GltfRig.cpp).
//
// tinygltf comes from Debian's shared library (libtinygltf.so), which contains its
// implementation; libtinygltf in turn uses libstb for images. So this header includes
// declarations only: no TINYGLTF_IMPLEMENTATION or STB_*_IMPLEMENTATION may be defined
// anywhere in dermis.
#include <tiny_gltf.h>

#include <cstdint>
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <string>
#include <vector>

namespace dermis::io::detail {

// The glTF file at `path` (`file`: its name for messages) as tinygltf reads it; the binary
// container is recognised by its magic, whatever the extension says. Before tinygltf
// parses it, the document is checked (nesting depth, required extensions, every buffer and
// image uri); images are not decoded; tinygltf's file access is replaced by one that reads
// only regular files inside the glTF file's folder. Throws Error.
tinygltf::Model loadGltfModel(const std::filesystem::path& path, const std::string& file);

// A node's local transform: its matrix, or T * R * S from translation, rotation, scale.
// Throws Error (naming node `nodeIndex`) for arrays of the wrong size.
glm::dmat4 nodeTransform(const tinygltf::Node& node, const std::string& file, size_t nodeIndex);

class GltfReader {
public:
    GltfReader(const tinygltf::Model& model, std::string file);

    // `count * components` floats of accessor `index`, converted from its component type
    // (normalized integers map to [0, 1] / [−1, 1] as glTF specifies). Validates every
    // offset against the buffer before reading; applies sparse substitution.
    std::vector<float> readFloats(int index, int expectedType, const char* what) const;

    int componentType(int index, const char* what) const;

    std::vector<uint32_t> readIndices(int index) const;

    // The component types glTF 2.0 allows for a vertex attribute (§3.7.2.1), widened by
    // KHR_mesh_quantization when the file declares it. Throws Error naming the accessor.
    void checkVertexFormat(int index, const char* what) const;

private:
    static std::string componentTypeName(int t);

    const tinygltf::Accessor& accessor(int index, const char* what) const;

    // The bytes [offset, offset + stride * (count − 1) + elementSize) of buffer view
    // `viewIndex`, checked to lie inside the view and the view inside its buffer.
    const uint8_t* viewData(int viewIndex, uint64_t offset, uint64_t stride, uint64_t count,
                            uint64_t elementSize, int accessorIndex, const char* what) const;

    // Where an accessor's bytes are, every range checked against its buffer view and
    // buffer (and the count without a buffer view bounded) before anything is allocated
    // for acc.count elements: a 600-byte file that claims 2^28 vertices fails here.
    struct Layout {
        const uint8_t* base = nullptr;  // null: no buffer view, the values are zeros
        uint64_t stride = 0, elementSize = 0;
        const uint8_t* sparseIndices = nullptr;
        const uint8_t* sparseValues = nullptr;
        uint64_t sparseCount = 0, sparseIndexSize = 0;
        int sparseIndexType = 0;
    };

    Layout checkLayout(const tinygltf::Accessor& acc, int index, const char* what) const;

    template <typename Store>
    void forEachElement(const tinygltf::Accessor& acc, const Layout& l, int index, const char* what,
                        Store&& store) const;

    static uint32_t unsignedComponent(const uint8_t* p, int componentType);

    float component(const uint8_t* element, int c, int componentType, bool normalized,
                    int index) const;

    static const char* typeName(int type);

    const tinygltf::Model& mModel;
    std::string mFile;
    bool mQuantized = false;  // KHR_mesh_quantization declared
};

}  // namespace dermis::io::detail
