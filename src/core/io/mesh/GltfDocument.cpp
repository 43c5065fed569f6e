// glTF documents in: the file read into a tinygltf model (text or binary) after the
// document checks (nesting depth, extensionsRequired, URIs, limits), node transforms, and
// accessors read with every byte range bounds-checked.
#include "mesh/GltfDocument.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <string_view>
#include <utility>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/base/JsonDepth.h"
#include "dermis/base/MessageText.h"
#include "mesh/MeshFormats.h"

namespace dermis::io::detail {
namespace fs = std::filesystem;

namespace {

// Guards against absurd element counts in hostile files before anything is allocated:
// 2^28 vertices is 16 GiB of dermis::Vertex, far beyond any mesh this renderer takes.
constexpr uint64_t kMaxElements = uint64_t(1) << 28;
// An accessor without a buffer view is zeros (plus sparse values): its count costs no
// bytes in the file, so it is bounded on its own (1 Mi elements, 12 MiB of VEC3 floats).
constexpr uint64_t kMaxElementsWithoutBufferView = uint64_t(1) << 20;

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
                    base::quotedInput(ext),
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
        throw Error("{}: {} {} {}", file, where, base::quotedInput(uri), why);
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
                base::checkJsonDepth(depth, e, file);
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
            throw Error("{}: outside the glTF file's folder", base::displayPath(name));
        *out = base::readFileBytes(name);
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

}  // namespace

tinygltf::Model loadGltfModel(const fs::path& path, const std::string& file) {
    const std::vector<uint8_t> bytes = base::readFileBytes(path);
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
    return model;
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

// ---- accessors -----------------------------------------------------------------

GltfReader::GltfReader(const tinygltf::Model& model, std::string file)
    : mModel(model), mFile(std::move(file)) {
    for (const auto* list : {&model.extensionsUsed, &model.extensionsRequired})
        for (const std::string& ext : *list)
            if (ext == "KHR_mesh_quantization") mQuantized = true;
}

std::vector<float> GltfReader::readFloats(int index, int expectedType, const char* what) const {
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

int GltfReader::componentType(int index, const char* what) const {
    return accessor(index, what).componentType;
}

std::vector<uint32_t> GltfReader::readIndices(int index) const {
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

void GltfReader::checkVertexFormat(int index, const char* what) const {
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
    const char* extensionRule = "FLOAT or (normalized) BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT";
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

std::string GltfReader::componentTypeName(int t) {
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

const tinygltf::Accessor& GltfReader::accessor(int index, const char* what) const {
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

const uint8_t* GltfReader::viewData(int viewIndex, uint64_t offset, uint64_t stride, uint64_t count,
                                    uint64_t elementSize, int accessorIndex,
                                    const char* what) const {
    if (viewIndex < 0 || size_t(viewIndex) >= mModel.bufferViews.size())
        throw Error("{}: accessor {} ({}) refers to buffer view {}, but the file has {}", mFile,
                    accessorIndex, what, viewIndex, mModel.bufferViews.size());
    const tinygltf::BufferView& view = mModel.bufferViews[size_t(viewIndex)];
    if (view.buffer < 0 || size_t(view.buffer) >= mModel.buffers.size())
        throw Error("{}: buffer view {} refers to buffer {}, but the file has {}", mFile, viewIndex,
                    view.buffer, mModel.buffers.size());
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

GltfReader::Layout GltfReader::checkLayout(const tinygltf::Accessor& acc, int index,
                                           const char* what) const {
    Layout l;
    const uint64_t componentSize =
        uint64_t(tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType)));
    l.elementSize = componentSize * uint64_t(tinygltf::GetNumComponentsInType(uint32_t(acc.type)));
    if (acc.bufferView >= 0) {
        if (size_t(acc.bufferView) >= mModel.bufferViews.size())
            throw Error("{}: accessor {} ({}) refers to buffer view {}, but the file has {}", mFile,
                        index, what, acc.bufferView, mModel.bufferViews.size());
        const tinygltf::BufferView& view = mModel.bufferViews[size_t(acc.bufferView)];
        l.stride = view.byteStride ? uint64_t(view.byteStride) : l.elementSize;
        if (l.stride < l.elementSize || l.stride > (1u << 16))
            throw Error("{}: accessor {} ({}) has byte stride {} for {}-byte elements", mFile,
                        index, what, l.stride, l.elementSize);
        l.base = viewData(acc.bufferView, acc.byteOffset, l.stride, acc.count, l.elementSize, index,
                          what);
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
            throw Error("{}: accessor {} ({}) has {} sparse values for {} elements", mFile, index,
                        what, sparse.count, acc.count);
        l.sparseIndexType = sparse.indices.componentType;
        l.sparseIndexSize =
            uint64_t(std::max(0, tinygltf::GetComponentSizeInBytes(uint32_t(l.sparseIndexType))));
        if (l.sparseIndexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            l.sparseIndexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            l.sparseIndexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            throw Error("{}: accessor {} ({}) has sparse indices of component type {}", mFile,
                        index, what, l.sparseIndexType);
        l.sparseCount = uint64_t(sparse.count);
        l.sparseIndices =
            viewData(sparse.indices.bufferView, uint64_t(std::max(0, sparse.indices.byteOffset)),
                     l.sparseIndexSize, l.sparseCount, l.sparseIndexSize, index, what);
        l.sparseValues =
            viewData(sparse.values.bufferView, uint64_t(std::max(0, sparse.values.byteOffset)),
                     l.elementSize, l.sparseCount, l.elementSize, index, what);
    }
    return l;
}

template <typename Store>
void GltfReader::forEachElement(const tinygltf::Accessor& acc, const Layout& l, int index,
                                const char* what, Store&& store) const {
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

uint32_t GltfReader::unsignedComponent(const uint8_t* p, int componentType) {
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

float GltfReader::component(const uint8_t* element, int c, int componentType, bool normalized,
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

const char* GltfReader::typeName(int type) {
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

}  // namespace dermis::io::detail
