#pragma once
// Small glTF 2.0 files written from test code (skins, morph targets, animations), so the
// deforming-mesh tests need no binary fixtures: accessors are appended to one buffer, which
// is written as a base64 data: URI in a .gltf file.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/TestSupport.h"

namespace dermis::test {

class GltfBuilder {
public:
    GltfBuilder() {
        doc["asset"] = {{"version", "2.0"}};
        for (const char* list :
             {"accessors", "bufferViews", "meshes", "nodes", "skins", "animations"})
            doc[list] = nlohmann::json::array();
    }

    // FLOAT accessor of `type` ("SCALAR", "VEC3", "MAT4", ...); returns its index.
    int floats(const std::vector<float>& v, const std::string& type) {
        return append(v.data(), v.size() * 4, 5126, v.size() / components(type), type);
    }
    // UNSIGNED_SHORT accessor (JOINTS_0).
    int ushorts(const std::vector<uint16_t>& v, const std::string& type) {
        return append(v.data(), v.size() * 2, 5123, v.size() / components(type), type);
    }
    int indices(const std::vector<uint32_t>& v) {
        return append(v.data(), v.size() * 4, 5125, v.size(), "SCALAR");
    }

    int addNode(nlohmann::json node) {
        doc["nodes"].push_back(std::move(node));
        return int(doc["nodes"].size()) - 1;
    }
    int addMesh(nlohmann::json mesh) {
        doc["meshes"].push_back(std::move(mesh));
        return int(doc["meshes"].size()) - 1;
    }

    // Writes the file with scene 0 = `roots`.
    std::filesystem::path write(const std::filesystem::path& path, const std::vector<int>& roots) {
        doc["scenes"] = nlohmann::json::array({{{"nodes", roots}}});
        doc["scene"] = 0;
        doc["buffers"] = nlohmann::json::array(
            {{{"byteLength", bin.size()},
              {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
        for (const char* list : {"skins", "animations"})
            if (doc[list].empty()) doc.erase(list);
        writeText(path, doc.dump());
        return path;
    }

    nlohmann::json doc;
    std::vector<uint8_t> bin;

private:
    static size_t components(const std::string& type) {
        if (type == "SCALAR") return 1;
        if (type == "VEC2") return 2;
        if (type == "VEC3") return 3;
        if (type == "VEC4") return 4;
        return 16;  // MAT4
    }
    int append(const void* data, size_t bytes, int componentType, size_t count,
               const std::string& type) {
        while (bin.size() % 4) bin.push_back(0);
        const size_t offset = bin.size();
        bin.resize(offset + bytes);
        if (bytes) std::memcpy(bin.data() + offset, data, bytes);
        doc["bufferViews"].push_back(
            {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
        doc["accessors"].push_back({{"bufferView", int(doc["bufferViews"].size()) - 1},
                                    {"componentType", componentType},
                                    {"count", count},
                                    {"type", type}});
        return int(doc["accessors"].size()) - 1;
    }
};

// A grid in the XY plane, x in [−sx/2, sx/2], y in [−sy/2, sy/2], facing +Z; u along +x,
// v = 0 at +y. Vertex (i, j) is index j·(nx + 1) + i.
struct GridData {
    std::vector<float> positions, normals, uvs;
    std::vector<uint32_t> indices;
    size_t vertexCount() const { return positions.size() / 3; }
};
inline GridData makeGrid(float sx, float sy, int nx, int ny) {
    GridData g;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            const float u = float(i) / nx, v = float(j) / ny;
            g.positions.insert(g.positions.end(), {(u - 0.5f) * sx, (0.5f - v) * sy, 0.0f});
            g.normals.insert(g.normals.end(), {0, 0, 1});
            g.uvs.insert(g.uvs.end(), {u, v});
        }
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const uint32_t a = uint32_t(j * (nx + 1) + i), b = a + 1, c = a + uint32_t(nx) + 1,
                           d = c + 1;
            g.indices.insert(g.indices.end(), {a, c, b, b, c, d});
        }
    return g;
}

// A cylinder of `radius` along +Y from y = 0 to `height`: `around` columns (seam duplicated),
// `rows` rows. u around, v = 0 at the top.
inline GridData makeCylinder(float radius, float height, int around, int rows) {
    GridData g;
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= around; ++i) {
            const float u = float(i) / around, v = float(j) / rows;
            const float a = 6.28318530718f * u;
            const float x = std::sin(a), z = std::cos(a);
            g.positions.insert(g.positions.end(), {radius * x, height * (1.0f - v), radius * z});
            g.normals.insert(g.normals.end(), {x, 0.0f, z});
            g.uvs.insert(g.uvs.end(), {u, v});
        }
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < around; ++i) {
            const uint32_t a = uint32_t(j * (around + 1) + i), b = a + 1,
                           c = a + uint32_t(around) + 1, d = c + 1;
            g.indices.insert(g.indices.end(), {a, c, b, b, c, d});
        }
    return g;
}

}  // namespace dermis::test
