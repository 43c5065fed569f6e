#include "core/io/MeshLoader.h"

// tinygltf and tinyobjloader come from Debian's shared libraries (libtinygltf.so,
// libtinyobjloader.so), which contain their implementations; libtinygltf in turn uses
// libstb for images. So this file includes declarations only: no TINYGLTF_IMPLEMENTATION,
// TINYOBJLOADER_IMPLEMENTATION or STB_*_IMPLEMENTATION may be defined anywhere in dermis.
#include <tiny_gltf.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "core/io/Image.h"
#include "core/io/JsonDepth.h"
#include "core/io/MessageText.h"
#include "core/io/MikkTSpace.h"
#include "core/physics/Error.h"
#include "core/scene/Rig.h"

namespace dermis::io {
namespace fs = std::filesystem;

namespace {

// Guards against absurd element counts in hostile files before anything is allocated:
// 2^28 vertices is 16 GiB of dermis::Vertex, far beyond any mesh this renderer takes.
constexpr uint64_t kMaxElements = uint64_t(1) << 28;
// An accessor without a buffer view is zeros (plus sparse values): its count costs no
// bytes in the file, so it is bounded on its own (1 Mi elements, 12 MiB of VEC3 floats).
constexpr uint64_t kMaxElementsWithoutBufferView = uint64_t(1) << 20;

const char* const kNoUvsMessage =
    "{}: mesh has no TEXCOORD_0 / vt; texture-space diffusion needs UVs";
const char* const kNoNormalsMessage =
    "{}: mesh has no NORMAL / vn; dermis needs vertex normals (export them with the mesh)";

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// A library's multi-line message as one line of at most ~300 characters.
std::string condense(const std::string& text) {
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

bool isFinite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A unit vector perpendicular to unit vector n: Gram–Schmidt of the axis least
// aligned with n.
glm::vec3 anyPerpendicular(const glm::vec3& n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(axis - n * glm::dot(n, axis));
}

// Checks a freshly assembled mesh, repairs what is harmless to repair, and fills in
// bounds. Throws Error for what is not.
void validateMesh(Mesh& mesh, const std::string& file) {
    if (mesh.vertices.empty() || mesh.indices.size() < 3)
        throw Error("{}: mesh has no triangles", file);
    if (mesh.indices.size() % 3 != 0)
        throw Error("{}: index count {} is not a multiple of 3", file, mesh.indices.size());
    const size_t vertexCount = mesh.vertices.size();
    for (size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= vertexCount)
            throw Error("{}: index {} (= {}) is out of range: the mesh has {} vertices", file, i,
                        mesh.indices[i], vertexCount);

    bool anyZeroNormal = false;
    for (size_t i = 0; i < vertexCount; ++i) {
        Vertex& v = mesh.vertices[i];
        if (!isFinite(v.posObject)) throw Error("{}: vertex {} has a NaN or Inf position", file, i);
        if (!isFinite(v.normalObject))
            throw Error("{}: vertex {} has a NaN or Inf normal", file, i);
        if (!std::isfinite(v.uv.x) || !std::isfinite(v.uv.y))
            throw Error("{}: vertex {} has a NaN or Inf UV", file, i);
        const float length = glm::length(v.normalObject);
        if (length > 1e-20f && std::isfinite(length)) {
            v.normalObject /= length;
        } else {
            v.normalObject = glm::vec3(0.0f);
            anyZeroNormal = true;
        }
    }
    // A few zero normals (degenerate scan vertices) should not block loading: they take
    // the area-weighted normal of the faces around them instead.
    if (anyZeroNormal) {
        std::vector<glm::vec3> faceSum(vertexCount, glm::vec3(0.0f));
        for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
            const glm::vec3 areaNormal =
                glm::cross(mesh.vertices[b].posObject - mesh.vertices[a].posObject,
                           mesh.vertices[c].posObject - mesh.vertices[a].posObject);
            faceSum[a] += areaNormal;
            faceSum[b] += areaNormal;
            faceSum[c] += areaNormal;
        }
        for (size_t i = 0; i < vertexCount; ++i) {
            Vertex& v = mesh.vertices[i];
            if (v.normalObject != glm::vec3(0.0f)) continue;
            const float length = glm::length(faceSum[i]);
            v.normalObject =
                length > 1e-30f && std::isfinite(length) ? faceSum[i] / length : glm::vec3(0, 0, 1);
        }
    }
    computeBounds(mesh);
}

// ---- glTF ----------------------------------------------------------------------

class GltfReader {
public:
    GltfReader(const tinygltf::Model& model, std::string file)
        : mModel(model), mFile(std::move(file)) {
        for (const auto* list : {&model.extensionsUsed, &model.extensionsRequired})
            for (const std::string& ext : *list)
                if (ext == "KHR_mesh_quantization") mQuantized = true;
    }

    // `count * components` floats of accessor `index`, converted from its component type
    // (normalized integers map to [0, 1] / [−1, 1] as glTF specifies). Validates every
    // offset against the buffer before reading; applies sparse substitution.
    std::vector<float> readFloats(int index, int expectedType, const char* what) const {
        const tinygltf::Accessor& acc = accessor(index, what);
        if (acc.type != expectedType)
            throw Error("{}: accessor {} ({}) has type {}, expected {}", mFile, index, what,
                        typeName(acc.type), typeName(expectedType));
        const int components = tinygltf::GetNumComponentsInType(uint32_t(acc.type));
        // Every byte range is checked before the output is allocated for acc.count.
        const Layout layout = checkLayout(acc, index, what);
        std::vector<float> out(size_t(acc.count) * size_t(components), 0.0f);
        auto store = [&](const uint8_t* element, size_t dst) {
            for (int c = 0; c < components; ++c)
                out[dst * size_t(components) + size_t(c)] =
                    component(element, c, acc.componentType, acc.normalized, index);
        };
        forEachElement(acc, layout, index, what, store);
        return out;
    }

    int componentType(int index, const char* what) const {
        return accessor(index, what).componentType;
    }

    std::vector<uint32_t> readIndices(int index) const {
        const tinygltf::Accessor& acc = accessor(index, "indices");
        if (acc.type != TINYGLTF_TYPE_SCALAR)
            throw Error("{}: accessor {} (indices) has type {}, expected SCALAR", mFile, index,
                        typeName(acc.type));
        if (acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            throw Error(
                "{}: accessor {} (indices) has component type {}, expected an unsigned "
                "integer type",
                mFile, index, acc.componentType);
        const Layout layout = checkLayout(acc, index, "indices");
        std::vector<uint32_t> out(acc.count, 0);
        forEachElement(acc, layout, index, "indices", [&](const uint8_t* element, size_t dst) {
            out[dst] = unsignedComponent(element, acc.componentType);
        });
        return out;
    }

    // The component types glTF 2.0 allows for a vertex attribute (§3.7.2.1), widened by
    // KHR_mesh_quantization when the file declares it. Throws Error naming the accessor.
    void checkVertexFormat(int index, const char* what) const {
        const bool quantized = mQuantized;
        const tinygltf::Accessor& acc = accessor(index, what);
        const int t = acc.componentType;
        const bool n = acc.normalized;
        const bool isFloat = t == TINYGLTF_COMPONENT_TYPE_FLOAT;
        const bool byteOrShort =
            t == TINYGLTF_COMPONENT_TYPE_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
            t == TINYGLTF_COMPONENT_TYPE_SHORT || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        const bool signedNormalized =
            n && (t == TINYGLTF_COMPONENT_TYPE_BYTE || t == TINYGLTF_COMPONENT_TYPE_SHORT);
        const bool unsignedNormalized = n && (t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                              t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
        const std::string_view name = what;
        bool core = isFloat, extension = false;
        const char* coreRule = "FLOAT";
        const char* extensionRule =
            "FLOAT or (normalized) BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT";
        if (name == "POSITION") {
            extension = byteOrShort;
        } else if (name == "NORMAL" || name == "TANGENT") {
            extension = signedNormalized;
            extensionRule = "FLOAT or normalized BYTE or SHORT";
        } else if (name.starts_with("TEXCOORD")) {
            core = isFloat || unsignedNormalized;
            coreRule = "FLOAT or normalized UNSIGNED_BYTE or UNSIGNED_SHORT";
            extension = byteOrShort;
        }
        if (core || (quantized && extension)) return;
        const std::string got = fmt::format("{}{}", n ? "normalized " : "", componentTypeName(t));
        if (quantized)
            throw Error(
                "{}: accessor {} ({}) has component type {}; with KHR_mesh_quantization {} must be "
                "{}",
                mFile, index, what, got, what, extensionRule);
        throw Error(
            "{}: accessor {} ({}) has component type {}; {} must be {} unless the file declares "
            "KHR_mesh_quantization",
            mFile, index, what, got, what, coreRule);
    }

private:
    static std::string componentTypeName(int t) {
        switch (t) {
            case TINYGLTF_COMPONENT_TYPE_BYTE:
                return "BYTE";
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                return "UNSIGNED_BYTE";
            case TINYGLTF_COMPONENT_TYPE_SHORT:
                return "SHORT";
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
                return "UNSIGNED_SHORT";
            case TINYGLTF_COMPONENT_TYPE_INT:
                return "INT";
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
                return "UNSIGNED_INT";
            case TINYGLTF_COMPONENT_TYPE_FLOAT:
                return "FLOAT";
            case TINYGLTF_COMPONENT_TYPE_DOUBLE:
                return "DOUBLE";
            default:
                return std::to_string(t);
        }
    }

    const tinygltf::Accessor& accessor(int index, const char* what) const {
        if (index < 0 || size_t(index) >= mModel.accessors.size())
            throw Error("{}: {} refers to accessor {}, but the file has {}", mFile, what, index,
                        mModel.accessors.size());
        const tinygltf::Accessor& acc = mModel.accessors[size_t(index)];
        if (tinygltf::GetNumComponentsInType(uint32_t(acc.type)) <= 0 ||
            tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType)) <= 0)
            throw Error("{}: accessor {} ({}) has an invalid type or component type", mFile, index,
                        what);
        if (acc.count > kMaxElements)
            throw Error("{}: accessor {} ({}) has {} elements, too many", mFile, index, what,
                        acc.count);
        return acc;
    }

    // The bytes [offset, offset + stride * (count − 1) + elementSize) of buffer view
    // `viewIndex`, checked to lie inside the view and the view inside its buffer.
    const uint8_t* viewData(int viewIndex, uint64_t offset, uint64_t stride, uint64_t count,
                            uint64_t elementSize, int accessorIndex, const char* what) const {
        if (viewIndex < 0 || size_t(viewIndex) >= mModel.bufferViews.size())
            throw Error("{}: accessor {} ({}) refers to buffer view {}, but the file has {}", mFile,
                        accessorIndex, what, viewIndex, mModel.bufferViews.size());
        const tinygltf::BufferView& view = mModel.bufferViews[size_t(viewIndex)];
        if (view.buffer < 0 || size_t(view.buffer) >= mModel.buffers.size())
            throw Error("{}: buffer view {} refers to buffer {}, but the file has {}", mFile,
                        viewIndex, view.buffer, mModel.buffers.size());
        const auto& data = mModel.buffers[size_t(view.buffer)].data;
        if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
            throw Error(
                "{}: buffer view {} (bytes {}..{}) lies outside its buffer of {} bytes "
                "(truncated file?)",
                mFile, viewIndex, view.byteOffset, uint64_t(view.byteOffset) + view.byteLength,
                data.size());
        if (count > 0) {
            // count ≤ 2^28 and stride ≤ 2^16 (checked by callers), so this cannot overflow.
            const uint64_t end = offset + stride * (count - 1) + elementSize;
            if (offset > view.byteLength || end > view.byteLength)
                throw Error(
                    "{}: accessor {} ({}) reads bytes {}..{} of buffer view {}, which "
                    "has {} (truncated file?)",
                    mFile, accessorIndex, what, offset, end, viewIndex, view.byteLength);
        }
        return data.data() + view.byteOffset + offset;
    }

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

    Layout checkLayout(const tinygltf::Accessor& acc, int index, const char* what) const {
        Layout l;
        const uint64_t componentSize =
            uint64_t(tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType)));
        l.elementSize =
            componentSize * uint64_t(tinygltf::GetNumComponentsInType(uint32_t(acc.type)));
        if (acc.bufferView >= 0) {
            if (size_t(acc.bufferView) >= mModel.bufferViews.size())
                throw Error("{}: accessor {} ({}) refers to buffer view {}, but the file has {}",
                            mFile, index, what, acc.bufferView, mModel.bufferViews.size());
            const tinygltf::BufferView& view = mModel.bufferViews[size_t(acc.bufferView)];
            l.stride = view.byteStride ? uint64_t(view.byteStride) : l.elementSize;
            if (l.stride < l.elementSize || l.stride > (1u << 16))
                throw Error("{}: accessor {} ({}) has byte stride {} for {}-byte elements", mFile,
                            index, what, l.stride, l.elementSize);
            l.base = viewData(acc.bufferView, acc.byteOffset, l.stride, acc.count, l.elementSize,
                              index, what);
        } else if (acc.count > kMaxElementsWithoutBufferView) {
            throw Error(
                "{}: accessor {} ({}) has {} elements but no buffer view (at most {} without "
                "one)",
                mFile, index, what, acc.count, kMaxElementsWithoutBufferView);
        }
        // No buffer view: the values are zeros (glTF 2.0 §3.6.2.3), then sparse ones.
        if (acc.sparse.isSparse) {
            const auto& sparse = acc.sparse;
            if (sparse.count < 0 || uint64_t(sparse.count) > acc.count)
                throw Error("{}: accessor {} ({}) has {} sparse values for {} elements", mFile,
                            index, what, sparse.count, acc.count);
            l.sparseIndexType = sparse.indices.componentType;
            l.sparseIndexSize = uint64_t(
                std::max(0, tinygltf::GetComponentSizeInBytes(uint32_t(l.sparseIndexType))));
            if (l.sparseIndexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                l.sparseIndexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                l.sparseIndexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
                throw Error("{}: accessor {} ({}) has sparse indices of component type {}", mFile,
                            index, what, l.sparseIndexType);
            l.sparseCount = uint64_t(sparse.count);
            l.sparseIndices = viewData(
                sparse.indices.bufferView, uint64_t(std::max(0, sparse.indices.byteOffset)),
                l.sparseIndexSize, l.sparseCount, l.sparseIndexSize, index, what);
            l.sparseValues =
                viewData(sparse.values.bufferView, uint64_t(std::max(0, sparse.values.byteOffset)),
                         l.elementSize, l.sparseCount, l.elementSize, index, what);
        }
        return l;
    }

    template <typename Store>
    void forEachElement(const tinygltf::Accessor& acc, const Layout& l, int index, const char* what,
                        Store&& store) const {
        if (l.base)
            for (size_t i = 0; i < acc.count; ++i) store(l.base + i * l.stride, i);
        for (uint64_t k = 0; k < l.sparseCount; ++k) {
            const uint32_t target =
                unsignedComponent(l.sparseIndices + k * l.sparseIndexSize, l.sparseIndexType);
            if (target >= acc.count)
                throw Error(
                    "{}: accessor {} ({}) has sparse index {} out of range ({} "
                    "elements)",
                    mFile, index, what, target, acc.count);
            store(l.sparseValues + k * l.elementSize, size_t(target));
        }
    }

    static uint32_t unsignedComponent(const uint8_t* p, int componentType) {
        switch (componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                return *p;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                uint16_t v;
                std::memcpy(&v, p, sizeof v);
                return v;
            }
            default: {
                uint32_t v;
                std::memcpy(&v, p, sizeof v);
                return v;
            }
        }
    }

    float component(const uint8_t* element, int c, int componentType, bool normalized,
                    int index) const {
        // memcpy: glTF data need not be aligned for the host.
        switch (componentType) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                float v;
                std::memcpy(&v, element + 4 * c, sizeof v);
                return v;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
                const float v = element[c];
                return normalized ? v / 255.0f : v;
            }
            case TINYGLTF_COMPONENT_TYPE_BYTE: {
                int8_t v;
                std::memcpy(&v, element + c, sizeof v);
                return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                uint16_t v;
                std::memcpy(&v, element + 2 * c, sizeof v);
                return normalized ? float(v) / 65535.0f : float(v);
            }
            case TINYGLTF_COMPONENT_TYPE_SHORT: {
                int16_t v;
                std::memcpy(&v, element + 2 * c, sizeof v);
                return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
                uint32_t v;
                std::memcpy(&v, element + 4 * c, sizeof v);
                return float(v);
            }
            default:
                throw Error(
                    "{}: accessor {} has component type {}, which vertex attributes "
                    "cannot use",
                    mFile, index, componentType);
        }
    }

    static const char* typeName(int type) {
        switch (type) {
            case TINYGLTF_TYPE_SCALAR:
                return "SCALAR";
            case TINYGLTF_TYPE_VEC2:
                return "VEC2";
            case TINYGLTF_TYPE_VEC3:
                return "VEC3";
            case TINYGLTF_TYPE_VEC4:
                return "VEC4";
            case TINYGLTF_TYPE_MAT2:
                return "MAT2";
            case TINYGLTF_TYPE_MAT3:
                return "MAT3";
            case TINYGLTF_TYPE_MAT4:
                return "MAT4";
            default:
                return "unknown";
        }
    }

    const tinygltf::Model& mModel;
    std::string mFile;
    bool mQuantized = false;  // KHR_mesh_quantization declared
};

// Meshes do not need texture images; skipping the decode keeps loads fast and makes a
// broken texture an error of the material loader, not of the mesh.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
    return true;
}

// glTF 2.0 §3.12: a loader must refuse a file that requires an extension it does not
// implement. dermis implements KHR_mesh_quantization (quantized attributes); it reads
// geometry only, but a required extension can change what the geometry means.
void checkRequiredExtensions(const std::vector<std::string>& required, const std::string& file) {
    for (const std::string& ext : required) {
        if (ext == "KHR_mesh_quantization") continue;
        const bool compression = ext == "KHR_draco_mesh_compression" ||
                                 ext == "EXT_meshopt_compression" ||
                                 ext == "KHR_meshopt_compression";
        throw Error("{}: glTF requires extension {}, which dermis does not support{}", file,
                    quotedInput(ext),
                    compression ? " (re-export without geometry compression)" : "");
    }
}

// The JSON of a .gltf, or the JSON chunk of a .glb; empty when the container is
// malformed (tinygltf then says how).
std::string_view gltfJsonText(const std::vector<uint8_t>& bytes, bool binary) {
    if (!binary) return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
    if (bytes.size() < 20) return {};
    uint32_t chunkLength = 0, chunkType = 0;
    std::memcpy(&chunkLength, bytes.data() + 12, 4);
    std::memcpy(&chunkType, bytes.data() + 16, 4);
    if (chunkType != 0x4E4F534Au || chunkLength > bytes.size() - 20) return {};
    return {reinterpret_cast<const char*>(bytes.data() + 20), chunkLength};
}

// A buffer's or image's uri: a data: URI, or a relative reference resolved inside the
// glTF file's folder. Refused: other schemes, absolute paths and '..' that leaves the
// folder (a file must not make dermis read /etc/passwd as geometry). Percent escapes are
// decoded first, as tinygltf decodes them.
void checkGltfUri(const std::string& uri, const std::string& where, const std::string& file) {
    if (tinygltf::IsDataURI(uri)) return;
    std::string decoded;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uint8_t(uri[i + 1])) &&
            std::isxdigit(uint8_t(uri[i + 2]))) {
            decoded += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            decoded += uri[i] == '+' ? ' ' : uri[i];
        }
    }
    auto refuse = [&](const char* why) {
        throw Error("{}: {} {} {}", file, where, quotedInput(uri), why);
    };
    if (decoded.empty()) refuse("is empty");
    if (decoded.find('\0') != std::string::npos) refuse("contains a NUL byte");
    const size_t colon = decoded.find(':');
    if (colon != std::string::npos && colon > 0 && std::isalpha(uint8_t(decoded[0])) &&
        decoded.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789+.-") == colon)
        refuse(
            "has a URI scheme; only data: URIs and file names relative to the glTF file are read");
    if (decoded[0] == '/' || decoded[0] == '\\')
        refuse("is an absolute path; a file it names must be relative to the glTF file's folder");
    const fs::path normal = fs::path(decoded).lexically_normal();
    if (normal.empty() || *normal.begin() == "..")
        refuse("leaves the glTF file's folder; the files it names must be inside it");
}

// Checks the glTF document before tinygltf reads it and the files it names: nesting
// depth (kMaxJsonDepth, counted by the parser before the deep levels are built; tinygltf
// recurses on extras), required extensions, and every buffer and image uri.
void checkGltfDocument(std::string_view text, const std::string& file) {
    if (text.empty()) return;
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(
            text.begin(), text.end(),
            [&file](int depth, nlohmann::json::parse_event_t e, nlohmann::json& parsed) {
                checkJsonDepth(depth, e, file);
                // Only these top-level members are kept; tinygltf reads the rest.
                if (e == nlohmann::json::parse_event_t::key && depth == 1) {
                    const auto& key = parsed.get_ref<const std::string&>();
                    return key == "extensionsRequired" || key == "buffers" || key == "images";
                }
                return true;
            });
    } catch (const nlohmann::json::exception&) {
        return;  // not JSON: tinygltf reports it
    }
    if (!doc.is_object()) return;
    if (const auto it = doc.find("extensionsRequired"); it != doc.end() && it->is_array()) {
        std::vector<std::string> required;
        for (const auto& e : *it)
            if (e.is_string()) required.push_back(e.get<std::string>());
        checkRequiredExtensions(required, file);
    }
    for (const char* list : {"buffers", "images"}) {
        const auto it = doc.find(list);
        if (it == doc.end() || !it->is_array()) continue;
        for (size_t i = 0; i < it->size(); ++i) {
            const auto& entry = (*it)[i];
            if (!entry.is_object()) continue;
            const auto uri = entry.find("uri");
            if (uri != entry.end() && uri->is_string())
                checkGltfUri(uri->get<std::string>(), fmt::format("{}[{}].uri", list, i), file);
        }
    }
}

// tinygltf's file access, replaced: no shell-style expansion of names, no fallback to
// the working folder, only files inside the glTF file's folder, read with
// readFileBytes (regular files only, size-limited: a uri naming a folder or /dev/zero is
// an error, not a read until memory runs out).
struct GltfFiles {
    fs::path folder;    // absolute, lexically normal
    std::string error;  // the first read error, for the message
};

bool insideFolder(const fs::path& folder, const std::string& name) {
    std::error_code ec;
    const fs::path abs = fs::absolute(name, ec).lexically_normal();
    if (ec) return false;
    const fs::path rel = abs.lexically_relative(folder);
    return !rel.empty() && *rel.begin() != "..";
}

bool gltfFileExists(const std::string& name, void* user) {
    const auto* files = static_cast<const GltfFiles*>(user);
    std::error_code ec;
    return insideFolder(files->folder, name) && fs::exists(name, ec);
}

std::string gltfExpandFilePath(const std::string& name, void*) {
    return name;
}

bool gltfReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& name,
                       void* user) {
    auto* files = static_cast<GltfFiles*>(user);
    try {
        if (!insideFolder(files->folder, name))
            throw Error("{}: outside the glTF file's folder", displayPath(name));
        *out = readFileBytes(name);
        return true;
    } catch (const Error& e) {
        if (files->error.empty()) files->error = e.what();
        if (err) *err += e.what();
        return false;
    }
}

bool gltfWriteWholeFile(std::string*, const std::string&, const std::vector<unsigned char>&,
                        void*) {
    return false;
}

glm::dmat4 nodeTransform(const tinygltf::Node& node, const std::string& file, size_t nodeIndex) {
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16)
            throw Error("{}: node {} has a matrix of {} numbers, expected 16", file, nodeIndex,
                        node.matrix.size());
        return glm::make_mat4(node.matrix.data());  // both column-major
    }
    glm::dmat4 m(1.0);
    if (!node.translation.empty()) {
        if (node.translation.size() != 3)
            throw Error("{}: node {} has a translation of {} numbers, expected 3", file, nodeIndex,
                        node.translation.size());
        m = glm::translate(
            m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4)
            throw Error("{}: node {} has a rotation of {} numbers, expected 4", file, nodeIndex,
                        node.rotation.size());
        // glTF stores quaternions as (x, y, z, w); glm's constructor takes (w, x, y, z).
        const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        m = m * glm::mat4_cast(glm::normalize(q));
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3)
            throw Error("{}: node {} has a scale of {} numbers, expected 3", file, nodeIndex,
                        node.scale.size());
        m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    return m;  // T * R * S, as glTF specifies
}

// Appends one glTF primitive, transformed to the mesh's object space by `world`.
// `hasTangent` records which vertices came with a usable TANGENT.
void appendPrimitive(const GltfReader& reader, const tinygltf::Primitive& prim,
                     const glm::dmat4& world, const std::string& file, Mesh& mesh,
                     std::vector<bool>& hasTangent) {
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
        return;  // points and lines are not surfaces: nothing to diffuse light over

    auto attribute = [&](const char* name) {
        const auto it = prim.attributes.find(name);
        return it == prim.attributes.end() ? -1 : it->second;
    };
    const int posIndex = attribute("POSITION"), normalIndex = attribute("NORMAL"),
              uvIndex = attribute("TEXCOORD_0"), tangentIndex = attribute("TANGENT");
    if (posIndex < 0) throw Error("{}: a mesh primitive has no POSITION", file);
    if (uvIndex < 0) throw Error(fmt::runtime(kNoUvsMessage), file);
    if (normalIndex < 0) throw Error(fmt::runtime(kNoNormalsMessage), file);

    reader.checkVertexFormat(posIndex, "POSITION");
    reader.checkVertexFormat(normalIndex, "NORMAL");
    reader.checkVertexFormat(uvIndex, "TEXCOORD_0");
    if (tangentIndex >= 0) reader.checkVertexFormat(tangentIndex, "TANGENT");
    const std::vector<float> positions =
        reader.readFloats(posIndex, TINYGLTF_TYPE_VEC3, "POSITION");
    const std::vector<float> normals = reader.readFloats(normalIndex, TINYGLTF_TYPE_VEC3, "NORMAL");
    const std::vector<float> uvs = reader.readFloats(uvIndex, TINYGLTF_TYPE_VEC2, "TEXCOORD_0");
    const std::vector<float> tangents =
        tangentIndex >= 0 ? reader.readFloats(tangentIndex, TINYGLTF_TYPE_VEC4, "TANGENT")
                          : std::vector<float>{};
    const size_t count = positions.size() / 3;
    if (normals.size() / 3 != count || uvs.size() / 2 != count ||
        (!tangents.empty() && tangents.size() / 4 != count))
        throw Error(
            "{}: a mesh primitive's attributes have different counts (POSITION {}, "
            "NORMAL {}, TEXCOORD_0 {})",
            file, count, normals.size() / 3, uvs.size() / 2);
    if (count == 0) return;

    std::vector<uint32_t> order;
    if (prim.indices >= 0) {
        order = reader.readIndices(prim.indices);
    } else {
        order.resize(count);
        for (size_t i = 0; i < count; ++i) order[i] = uint32_t(i);
    }
    for (size_t i = 0; i < order.size(); ++i)
        if (order[i] >= count)
            throw Error("{}: index {} (= {}) is out of range: the primitive has {} vertices", file,
                        i, order[i], count);

    // Triangle corners in glTF's winding for each mode (glTF 2.0 §3.7.2.1).
    std::vector<uint32_t> corners;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        corners.assign(order.begin(), order.begin() + ptrdiff_t(order.size() / 3 * 3));
    } else if (order.size() >= 3) {
        corners.reserve((order.size() - 2) * 3);
        for (size_t i = 0; i + 2 < order.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                const bool odd = i % 2 == 1;
                corners.insert(corners.end(),
                               {order[odd ? i + 1 : i], order[odd ? i : i + 1], order[i + 2]});
            } else {
                corners.insert(corners.end(), {order[i + 1], order[i + 2], order[0]});
            }
        }
    }

    const glm::dmat3 linear(world);
    const double det = glm::determinant(linear);
    if (!(std::abs(det) > 1e-300)) return;  // zero scale: the instance is invisible
    const glm::dmat3 normalMatrix = glm::inverseTranspose(linear);
    const bool mirrored = det < 0.0;

    if (uint64_t(mesh.vertices.size()) + count > std::numeric_limits<uint32_t>::max())
        throw Error("{}: mesh has more than 2^32 vertices", file);
    const uint32_t base = uint32_t(mesh.vertices.size());
    mesh.vertices.reserve(mesh.vertices.size() + count);
    for (size_t i = 0; i < count; ++i) {
        Vertex v;
        const glm::dvec3 p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
        v.posObject = glm::vec3(world * glm::dvec4(p, 1.0));
        const glm::dvec3 n(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
        v.normalObject = glm::vec3(normalMatrix * n);  // normalised in validateMesh
        v.uv = glm::vec2(uvs[2 * i], uvs[2 * i + 1]);
        bool usable = false;
        if (!tangents.empty()) {
            const glm::dvec3 t(tangents[4 * i], tangents[4 * i + 1], tangents[4 * i + 2]);
            const glm::vec3 tw = glm::vec3(linear * t);
            const float w = tangents[4 * i + 3];
            const float length = glm::length(tw);
            if (isFinite(tw) && std::isfinite(w) && length > 1e-20f) {
                // A mirroring transform flips the handedness of the tangent frame.
                v.tangentObject = glm::vec4(tw / length, (w < 0.0f) != mirrored ? -1.0f : 1.0f);
                usable = true;
            }
        }
        mesh.vertices.push_back(v);
        hasTangent.push_back(usable);
    }
    mesh.indices.reserve(mesh.indices.size() + corners.size());
    for (size_t t = 0; t + 2 < corners.size(); t += 3) {
        // glTF: a negative determinant reverses the winding (glTF 2.0 §3.7.4).
        mesh.indices.push_back(base + corners[t]);
        mesh.indices.push_back(base + corners[mirrored ? t + 2 : t + 1]);
        mesh.indices.push_back(base + corners[mirrored ? t + 1 : t + 2]);
    }
}

// ---- glTF skins, morph targets, animations (Rig.h) ---------------------------------

// One primitive as appended to the mesh: its vertices [base, base + count).
struct PrimitiveRecord {
    int node = -1, skin = -1, meshIndex = -1;
    const tinygltf::Primitive* prim = nullptr;
    glm::dmat4 world{1.0};
    uint32_t base = 0, count = 0;
};

void remapRigVertices(Rig& rig, const std::vector<uint32_t>& origin) {
    auto remap = [&origin](auto& v) {
        if (v.empty()) return;
        std::remove_reference_t<decltype(v)> out(origin.size());
        for (size_t i = 0; i < origin.size(); ++i) out[i] = v[origin[i]];
        v = std::move(out);
    };
    remap(rig.joints);
    remap(rig.weights);
    for (MorphTarget& m : rig.morphs) {
        remap(m.position);
        remap(m.normal);
        remap(m.tangent);
    }
}

glm::vec3 vec3At(const std::vector<float>& v, size_t i) {
    return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}

Rig buildRig(const tinygltf::Model& model, const GltfReader& reader,
             const std::vector<PrimitiveRecord>& records, const Mesh& mesh,
             const std::string& file) {
    Rig rig;
    const size_t nodeCount = model.nodes.size();
    const size_t vertexCount = mesh.vertices.size();
    // Nodes: rest transforms and parents.
    rig.nodes.resize(nodeCount);
    for (size_t i = 0; i < nodeCount; ++i) {
        const tinygltf::Node& node = model.nodes[i];
        RigNode& r = rig.nodes[i];
        r.name = node.name;
        const glm::dmat4 m = nodeTransform(node, file, i);  // validates the arrays' sizes
        if (!node.matrix.empty()) {
            r.hasMatrix = true;
            r.matrix = glm::mat4(m);
        } else {
            if (!node.translation.empty())
                r.translation = glm::vec3(
                    glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
            if (!node.rotation.empty())
                r.rotation = glm::normalize(glm::quat(glm::dquat(
                    node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2])));
            if (!node.scale.empty())
                r.scale = glm::vec3(glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
        }
        for (int child : node.children) {
            if (child < 0 || size_t(child) >= nodeCount)
                throw Error("{}: node {} has child {}, but the file has {} nodes", file, i, child,
                            nodeCount);
            if (rig.nodes[size_t(child)].parent >= 0 || size_t(child) == i)
                throw Error("{}: node {} has more than one parent; the hierarchy must be a tree",
                            file, child);
            rig.nodes[size_t(child)].parent = int(i);
        }
    }
    // Parents before children (iterative: no recursion on hostile depth).
    for (size_t i = 0; i < nodeCount; ++i) {
        if (rig.nodes[i].parent >= 0) continue;
        std::vector<int> stack{int(i)};
        while (!stack.empty()) {
            const int n = stack.back();
            stack.pop_back();
            rig.order.push_back(n);
            if (rig.order.size() > nodeCount)
                throw Error("{}: the node hierarchy has a cycle", file);
            for (int child : model.nodes[size_t(n)].children) stack.push_back(child);
        }
    }
    // Morph weights per node: node.weights, else mesh.weights, else zeros (glTF §3.7.2.2).
    for (const PrimitiveRecord& r : records) {
        if (r.node < 0) continue;
        const tinygltf::Mesh& m = model.meshes[size_t(r.meshIndex)];
        size_t targets = 0;
        for (const auto& p : m.primitives) targets = std::max(targets, p.targets.size());
        RigNode& n = rig.nodes[size_t(r.node)];
        if (targets == 0 || n.weights.size() == targets) continue;
        const std::vector<double>& given = !model.nodes[size_t(r.node)].weights.empty()
                                               ? model.nodes[size_t(r.node)].weights
                                               : m.weights;
        if (!given.empty() && given.size() != targets)
            throw Error("{}: mesh {} has {} morph targets but {} default weights", file,
                        r.meshIndex, targets, given.size());
        n.weights.assign(targets, 0.0f);
        for (size_t k = 0; k < given.size(); ++k) {
            if (!std::isfinite(given[k]))
                throw Error("{}: mesh {} has a NaN or Inf morph weight", file, r.meshIndex);
            n.weights[k] = float(given[k]);
        }
    }

    // Joints: one palette, each used skin's joints in turn, then the rigid nodes.
    rig.joints.assign(vertexCount, glm::uvec4(0));
    rig.weights.assign(vertexCount, glm::vec4(1, 0, 0, 0));
    std::vector<int> skinBase(model.skins.size(), -1);
    std::unordered_map<int, uint32_t> rigidEntry;
    int staticEntry = -1;
    for (const PrimitiveRecord& r : records) {
        if (r.skin < 0) continue;
        if (size_t(r.skin) >= model.skins.size())
            throw Error("{}: node {} refers to skin {}, but the file has {}", file, r.node, r.skin,
                        model.skins.size());
        if (skinBase[size_t(r.skin)] >= 0) continue;
        const tinygltf::Skin& skin = model.skins[size_t(r.skin)];
        if (skin.joints.empty()) throw Error("{}: skin {} has no joints", file, r.skin);
        if (rig.palette.size() + skin.joints.size() > size_t(kMaxJoints))
            throw Error(
                "{}: skin {} brings the mesh to {} joints, more than the GPU deformation "
                "supports ({})",
                file, r.skin, rig.palette.size() + skin.joints.size(), kMaxJoints);
        std::vector<float> ibm;
        if (skin.inverseBindMatrices >= 0) {
            ibm = reader.readFloats(skin.inverseBindMatrices, TINYGLTF_TYPE_MAT4,
                                    "inverseBindMatrices");
            if (ibm.size() / 16 < skin.joints.size())
                throw Error("{}: skin {} has {} joints but {} inverse bind matrices", file, r.skin,
                            skin.joints.size(), ibm.size() / 16);
        }  // absent: identity matrices (glTF §3.7.3.1)
        skinBase[size_t(r.skin)] = int(rig.palette.size());
        for (size_t j = 0; j < skin.joints.size(); ++j) {
            const int node = skin.joints[j];
            if (node < 0 || size_t(node) >= nodeCount)
                throw Error("{}: skin {} joint {} is node {}, but the file has {} nodes", file,
                            r.skin, j, node, nodeCount);
            JointRef ref{node, glm::mat4(1.0f)};
            if (!ibm.empty()) {
                ref.inverseBind = glm::make_mat4(&ibm[16 * j]);
                for (int c = 0; c < 16; ++c)
                    if (!std::isfinite(ibm[16 * j + size_t(c)]))
                        throw Error("{}: skin {} has a NaN or Inf inverse bind matrix", file,
                                    r.skin);
            }
            rig.palette.push_back(ref);
        }
        ++rig.skinCount;
    }
    auto attribute = [](const tinygltf::Primitive& p, const char* name) {
        const auto it = p.attributes.find(name);
        return it == p.attributes.end() ? -1 : it->second;
    };
    for (const PrimitiveRecord& r : records) {
        if (r.skin < 0) {
            // A rigid node's primitive follows its node: the vertices are baked at the rest
            // transform, so the joint matrix is global × rest⁻¹.
            if (r.node < 0) continue;
            auto [it, fresh] = rigidEntry.try_emplace(r.node, uint32_t(rig.palette.size()));
            if (fresh) {
                if (rig.palette.size() + 1 > size_t(kMaxJoints))
                    throw Error(
                        "{}: the mesh needs more than {} joints (skin joints and moving nodes), "
                        "more than the GPU deformation supports",
                        file, kMaxJoints);
                rig.palette.push_back({r.node, glm::mat4(glm::inverse(r.world))});
            }
            for (uint32_t v = 0; v < r.count; ++v) rig.joints[r.base + v] = glm::uvec4(it->second);
            continue;
        }
        const tinygltf::Primitive& p = *r.prim;
        if (attribute(p, "JOINTS_1") >= 0 || attribute(p, "WEIGHTS_1") >= 0)
            throw Error(
                "{}: a primitive of node {} has JOINTS_1 / WEIGHTS_1; dermis skins with at most 4 "
                "weights per vertex",
                file, r.node);
        const int jIndex = attribute(p, "JOINTS_0"), wIndex = attribute(p, "WEIGHTS_0");
        if (jIndex < 0 && wIndex < 0) {
            // glTF requires both on a skinned primitive; without either, the vertices stay in
            // the bind pose (as dermis always took skinned meshes): a palette entry that
            // never moves (node −1).
            if (staticEntry < 0) {
                if (rig.palette.size() + 1 > size_t(kMaxJoints))
                    throw Error(
                        "{}: the mesh needs more than {} joints, more than the GPU "
                        "deformation supports",
                        file, kMaxJoints);
                staticEntry = int(rig.palette.size());
                rig.palette.push_back({-1, glm::mat4(1.0f)});
            }
            for (uint32_t v = 0; v < r.count; ++v)
                rig.joints[r.base + v] = glm::uvec4(uint32_t(staticEntry));
            continue;
        }
        if (jIndex < 0 || wIndex < 0)
            throw Error("{}: node {} is skinned but its primitive has no {}", file, r.node,
                        jIndex < 0 ? "JOINTS_0" : "WEIGHTS_0");
        const int jType = reader.componentType(jIndex, "JOINTS_0");
        if (jType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            jType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
            throw Error("{}: accessor {} (JOINTS_0) must be UNSIGNED_BYTE or UNSIGNED_SHORT", file,
                        jIndex);
        const std::vector<float> js = reader.readFloats(jIndex, TINYGLTF_TYPE_VEC4, "JOINTS_0");
        const std::vector<float> ws = reader.readFloats(wIndex, TINYGLTF_TYPE_VEC4, "WEIGHTS_0");
        if (js.size() / 4 != r.count || ws.size() / 4 != r.count)
            throw Error(
                "{}: a skinned primitive of node {} has {} vertices but {} JOINTS_0 and {} "
                "WEIGHTS_0",
                file, r.node, r.count, js.size() / 4, ws.size() / 4);
        const tinygltf::Skin& skin = model.skins[size_t(r.skin)];
        const uint32_t base = uint32_t(skinBase[size_t(r.skin)]);
        for (uint32_t v = 0; v < r.count; ++v) {
            glm::vec4 w(ws[4 * v], ws[4 * v + 1], ws[4 * v + 2], ws[4 * v + 3]);
            float sum = 0.0f;
            for (int k = 0; k < 4; ++k) {
                if (!std::isfinite(w[k]) || w[k] < 0.0f)
                    throw Error("{}: vertex {} of node {} has a negative or NaN skin weight", file,
                                v, r.node);
                sum += w[k];
            }
            if (!(sum > 1e-6f))
                throw Error("{}: vertex {} of node {} has skin weights summing to 0", file, v,
                            r.node);
            w /= sum;
            glm::uvec4 j(0);
            for (int k = 0; k < 4; ++k) {
                const float index = js[4 * v + size_t(k)];
                if (w[k] > 0.0f && index >= float(skin.joints.size()))
                    throw Error("{}: vertex {} of node {} uses joint {}, but skin {} has {} joints",
                                file, v, r.node, index, r.skin, skin.joints.size());
                j[k] = w[k] > 0.0f ? base + uint32_t(index) : base;
            }
            rig.joints[r.base + v] = j;
            rig.weights[r.base + v] = w;
        }
    }

    // Morph targets: dense deltas, transformed like the vertices were. Bounded before any
    // is allocated: a hostile file with many vertices and targets would otherwise ask for
    // hundreds of GiB (2^24 vertex-targets: 32 targets of 512 Ki vertices, 0.6 GiB here).
    size_t targetCount = 0;
    for (const PrimitiveRecord& r : records) targetCount += r.prim->targets.size();
    if (targetCount > 0 && double(targetCount) * double(vertexCount) > double(1 << 24))
        throw Error(
            "{}: {} morph targets over {} vertices need {} vertex deltas, more than dermis takes "
            "({})",
            file, targetCount, vertexCount, double(targetCount) * double(vertexCount), 1 << 24);
    for (const PrimitiveRecord& r : records) {
        const glm::dmat3 linear(r.world);
        const glm::dmat3 normalMatrix = glm::inverseTranspose(linear);
        for (size_t t = 0; t < r.prim->targets.size(); ++t) {
            if (rig.morphs.size() >= size_t(kMaxMorphTargets))
                throw Error(
                    "{}: the mesh has more than {} morph targets, more than dermis supports", file,
                    kMaxMorphTargets);
            const auto& target = r.prim->targets[t];
            MorphTarget m;
            m.node = r.node;
            m.index = int(t);
            for (const auto& [name, index] : target) {
                std::vector<glm::vec3>* out = name == "POSITION"  ? &m.position
                                              : name == "NORMAL"  ? &m.normal
                                              : name == "TANGENT" ? &m.tangent
                                                                  : nullptr;
                if (!out) continue;  // other attributes (TEXCOORD_n, COLOR_n) do not move skin
                const std::vector<float> d =
                    reader.readFloats(index, TINYGLTF_TYPE_VEC3, "morph target");
                if (d.size() / 3 != r.count)
                    throw Error(
                        "{}: morph target {} ({}) of node {} has {} elements for {} vertices", file,
                        t, name, r.node, d.size() / 3, r.count);
                out->assign(vertexCount, glm::vec3(0.0f));
                const glm::dmat3& mat = name == "NORMAL" ? normalMatrix : linear;
                for (uint32_t v = 0; v < r.count; ++v) {
                    const glm::vec3 delta = glm::vec3(mat * glm::dvec3(vec3At(d, v)));
                    if (!isFinite(delta))
                        throw Error("{}: morph target {} ({}) has a NaN or Inf delta", file, t,
                                    name);
                    (*out)[r.base + v] = delta;
                }
            }
            rig.morphs.push_back(std::move(m));
        }
    }

    // Animations (glTF §3.11).
    for (size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& src = model.animations[a];
        Animation anim;
        anim.name = src.name;
        for (size_t s = 0; s < src.samplers.size(); ++s) {
            const auto& smp = src.samplers[s];
            AnimSampler out;
            if (smp.interpolation.empty() || smp.interpolation == "LINEAR")
                out.interpolation = Interpolation::Linear;
            else if (smp.interpolation == "STEP")
                out.interpolation = Interpolation::Step;
            else if (smp.interpolation == "CUBICSPLINE")
                out.interpolation = Interpolation::CubicSpline;
            else
                throw Error("{}: animation {} sampler {} has interpolation {}", file, a, s,
                            quotedInput(smp.interpolation));
            out.input = reader.readFloats(smp.input, TINYGLTF_TYPE_SCALAR, "animation input");
            if (out.input.empty())
                throw Error("{}: animation {} sampler {} has no keys", file, a, s);
            for (size_t k = 0; k < out.input.size(); ++k)
                if (!std::isfinite(out.input[k]) || (k > 0 && !(out.input[k] > out.input[k - 1])))
                    throw Error(
                        "{}: animation {} sampler {} has key times that are not finite and "
                        "strictly increasing",
                        file, a, s);
            anim.duration = std::max(anim.duration, out.input.back());
            anim.samplers.push_back(std::move(out));
        }
        for (size_t c = 0; c < src.channels.size(); ++c) {
            const auto& ch = src.channels[c];
            AnimChannel out;
            if (ch.sampler < 0 || size_t(ch.sampler) >= src.samplers.size())
                throw Error("{}: animation {} channel {} refers to sampler {}, but it has {}", file,
                            a, c, ch.sampler, src.samplers.size());
            if (ch.target_node < 0) continue;  // no target node: ignored (glTF §3.11)
            if (size_t(ch.target_node) >= nodeCount)
                throw Error("{}: animation {} channel {} targets node {}, but the file has {}",
                            file, a, c, ch.target_node, nodeCount);
            out.node = ch.target_node;
            out.sampler = ch.sampler;
            int components = 3, type = TINYGLTF_TYPE_VEC3;
            if (ch.target_path == "translation") {
                out.path = AnimPath::Translation;
            } else if (ch.target_path == "rotation") {
                out.path = AnimPath::Rotation;
                components = 4;
                type = TINYGLTF_TYPE_VEC4;
            } else if (ch.target_path == "scale") {
                out.path = AnimPath::Scale;
            } else if (ch.target_path == "weights") {
                out.path = AnimPath::Weights;
                components = int(rig.nodes[size_t(out.node)].weights.size());
                type = TINYGLTF_TYPE_SCALAR;
                if (components == 0)
                    throw Error(
                        "{}: animation {} channel {} animates the weights of node {}, which has "
                        "no morph targets",
                        file, a, c, out.node);
            } else {
                throw Error("{}: animation {} channel {} has target path {}", file, a, c,
                            quotedInput(ch.target_path));
            }
            if (rig.nodes[size_t(out.node)].hasMatrix && out.path != AnimPath::Weights)
                throw Error(
                    "{}: animation {} channel {} animates node {}, which has a matrix (glTF: "
                    "animated nodes use translation, rotation, scale)",
                    file, a, c, out.node);
            AnimSampler& smp = anim.samplers[size_t(ch.sampler)];
            const std::vector<float> values = reader.readFloats(
                src.samplers[size_t(ch.sampler)].output, type, "animation output");
            const size_t perKey =
                size_t(components) * (smp.interpolation == Interpolation::CubicSpline ? 3 : 1);
            if (values.size() != smp.input.size() * perKey)
                throw Error(
                    "{}: animation {} sampler {} has {} output numbers for {} keys (expected {})",
                    file, a, ch.sampler, values.size(), smp.input.size(),
                    smp.input.size() * perKey);
            for (float v : values)
                if (!std::isfinite(v))
                    throw Error("{}: animation {} sampler {} has a NaN or Inf output", file, a,
                                ch.sampler);
            if (!smp.output.empty() && smp.output != values)
                throw Error("{}: animation {} sampler {} is shared by channels of different types",
                            file, a, ch.sampler);
            smp.output = values;
            anim.channels.push_back(out);
        }
        rig.animations.push_back(std::move(anim));
    }
    return rig;
}

Mesh loadGltf(const fs::path& path) {
    const std::string file = displayPath(path);
    const std::vector<uint8_t> bytes = readFileBytes(path);
    if (bytes.empty()) throw Error("{}: cannot parse glTF (the file is empty)", file);
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        throw Error("{}: glTF file is too large", file);

    // The binary container is recognised by its magic, whatever the extension says.
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    checkGltfDocument(gltfJsonText(bytes, binary), file);

    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(&skipImage, nullptr);
    const std::string baseDir = path.has_parent_path() ? path.parent_path().string() : ".";
    GltfFiles files;
    {
        std::error_code ec;
        const fs::path abs = fs::absolute(baseDir, ec);
        files.folder = (ec ? fs::path(baseDir) : abs).lexically_normal();
    }
    gltf.SetFsCallbacks(tinygltf::FsCallbacks{&gltfFileExists, &gltfExpandFilePath,
                                              &gltfReadWholeFile, &gltfWriteWholeFile, &files});
    tinygltf::Model model;
    std::string err, warn;
    const bool ok =
        binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                           static_cast<unsigned int>(bytes.size()), baseDir)
               : gltf.LoadASCIIFromString(&model, &err, &warn,
                                          reinterpret_cast<const char*>(bytes.data()),
                                          static_cast<unsigned int>(bytes.size()), baseDir);
    if (!ok) {
        // A buffer file that could not be read says why in our words ("…/sub: is a folder").
        if (!files.error.empty())
            throw Error("{}: cannot read a buffer it names ({})", file, files.error);
        throw Error("{}: cannot parse glTF ({})", file, condense(err.empty() ? warn : err));
    }
    checkRequiredExtensions(model.extensionsRequired, file);

    GltfReader reader(model, file);
    Mesh mesh;
    mesh.name = path.filename().string();
    std::vector<bool> hasTangent;
    std::vector<PrimitiveRecord> records;
    auto appendMesh = [&](int meshIndex, const glm::dmat4& world, int node = -1, int skin = -1) {
        if (meshIndex < 0 || size_t(meshIndex) >= model.meshes.size())
            throw Error("{}: a node refers to mesh {}, but the file has {}", file, meshIndex,
                        model.meshes.size());
        for (const auto& prim : model.meshes[size_t(meshIndex)].primitives) {
            const size_t before = mesh.vertices.size();
            appendPrimitive(reader, prim, world, file, mesh, hasTangent);
            if (mesh.vertices.size() > before)
                records.push_back({node, skin, meshIndex, &prim, world, uint32_t(before),
                                   uint32_t(mesh.vertices.size() - before)});
        }
    };

    if (model.scenes.empty()) {
        // A file without scenes is a library of meshes; take them all, untransformed.
        for (size_t m = 0; m < model.meshes.size(); ++m) appendMesh(int(m), glm::dmat4(1.0));
    } else {
        const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (size_t(sceneIndex) >= model.scenes.size())
            throw Error("{}: default scene {} does not exist (the file has {})", file, sceneIndex,
                        model.scenes.size());
        // Iterative walk: a hostile file cannot overflow the stack, and a node reached
        // twice means the hierarchy is not a tree (which glTF requires) — or a cycle.
        std::vector<char> visited(model.nodes.size(), 0);
        std::vector<std::pair<int, glm::dmat4>> stack;
        for (int root : model.scenes[size_t(sceneIndex)].nodes)
            stack.emplace_back(root, glm::dmat4(1.0));
        while (!stack.empty()) {
            const auto [nodeIndex, parent] = stack.back();
            stack.pop_back();
            if (nodeIndex < 0 || size_t(nodeIndex) >= model.nodes.size())
                throw Error("{}: the scene refers to node {}, but the file has {}", file, nodeIndex,
                            model.nodes.size());
            if (visited[size_t(nodeIndex)])
                throw Error("{}: node {} is reached twice; the node hierarchy must be a tree", file,
                            nodeIndex);
            visited[size_t(nodeIndex)] = 1;
            const tinygltf::Node& node = model.nodes[size_t(nodeIndex)];
            const glm::dmat4 world = parent * nodeTransform(node, file, size_t(nodeIndex));
            // glTF: a skinned mesh's own node transform is ignored; in the bind pose its
            // vertices are where the file stores them.
            if (node.mesh >= 0)
                appendMesh(node.mesh, node.skin >= 0 ? glm::dmat4(1.0) : world, nodeIndex,
                           node.skin);
            for (int child : node.children) stack.emplace_back(child, world);
        }
    }
    if (mesh.vertices.empty() || mesh.indices.empty())
        throw Error("{}: glTF has no triangle meshes in its scene", file);

    validateMesh(mesh, file);
    // Skins, morph targets and animations, read before tangents are generated (which may
    // split vertices; the rig's per-vertex arrays follow the split below).
    std::shared_ptr<Rig> rig;
    const bool deforms = !model.animations.empty() ||
                         std::any_of(records.begin(), records.end(), [](const PrimitiveRecord& r) {
                             return r.skin >= 0 || !r.prim->targets.empty();
                         });
    if (deforms && !model.scenes.empty())
        rig = std::make_shared<Rig>(buildRig(model, reader, records, mesh, file));
    // Generate tangents where the file gave none (splitting only those vertices), keep
    // the ones it gave.
    if (std::find(hasTangent.begin(), hasTangent.end(), false) != hasTangent.end()) {
        const std::vector<uint32_t> origin = computeMikkTSpaceTangents(mesh, hasTangent);
        if (rig) remapRigVertices(*rig, origin);
    }
    mesh.rig = rig;
    // A given tangent need not be perpendicular to the normal after a non-uniform scale.
    for (Vertex& v : mesh.vertices) {
        glm::vec3 t = glm::vec3(v.tangentObject);
        t -= v.normalObject * glm::dot(v.normalObject, t);
        const float length = glm::length(t);
        t = length > 1e-6f ? t / length : anyPerpendicular(v.normalObject);
        v.tangentObject = glm::vec4(t, v.tangentObject.w < 0.0f ? -1.0f : 1.0f);
    }
    return mesh;
}

// ---- OBJ -----------------------------------------------------------------------

struct CornerKey {
    int v, vt, vn;
    bool operator==(const CornerKey&) const = default;
};
struct CornerKeyHash {
    size_t operator()(const CornerKey& k) const {
        // splitmix64 finaliser over the packed triple: cheap and well spread.
        uint64_t x = uint64_t(uint32_t(k.v)) * 0x9E3779B97F4A7C15ull ^
                     (uint64_t(uint32_t(k.vt)) << 21) ^ (uint64_t(uint32_t(k.vn)) << 42);
        x ^= x >> 30;
        x *= 0xBF58476D1CE4E5B9ull;
        x ^= x >> 27;
        x *= 0x94D049BB133111EBull;
        x ^= x >> 31;
        return size_t(x);
    }
};

// What tinyobjloader gets wrong silently is caught here, before it sees the text:
//  - it reads "nan" and "inf" as 0, so non-finite numbers in v/vt/vn lines are errors
//    (NaN/Inf input must be an error, not a silent zero);
//  - its face indices wrap (atoi), so 99999999999999999999 would land on a valid vertex:
//    an index beyond the int range is an error.
// Lines are matched as tinyobjloader matches them, after leading blanks. Tokens quoted
// in messages are clipped (quotedInput): a 10^6-digit number must not fill the line.
void checkObjNumbers(const std::string& text, const std::string& file) {
    size_t lineNo = 0, pos = 0;
    while (pos < text.size()) {
        size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        ++lineNo;
        std::string_view line(text.data() + pos, end - pos);
        pos = end + 1;
        const size_t first = line.find_first_not_of(" \t");
        if (first == std::string_view::npos) continue;
        line.remove_prefix(first);
        const bool vertexLine = line.size() >= 2 && line[0] == 'v' &&
                                (line[1] == ' ' || line[1] == '\t' ||
                                 ((line[1] == 't' || line[1] == 'n') && line.size() >= 3 &&
                                  (line[2] == ' ' || line[2] == '\t')));
        const bool faceLine =
            line.size() >= 2 && line[0] == 'f' && (line[1] == ' ' || line[1] == '\t');
        if (!vertexLine && !faceLine) continue;
        size_t i = line.find_first_of(" \t");
        while (i != std::string_view::npos && i < line.size()) {
            const size_t start = line.find_first_not_of(" \t\r", i);
            if (start == std::string_view::npos) break;
            size_t stop = line.find_first_of(" \t\r", start);
            if (stop == std::string_view::npos) stop = line.size();
            const std::string_view token = line.substr(start, stop - start);
            i = stop;
            if (vertexLine) {
                const std::string number(token);
                char* parsedEnd = nullptr;
                const double value = std::strtod(number.c_str(), &parsedEnd);
                if (parsedEnd != number.c_str() && !std::isfinite(value))
                    throw Error("{}: line {}: {} is a NaN or Inf number (or overflows)", file,
                                lineNo, quotedInput(token));
                continue;
            }
            // f v, f v/vt, f v//vn, f v/vt/vn: each index an int, negative = relative.
            size_t partStart = 0;
            while (partStart <= token.size()) {
                size_t slash = token.find('/', partStart);
                if (slash == std::string_view::npos) slash = token.size();
                std::string_view part = token.substr(partStart, slash - partStart);
                partStart = slash + 1;
                if (!part.empty() && (part[0] == '-' || part[0] == '+')) part.remove_prefix(1);
                const size_t digits = part.find_first_not_of("0123456789");
                const std::string_view number = part.substr(0, digits);
                const size_t significant = number.find_first_not_of('0');
                if (significant != std::string_view::npos &&
                    (number.size() - significant > 10 ||
                     std::stoll(std::string(number.substr(significant))) >
                         std::numeric_limits<int>::max()))
                    throw Error("{}: line {}: face index {} is out of range", file, lineNo,
                                quotedInput(token));
            }
        }
    }
}

Mesh loadObj(const fs::path& path) {
    const std::string file = displayPath(path);
    const std::vector<uint8_t> bytes = readFileBytes(path);
    if (bytes.empty()) throw Error("{}: mesh has no triangles (the file is empty)", file);

    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    // From memory with an empty material text: materials are not needed for geometry,
    // and a missing .mtl must not fail the mesh.
    const std::string text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    checkObjNumbers(text, file);
    if (!reader.ParseFromString(text, "", config))
        throw Error("{}: cannot parse OBJ ({})", file, condense(reader.Error()));

    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const size_t positionCount = attrib.vertices.size() / 3;
    const size_t uvCount = attrib.texcoords.size() / 2;
    const size_t normalCount = attrib.normals.size() / 3;

    size_t cornerCount = 0;
    for (const auto& shape : reader.GetShapes()) cornerCount += shape.mesh.indices.size();
    if (positionCount == 0 || cornerCount == 0) throw Error("{}: mesh has no triangles", file);
    if (uvCount == 0) throw Error(fmt::runtime(kNoUvsMessage), file);
    if (normalCount == 0) throw Error(fmt::runtime(kNoNormalsMessage), file);

    Mesh mesh;
    mesh.name = path.filename().string();
    mesh.indices.reserve(cornerCount);
    mesh.vertices.reserve(std::max(positionCount, uvCount));
    std::unordered_map<CornerKey, uint32_t, CornerKeyHash> vertexOfCorner;
    vertexOfCorner.reserve(std::max(positionCount, uvCount) * 5 / 4);

    auto vertexFor = [&](const tinyobj::index_t& corner) -> uint32_t {
        if (corner.texcoord_index < 0) throw Error(fmt::runtime(kNoUvsMessage), file);
        if (corner.normal_index < 0) throw Error(fmt::runtime(kNoNormalsMessage), file);
        if (corner.vertex_index < 0 || size_t(corner.vertex_index) >= positionCount)
            throw Error("{}: face refers to v {} but the file has {} (truncated file?)", file,
                        corner.vertex_index + 1, positionCount);
        if (size_t(corner.texcoord_index) >= uvCount)
            throw Error("{}: face refers to vt {} but the file has {} (truncated file?)", file,
                        corner.texcoord_index + 1, uvCount);
        if (size_t(corner.normal_index) >= normalCount)
            throw Error("{}: face refers to vn {} but the file has {} (truncated file?)", file,
                        corner.normal_index + 1, normalCount);
        const CornerKey key{corner.vertex_index, corner.texcoord_index, corner.normal_index};
        const auto [it, inserted] = vertexOfCorner.try_emplace(key, uint32_t(mesh.vertices.size()));
        if (inserted) {
            const size_t p = size_t(key.v) * 3, t = size_t(key.vt) * 2, n = size_t(key.vn) * 3;
            Vertex v;
            v.posObject = {attrib.vertices[p], attrib.vertices[p + 1], attrib.vertices[p + 2]};
            v.normalObject = {attrib.normals[n], attrib.normals[n + 1], attrib.normals[n + 2]};
            // OBJ's v = 0 is the image's bottom row; dermis follows glTF (v = 0 on top).
            v.uv = {attrib.texcoords[t], 1.0f - attrib.texcoords[t + 1]};
            mesh.vertices.push_back(v);
        }
        return it->second;
    };

    for (const auto& shape : reader.GetShapes()) {
        const auto& indices = shape.mesh.indices;
        size_t offset = 0;
        for (const unsigned char faceSize : shape.mesh.num_face_vertices) {
            const size_t fv = faceSize;
            if (offset + fv > indices.size())
                throw Error("{}: face data is inconsistent (truncated file?)", file);
            // tinyobjloader has triangulated already; fan any polygon it left, drop
            // faces with fewer than three corners.
            for (size_t k = 1; k + 1 < fv; ++k) {
                mesh.indices.push_back(vertexFor(indices[offset]));
                mesh.indices.push_back(vertexFor(indices[offset + k]));
                mesh.indices.push_back(vertexFor(indices[offset + k + 1]));
            }
            offset += fv;
        }
    }
    validateMesh(mesh, file);
    computeTangents(mesh);
    return mesh;
}

}  // namespace

// ---- public --------------------------------------------------------------------

Mesh loadMesh(const fs::path& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".gltf" || ext == ".glb") return loadGltf(path);
    if (ext == ".obj") return loadObj(path);
    throw Error("{}: unsupported mesh format {} (expected .gltf, .glb or .obj)", displayPath(path),
                quotedInput(ext));
}

void computeBounds(Mesh& mesh) {
    if (mesh.vertices.empty()) {
        mesh.boundsMin = mesh.boundsMax = glm::vec3(0.0f);
        return;
    }
    mesh.boundsMin = mesh.boundsMax = mesh.vertices.front().posObject;
    for (const Vertex& v : mesh.vertices) {
        mesh.boundsMin = glm::min(mesh.boundsMin, v.posObject);
        mesh.boundsMax = glm::max(mesh.boundsMax, v.posObject);
    }
}

void computeTangents(Mesh& mesh) {
    computeMikkTSpaceTangents(mesh);
}

Mesh makePlane(float sizeX, float sizeY, int segX, int segY) {
    if (!(sizeX > 0.0f) || !(sizeY > 0.0f) || !std::isfinite(sizeX) || !std::isfinite(sizeY))
        throw Error("plane: size {} x {} must be positive and finite", sizeX, sizeY);
    if (segX < 1 || segY < 1 || segX > 4096 || segY > 4096)
        throw Error("plane: segments {} x {} must each be in [1, 4096]", segX, segY);
    Mesh mesh;
    mesh.name = "plane";
    mesh.vertices.reserve(size_t(segX + 1) * size_t(segY + 1));
    for (int row = 0; row <= segY; ++row) {      // row 0 is the top edge (+Y, v = 0)
        for (int col = 0; col <= segX; ++col) {  // col 0 is the left edge (−X, u = 0)
            const float u = float(col) / float(segX), v = float(row) / float(segY);
            Vertex vert;
            vert.posObject = {(u - 0.5f) * sizeX, (0.5f - v) * sizeY, 0.0f};
            vert.normalObject = {0.0f, 0.0f, 1.0f};
            vert.uv = {u, v};
            vert.tangentObject = {1.0f, 0.0f, 0.0f, 1.0f};  // +u = +X; cross(Z, X) = +Y = −v
            mesh.vertices.push_back(vert);
        }
    }
    const uint32_t stride = uint32_t(segX + 1);
    mesh.indices.reserve(size_t(segX) * size_t(segY) * 6);
    for (uint32_t row = 0; row < uint32_t(segY); ++row) {
        for (uint32_t col = 0; col < uint32_t(segX); ++col) {
            const uint32_t topLeft = row * stride + col, bottomLeft = topLeft + stride;
            // Counter-clockwise seen from +Z: top-left, bottom-left, bottom-right, top-right.
            mesh.indices.insert(mesh.indices.end(), {topLeft, bottomLeft, bottomLeft + 1, topLeft,
                                                     bottomLeft + 1, topLeft + 1});
        }
    }
    computeBounds(mesh);
    return mesh;
}

Mesh makeSphere(float radius, int segments, int rings) {
    if (!(radius > 0.0f) || !std::isfinite(radius))
        throw Error("sphere: radius {} must be positive and finite", radius);
    if (segments < 3 || rings < 2 || segments > 4096 || rings > 4096)
        throw Error("sphere: {} segments (3 to 4096) x {} rings (2 to 4096) are out of range",
                    segments, rings);
    Mesh mesh;
    mesh.name = "sphere";
    mesh.vertices.reserve(size_t(segments + 1) * size_t(rings + 1));
    const double pi = std::numbers::pi;
    for (int ring = 0; ring <= rings; ++ring) {
        const double v = double(ring) / rings;
        const double theta = v * pi;  // polar angle from +Y
        for (int seg = 0; seg <= segments; ++seg) {
            const double u = double(seg) / segments;
            const double phi = 2.0 * pi * (u - 0.5);  // u = 0.5 faces +Z, the seam is at −Z
            // p(φ, θ) = (sin φ sin θ, cos θ, cos φ sin θ): dp/dφ is +X at the front, so +u
            // runs to the right seen from outside and the winding below faces outward.
            const glm::dvec3 n(std::sin(phi) * std::sin(theta), std::cos(theta),
                               std::cos(phi) * std::sin(theta));
            Vertex vert;
            vert.posObject = glm::vec3(n * double(radius));
            vert.normalObject = glm::vec3(n);
            vert.uv = {float(u), float(v)};
            // dp/du ∝ (cos φ, 0, −sin φ), defined at the poles too; cross(n, t) points to
            // +Y along the meridian, i.e. toward v = 0: w = +1.
            vert.tangentObject = {float(std::cos(phi)), 0.0f, float(-std::sin(phi)), 1.0f};
            mesh.vertices.push_back(vert);
        }
    }
    const uint32_t stride = uint32_t(segments + 1);
    for (uint32_t ring = 0; ring < uint32_t(rings); ++ring) {
        for (uint32_t seg = 0; seg < uint32_t(segments); ++seg) {
            const uint32_t a = ring * stride + seg, b = a + stride, c = b + 1, d = a + 1;
            // Quads touching a pole have two coincident corners: keep one triangle.
            if (ring != 0) mesh.indices.insert(mesh.indices.end(), {a, b, d});
            if (ring + 1 != uint32_t(rings)) mesh.indices.insert(mesh.indices.end(), {d, b, c});
        }
    }
    computeBounds(mesh);
    return mesh;
}

Mesh makeCube() {
    struct Face {
        glm::vec3 normal, tangent;  // tangent: along +u
        int col, row;               // cell of the 3 × 2 UV atlas
    };
    static constexpr float kGutter = 1.0f / 16.0f;  // of a cell, on every side of an island
    const Face faces[6] = {{{1, 0, 0}, {0, 0, -1}, 0, 0}, {{-1, 0, 0}, {0, 0, 1}, 1, 0},
                           {{0, 1, 0}, {1, 0, 0}, 2, 0},  {{0, -1, 0}, {1, 0, 0}, 0, 1},
                           {{0, 0, 1}, {1, 0, 0}, 1, 1},  {{0, 0, -1}, {-1, 0, 0}, 2, 1}};
    Mesh mesh;
    mesh.name = "cube";
    for (const Face& f : faces) {
        // (tangent, up, normal) is right-handed, so the quad below is counter-clockwise seen
        // from outside; up = cross(n, t) points toward v = 0, hence w = +1 as for the plane.
        const glm::vec3 up = glm::cross(f.normal, f.tangent);
        const glm::vec2 cell(1.0f / 3.0f, 0.5f);
        const glm::vec2 origin = glm::vec2(f.col, f.row) * cell + kGutter * cell;
        const glm::vec2 extent = (1.0f - 2.0f * kGutter) * cell;
        const auto base = static_cast<uint32_t>(mesh.vertices.size());
        for (int corner = 0; corner < 4; ++corner) {
            const glm::vec2 local(corner == 1 || corner == 2 ? 1.0f : 0.0f,
                                  corner >= 2 ? 1.0f : 0.0f);
            Vertex v;
            v.posObject = 0.5f * f.normal + (local.x - 0.5f) * f.tangent + (0.5f - local.y) * up;
            v.normalObject = f.normal;
            v.uv = origin + local * extent;
            v.tangentObject = glm::vec4(f.tangent, 1.0f);
            mesh.vertices.push_back(v);
        }
        // Corners: 0 top-left, 1 top-right, 2 bottom-right, 3 bottom-left.
        mesh.indices.insert(mesh.indices.end(),
                            {base, base + 3, base + 2, base, base + 2, base + 1});
    }
    computeBounds(mesh);
    return mesh;
}

}  // namespace dermis::io
