#include "dermis/asset/MikkTSpace.h"

// Written here from the algorithm's description (the thesis and the documented
// behaviour of the reference implementation); no code of the reference is used. The
// reference works in float with its own test for zero, and both are kept: they decide
// which triangles have a usable frame and which group a UV-free triangle joins, and
// those decisions are what a baker's tangents depend on.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>
#include <unordered_map>

#include "dermis/base/Error.h"

namespace dermis::asset {
namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

// cos of the reference's default angular threshold (180°): the corners of one group
// split further only where their tangents point exactly opposite.
constexpr float kSplitCos = -1.0f;

// The reference calls a value zero at |x| ≤ FLT_MIN.
bool notZero(float x) {
    return std::abs(x) > std::numeric_limits<float>::min();
}
bool notZero(const glm::vec3& v) {
    return notZero(v.x) || notZero(v.y) || notZero(v.z);
}

glm::vec3 normalizedIfNotZero(const glm::vec3& v) {
    return notZero(v) ? v / glm::length(v) : v;
}

glm::vec3 inPlane(const glm::vec3& v, const glm::vec3& normal) {
    return v - normal * glm::dot(normal, v);
}

// For corners no triangle gives a frame to: +X (the reference's default) made
// perpendicular to the normal, or +Y where the normal is ±X.
glm::vec4 defaultTangent(const glm::vec3& normal) {
    glm::vec3 t = inPlane(glm::vec3(1, 0, 0), normal);
    if (!(glm::length(t) > 1e-6f)) t = inPlane(glm::vec3(0, 1, 0), normal);
    return glm::vec4(glm::normalize(t), 1.0f);
}

// Position, normal and UV of a vertex: corners with equal keys are one vertex.
using VertexKey = std::array<float, 8>;

VertexKey keyOf(const Vertex& v) {
    return {v.posObject.x,    v.posObject.y,    v.posObject.z, v.normalObject.x,
            v.normalObject.y, v.normalObject.z, v.uv.x,        v.uv.y};
}

struct VertexKeyHash {
    size_t operator()(const VertexKey& key) const {
        uint64_t h = 0x9E3779B97F4A7C15ull;
        for (const float f : key) {
            // −0 and +0 compare equal, so they must hash equal.
            h ^= uint64_t(f == 0.0f ? 0u : std::bit_cast<uint32_t>(f)) + 0x9E3779B97F4A7C15ull +
                 (h << 6) + (h >> 2);
        }
        return size_t(h);
    }
};

struct Face {
    uint32_t vertex[3]{kNone, kNone, kNone};  // welded vertex of each corner
    glm::vec3 sTangent{0.0f};            // unit dP/du (whatever the orientation); zero if undefined
    glm::vec3 tTangent{0.0f};            // unit dP/dv' (v' = 1 − v); zero if undefined
    bool orientationPreserving = false;  // signed UV area > 0: w = +1
    bool groupWithAny = true;  // no usable UV frame: takes the frame of the group it joins
    bool skipped = false;      // two corners at one position, or an index out of range
    uint32_t neighbour[3]{kNone, kNone, kNone};  // across the edge corner c → c + 1
    uint32_t group[3]{kNone, kNone, kNone};      // the group each corner belongs to
};

struct Group {
    uint32_t vertex = kNone;  // welded vertex
    bool orientationPreserving = false;
    uint32_t firstMember = 0, memberCount = 0;  // into `members`: faces, corner `vertex`
};

bool inRange(const Face& face) {
    return face.vertex[0] != kNone && face.vertex[1] != kNone && face.vertex[2] != kNone;
}

int cornerOf(const Face& face, uint32_t vertex) {
    return face.vertex[0] == vertex ? 0 : face.vertex[1] == vertex ? 1 : 2;
}

}  // namespace

std::vector<uint32_t> computeMikkTSpaceTangents(Mesh& mesh, const std::vector<bool>& keepTangent) {
    const size_t vertexCount = mesh.vertices.size();
    const size_t faceCount = mesh.indices.size() / 3;
    auto kept = [&](size_t v) { return v < keepTangent.size() && keepTangent[v]; };
    if (vertexCount > kNone || faceCount >= kNone / 3)
        throw Error("{}: mesh is too large for tangent generation", mesh.name);

    // 1. Weld by value: welded[i] is the first vertex with vertex i's position, normal, UV.
    std::vector<uint32_t> welded(vertexCount);
    {
        std::unordered_map<VertexKey, uint32_t, VertexKeyHash> first;
        first.reserve(vertexCount);
        for (uint32_t i = 0; i < uint32_t(vertexCount); ++i)
            welded[i] = first.try_emplace(keyOf(mesh.vertices[i]), i).first->second;
    }
    auto position = [&](uint32_t v) { return mesh.vertices[v].posObject; };
    auto normal = [&](uint32_t v) { return mesh.vertices[v].normalObject; };
    auto texcoord = [&](uint32_t v) {
        return glm::vec2(mesh.vertices[v].uv.x, 1.0f - mesh.vertices[v].uv.y);
    };

    // 2. Each triangle's frame and orientation.
    std::vector<Face> faces(faceCount);
    for (size_t f = 0; f < faceCount; ++f) {
        Face& face = faces[f];
        for (int c = 0; c < 3; ++c) {
            const uint32_t index = mesh.indices[3 * f + size_t(c)];
            face.skipped |= index >= vertexCount;
            if (index < vertexCount) face.vertex[c] = welded[index];
        }
        if (face.skipped) continue;
        const glm::vec3 p0 = position(face.vertex[0]), p1 = position(face.vertex[1]),
                        p2 = position(face.vertex[2]);
        if (p0 == p1 || p0 == p2 || p1 == p2) {
            face.skipped = true;
            continue;
        }
        const glm::vec2 t0 = texcoord(face.vertex[0]);
        const glm::vec2 t1 = texcoord(face.vertex[1]) - t0, t2 = texcoord(face.vertex[2]) - t0;
        const glm::vec3 d1 = p1 - p0, d2 = p2 - p0;
        // d = dP/du du + dP/dv' dv' over the triangle, solved by Cramer's rule: these
        // are dP/du and dP/dv' times the signed UV area (twice it).
        const float signedArea = t1.x * t2.y - t1.y * t2.x;
        const glm::vec3 sScaled = d1 * t2.y - d2 * t1.y;
        const glm::vec3 tScaled = d2 * t1.x - d1 * t2.x;
        face.orientationPreserving = signedArea > 0.0f;
        if (!notZero(signedArea)) continue;
        const float absArea = std::abs(signedArea);
        const float sign = face.orientationPreserving ? 1.0f : -1.0f;
        const float sLength = glm::length(sScaled), tLength = glm::length(tScaled);
        if (notZero(sLength)) face.sTangent = sScaled * (sign / sLength);
        if (notZero(tLength)) face.tTangent = tScaled * (sign / tLength);
        // |dP/du| and |dP/dv'|: a frame needs both.
        face.groupWithAny = !(notZero(sLength / absArea) && notZero(tLength / absArea));
    }

    // 3a. Neighbours across edges: edge a → b of one triangle meets b → a of another
    // (the first one free, in triangle order); edges are keyed by welded vertices.
    {
        struct Edge {
            uint64_t key;
            uint32_t face;
            int corner;
        };
        std::vector<Edge> edges;
        edges.reserve(faceCount * 3);
        auto keyOfEdge = [](uint32_t a, uint32_t b) { return (uint64_t(a) << 32) | b; };
        for (uint32_t f = 0; f < uint32_t(faceCount); ++f) {
            if (faces[f].skipped) continue;
            for (int c = 0; c < 3; ++c)
                edges.push_back(
                    {keyOfEdge(faces[f].vertex[c], faces[f].vertex[(c + 1) % 3]), f, c});
        }
        std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
            return x.key != y.key     ? x.key < y.key
                   : x.face != y.face ? x.face < y.face
                                      : x.corner < y.corner;
        });
        for (uint32_t f = 0; f < uint32_t(faceCount); ++f) {
            Face& face = faces[f];
            if (face.skipped) continue;
            for (int c = 0; c < 3; ++c) {
                if (face.neighbour[c] != kNone) continue;
                const uint64_t reverse = keyOfEdge(face.vertex[(c + 1) % 3], face.vertex[c]);
                auto it = std::lower_bound(edges.begin(), edges.end(), reverse,
                                           [](const Edge& e, uint64_t key) { return e.key < key; });
                for (; it != edges.end() && it->key == reverse; ++it) {
                    if (it->face == f || faces[it->face].neighbour[it->corner] != kNone) continue;
                    face.neighbour[c] = it->face;
                    faces[it->face].neighbour[it->corner] = f;
                    break;
                }
            }
        }
    }

    // 3b. Groups: from each corner of a triangle with a frame not yet grouped, flood
    // through the neighbours across the two edges at that vertex, taking triangles of the
    // same orientation. A UV-free triangle takes the orientation of the first group that
    // reaches it (the reference's one order dependency, kept: depth first, the edge
    // leaving the corner before the edge entering it).
    std::vector<Group> groups;
    std::vector<uint32_t> members;
    members.reserve(faceCount * 3);
    std::vector<uint32_t> stack;
    for (uint32_t f = 0; f < uint32_t(faceCount); ++f) {
        if (faces[f].skipped || faces[f].groupWithAny) continue;
        for (int c = 0; c < 3; ++c) {
            if (faces[f].group[c] != kNone) continue;
            const uint32_t g = uint32_t(groups.size());
            Group group;
            group.vertex = faces[f].vertex[c];
            group.orientationPreserving = faces[f].orientationPreserving;
            group.firstMember = uint32_t(members.size());
            stack.assign(1, f);
            while (!stack.empty()) {
                const uint32_t h = stack.back();
                stack.pop_back();
                Face& face = faces[h];
                const int i = cornerOf(face, group.vertex);
                if (face.group[i] != kNone) continue;
                if (face.groupWithAny && face.group[0] == kNone && face.group[1] == kNone &&
                    face.group[2] == kNone)
                    face.orientationPreserving = group.orientationPreserving;
                if (face.orientationPreserving != group.orientationPreserving) continue;
                face.group[i] = g;
                members.push_back(h);
                // Pushed in reverse so the edge leaving corner i is walked first.
                if (face.neighbour[(i + 2) % 3] != kNone)
                    stack.push_back(face.neighbour[(i + 2) % 3]);
                if (face.neighbour[i] != kNone) stack.push_back(face.neighbour[i]);
            }
            group.memberCount = uint32_t(members.size()) - group.firstMember;
            groups.push_back(group);
        }
    }

    // 4. Each group's tangent, written to its corners.
    std::vector<glm::vec4> cornerTangent(faceCount * 3, glm::vec4(0.0f));
    std::vector<char> cornerDone(faceCount * 3, 0);
    std::vector<glm::vec3> sInPlane, tInPlane;
    std::vector<char> compatible;
    for (const Group& group : groups) {
        const uint32_t* member = members.data() + group.firstMember;
        const uint32_t count = group.memberCount;
        const glm::vec3 n = normal(group.vertex);
        sInPlane.resize(count);
        tInPlane.resize(count);
        for (uint32_t k = 0; k < count; ++k) {
            sInPlane[k] = normalizedIfNotZero(inPlane(faces[member[k]].sTangent, n));
            tInPlane[k] = normalizedIfNotZero(inPlane(faces[member[k]].tTangent, n));
        }
        // The angle-weighted mean over the members marked in `use`.
        auto evaluate = [&](const std::vector<char>* use) {
            glm::vec3 sum(0.0f);
            for (uint32_t k = 0; k < count; ++k) {
                const Face& face = faces[member[k]];
                if (face.groupWithAny || (use && !(*use)[k])) continue;
                const int i = cornerOf(face, group.vertex);
                const glm::vec3 p = position(face.vertex[i]);
                // The corner angle, measured in the tangent plane.
                const glm::vec3 toPrev =
                    normalizedIfNotZero(inPlane(position(face.vertex[(i + 2) % 3]) - p, n));
                const glm::vec3 toNext =
                    normalizedIfNotZero(inPlane(position(face.vertex[(i + 1) % 3]) - p, n));
                const float angle = std::acos(std::clamp(glm::dot(toPrev, toNext), -1.0f, 1.0f));
                sum += angle * sInPlane[k];
            }
            const float w = group.orientationPreserving ? 1.0f : -1.0f;
            return notZero(sum) ? glm::vec4(glm::normalize(sum), w)
                                : glm::vec4(glm::vec3(defaultTangent(n)), w);
        };
        std::optional<glm::vec4> whole;
        for (uint32_t k = 0; k < count; ++k) {
            // A member averages over the members whose frames do not point opposite to
            // its own (with the default threshold, in practice all of them).
            compatible.assign(count, 1);
            bool all = true;
            for (uint32_t j = 0; j < count; ++j) {
                if (j == k || faces[member[k]].groupWithAny || faces[member[j]].groupWithAny)
                    continue;
                if (!(glm::dot(sInPlane[k], sInPlane[j]) > kSplitCos &&
                      glm::dot(tInPlane[k], tInPlane[j]) > kSplitCos)) {
                    compatible[j] = 0;
                    all = false;
                }
            }
            if (all && !whole) whole = evaluate(nullptr);
            const size_t corner =
                3 * size_t(member[k]) + size_t(cornerOf(faces[member[k]], group.vertex));
            cornerTangent[corner] = all ? *whole : evaluate(&compatible);
            cornerDone[corner] = 1;
        }
    }

    // 5. Corners of proper triangles that no group reached get the default; corners of
    // triangles with two corners at one position copy the first proper corner at their
    // vertex, else the default too.
    std::vector<uint32_t> firstProperCorner(vertexCount, kNone);
    for (size_t f = 0; f < faceCount; ++f) {
        if (faces[f].skipped) continue;
        for (size_t c = 0; c < 3; ++c) {
            const uint32_t v = faces[f].vertex[c];
            if (firstProperCorner[v] == kNone) firstProperCorner[v] = uint32_t(3 * f + c);
            if (!cornerDone[3 * f + c]) cornerTangent[3 * f + c] = defaultTangent(normal(v));
        }
    }
    for (size_t f = 0; f < faceCount; ++f) {
        if (!faces[f].skipped || !inRange(faces[f])) continue;
        for (size_t c = 0; c < 3; ++c) {
            const uint32_t v = faces[f].vertex[c];
            cornerTangent[3 * f + c] = firstProperCorner[v] != kNone
                                           ? cornerTangent[firstProperCorner[v]]
                                           : defaultTangent(normal(v));
        }
    }

    // 6. Back to vertices: a vertex keeps the frame of its first corner; a corner with
    // another frame goes to a copy of the vertex with that frame (one copy per frame).
    std::vector<uint32_t> source(vertexCount);
    for (uint32_t i = 0; i < uint32_t(vertexCount); ++i) source[i] = i;
    std::vector<uint32_t> nextCopy(vertexCount, kNone);
    std::vector<char> assigned(vertexCount, 0);
    for (size_t f = 0; f < faceCount; ++f) {
        if (!inRange(faces[f])) continue;
        for (size_t c = 0; c < 3; ++c) {
            uint32_t& index = mesh.indices[3 * f + c];
            if (kept(index)) continue;
            const glm::vec4 tangent = cornerTangent[3 * f + c];
            if (!assigned[index]) {
                mesh.vertices[index].tangentObject = tangent;
                assigned[index] = 1;
                continue;
            }
            uint32_t j = index;
            while (mesh.vertices[j].tangentObject != tangent && nextCopy[j] != kNone)
                j = nextCopy[j];
            if (mesh.vertices[j].tangentObject != tangent) {
                if (mesh.vertices.size() >= kNone)
                    throw Error("{}: mesh has more than 2^32 vertices after tangent splits",
                                mesh.name);
                Vertex copy = mesh.vertices[index];
                copy.tangentObject = tangent;
                nextCopy[j] = uint32_t(mesh.vertices.size());
                j = nextCopy[j];
                mesh.vertices.push_back(copy);
                source.push_back(index);
                nextCopy.push_back(kNone);
            }
            index = j;
        }
    }
    for (size_t i = 0; i < vertexCount; ++i)
        if (!assigned[i] && !kept(i))
            mesh.vertices[i].tangentObject = defaultTangent(normal(uint32_t(i)));
    return source;
}

}  // namespace dermis::asset
