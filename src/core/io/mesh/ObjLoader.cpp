// OBJ meshes in: tinyobjloader, after the checks of what it gets wrong silently; corners
// deduplicated by their (v, vt, vn) triple, v flipped to glTF's convention, tangents
// generated.
#include "mesh/MeshFormats.h"

// tinyobjloader comes from Debian's shared library (libtinyobjloader.so), which contains
// its implementation. So this file includes declarations only: no
// TINYOBJLOADER_IMPLEMENTATION may be defined anywhere in dermis.
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "dermis/asset/Tangents.h"
#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/base/MessageText.h"
#include "mesh/MeshValidation.h"

namespace dermis::io::detail {
namespace fs = std::filesystem;

namespace {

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
                                lineNo, base::quotedInput(token));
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
                                base::quotedInput(token));
            }
        }
    }
}

}  // namespace

Mesh loadObj(const fs::path& path) {
    const std::string file = base::displayPath(path);
    const std::vector<uint8_t> bytes = base::readFileBytes(path);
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
    asset::computeTangents(mesh);
    return mesh;
}

}  // namespace dermis::io::detail
