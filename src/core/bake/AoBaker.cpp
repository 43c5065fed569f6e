#include "dermis/bake/AoBaker.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/physics/Sampling.h"
#include "dermis/raycast/TriangleScene.h"

namespace dermis::bake {

namespace {

using physics::basisAround;
using physics::cosineHemisphere;
using physics::mixSeed;
using physics::Pcg32;

constexpr uint32_t kNoTriangle = std::numeric_limits<uint32_t>::max();
// Texels handed to a worker at a time: big enough that the atomic is cold, small enough
// that the last chunks balance across threads.
constexpr size_t kChunkTexels = 256;
// Rays per Embree packet. 16 = one AVX-512 register per field (Embree splits it on AVX2);
// measured 1.9× faster than rtcOccluded1 on the head, with the identical result.
constexpr int kPacket = 16;

// ---- texel ownership (UV rasterisation) ----------------------------------------

// For each texel, the last triangle (in index order) whose UV triangle contains the
// texel centre, or kNoTriangle. Triangles with zero UV area or zero 3D area are skipped:
// the first has no texels, the second no surface to cast from.
std::vector<uint32_t> rasteriseOwners(const Mesh& mesh, int size) {
    std::vector<uint32_t> owner(size_t(size) * size_t(size), kNoTriangle);
    const size_t triangleCount = mesh.indices.size() / 3;
    for (size_t t = 0; t < triangleCount; ++t) {
        const Vertex& v0 = mesh.vertices[mesh.indices[3 * t]];
        const Vertex& v1 = mesh.vertices[mesh.indices[3 * t + 1]];
        const Vertex& v2 = mesh.vertices[mesh.indices[3 * t + 2]];
        const glm::dvec3 e1 = glm::dvec3(v1.posObject) - glm::dvec3(v0.posObject);
        const glm::dvec3 e2 = glm::dvec3(v2.posObject) - glm::dvec3(v0.posObject);
        if (!(glm::length(glm::cross(e1, e2)) > 0.0)) continue;

        // Pixel coordinates: texel (i, j) covers [i, i+1) × [j, j+1), centre (i+½, j+½).
        const glm::dvec2 p0 = glm::dvec2(v0.uv) * double(size);
        const glm::dvec2 p1 = glm::dvec2(v1.uv) * double(size);
        const glm::dvec2 p2 = glm::dvec2(v2.uv) * double(size);
        const double area2 = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
        if (!std::isfinite(area2) || area2 == 0.0) continue;

        // Texel range whose centres can lie inside, clamped in double before the int cast
        // so wild UVs (1e30) cannot overflow.
        auto firstTexel = [&](double lo) {
            return int(std::clamp(std::ceil(lo - 0.5), 0.0, double(size)));
        };
        auto lastTexel = [&](double hi) {
            return int(std::clamp(std::floor(hi - 0.5), -1.0, double(size - 1)));
        };
        const int i0 = firstTexel(std::min({p0.x, p1.x, p2.x}));
        const int i1 = lastTexel(std::max({p0.x, p1.x, p2.x}));
        const int j0 = firstTexel(std::min({p0.y, p1.y, p2.y}));
        const int j1 = lastTexel(std::max({p0.y, p1.y, p2.y}));
        // Edge functions divided by the signed area: ≥ 0 inside for either winding. Edges
        // are inclusive, so a centre on a shared edge goes to the later triangle; a centre
        // rounding lost on both sides is filled by dilation like any hole.
        for (int j = j0; j <= j1; ++j) {
            const double cy = j + 0.5;
            for (int i = i0; i <= i1; ++i) {
                const double cx = i + 0.5;
                const double w0 = ((p1.x - cx) * (p2.y - cy) - (p2.x - cx) * (p1.y - cy)) / area2;
                const double w1 = ((p2.x - cx) * (p0.y - cy) - (p0.x - cx) * (p2.y - cy)) / area2;
                const double w2 = 1.0 - w0 - w1;
                if (w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0)
                    owner[size_t(j) * size_t(size) + size_t(i)] = uint32_t(t);
            }
        }
    }
    return owner;
}

// Barycentrics of texel (i, j)'s centre in triangle t (the owner, so the UV area is ≠ 0).
glm::dvec3 texelBarycentrics(const Mesh& mesh, uint32_t t, int i, int j, int size) {
    const glm::dvec2 p0 = glm::dvec2(mesh.vertices[mesh.indices[3 * t]].uv) * double(size);
    const glm::dvec2 p1 = glm::dvec2(mesh.vertices[mesh.indices[3 * t + 1]].uv) * double(size);
    const glm::dvec2 p2 = glm::dvec2(mesh.vertices[mesh.indices[3 * t + 2]].uv) * double(size);
    const double cx = i + 0.5, cy = j + 0.5;
    const double area2 = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
    const double w0 = ((p1.x - cx) * (p2.y - cy) - (p2.x - cx) * (p1.y - cy)) / area2;
    const double w1 = ((p2.x - cx) * (p0.y - cy) - (p0.x - cx) * (p2.y - cy)) / area2;
    return {w0, w1, 1.0 - w0 - w1};
}

// ---- dilation ----------------------------------------------------------------------

// `rings` passes; each fills every unfilled texel that has a filled 8-neighbour with the
// mean of those neighbours (read from the previous pass, so the order of the scan does
// not matter). Returns the number of texels filled.
int64_t dilate(std::vector<float>& value, std::vector<uint8_t>& filled, int size, int rings) {
    int64_t total = 0;
    std::vector<std::pair<size_t, float>> ring;
    for (int pass = 0; pass < rings; ++pass) {
        ring.clear();
        for (int j = 0; j < size; ++j) {
            for (int i = 0; i < size; ++i) {
                const size_t index = size_t(j) * size_t(size) + size_t(i);
                if (filled[index]) continue;
                double sum = 0.0;
                int count = 0;
                for (int dj = -1; dj <= 1; ++dj) {
                    for (int di = -1; di <= 1; ++di) {
                        const int ni = i + di, nj = j + dj;
                        if (ni < 0 || nj < 0 || ni >= size || nj >= size) continue;
                        const size_t n = size_t(nj) * size_t(size) + size_t(ni);
                        if (filled[n]) {
                            sum += value[n];
                            ++count;
                        }
                    }
                }
                if (count > 0) ring.emplace_back(index, float(sum / count));
            }
        }
        if (ring.empty()) break;
        for (const auto& [index, v] : ring) {
            value[index] = v;
            filled[index] = 1;
        }
        total += int64_t(ring.size());
    }
    return total;
}

void validate(const Mesh& mesh, const AoBakeOptions& o, const std::string& name) {
    if (o.sizeTexels < 1 || o.sizeTexels > kMaxAoSizeTexels)
        throw Error("{}: AO bake size {} texels is outside [1, {}]", name, o.sizeTexels,
                    kMaxAoSizeTexels);
    if (o.raysPerTexel < 1 || o.raysPerTexel > kMaxAoRaysPerTexel)
        throw Error("{}: AO bake rays per texel {} is outside [1, {}]", name, o.raysPerTexel,
                    kMaxAoRaysPerTexel);
    if (!(o.maxDistance >= 0.0))  // also rejects NaN; +inf is allowed (no distance limit)
        throw Error("{}: AO bake max distance {} must be ≥ 0 (0 = automatic)", name, o.maxDistance);
    if (!(o.bias >= 0.0) || std::isinf(o.bias))
        throw Error("{}: AO bake bias {} must be finite and ≥ 0 (0 = automatic)", name, o.bias);
    if (o.dilateTexels < 0 || o.dilateTexels > kMaxAoDilateTexels)
        throw Error("{}: AO bake dilation {} texels is outside [0, {}]", name, o.dilateTexels,
                    kMaxAoDilateTexels);
    if (o.threads < 0 || o.threads > 1024)
        throw Error("{}: AO bake thread count {} is outside [0, 1024]", name, o.threads);

    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0)
        throw Error("{}: mesh has no triangles (or an index count not a multiple of 3)", name);
    if (mesh.vertices.size() > size_t(std::numeric_limits<uint32_t>::max()))
        throw Error("{}: mesh has too many vertices for Embree", name);
    for (uint32_t index : mesh.indices)
        if (index >= mesh.vertices.size())
            throw Error("{}: index {} out of range ({} vertices)", name, index,
                        mesh.vertices.size());
    for (const Vertex& v : mesh.vertices) {
        if (!std::isfinite(v.posObject.x) || !std::isfinite(v.posObject.y) ||
            !std::isfinite(v.posObject.z))
            throw Error("{}: non-finite vertex position", name);
    }
}

}  // namespace

AoBakeResult computeAmbientOcclusion(const Mesh& mesh, const AoBakeOptions& options) {
    const std::string name = mesh.name.empty() ? std::string("mesh") : mesh.name;
    validate(mesh, options, name);
    const int size = options.sizeTexels;
    const size_t texelCount = size_t(size) * size_t(size);

    // Bounds from the vertices the triangles use (Mesh::bounds may be stale on hand-made meshes).
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (uint32_t index : mesh.indices) {
        lo = glm::min(lo, glm::dvec3(mesh.vertices[index].posObject));
        hi = glm::max(hi, glm::dvec3(mesh.vertices[index].posObject));
    }
    const double diagonal = glm::length(hi - lo);
    // Rays are float: origins, directions × distances and Embree's bounds must stay well
    // inside FLT_MAX (3.4e38), so absurd coordinates are an error, not inf arithmetic.
    if (!(diagonal < 1e30))
        throw Error("{}: vertex coordinates too large for the AO bake (bounding-box diagonal {:g})",
                    name, diagonal);

    AoBakeResult result;
    result.maxDistance = options.maxDistance > 0.0 ? options.maxDistance : 0.5 * diagonal;
    result.bias = options.bias > 0.0 ? options.bias : 1e-4 * diagonal;

    const std::vector<uint32_t> owner = rasteriseOwners(mesh, size);
    std::vector<uint32_t> covered;  // texel indices with an owner, row-major
    for (size_t k = 0; k < texelCount; ++k)
        if (owner[k] != kNoTriangle) covered.push_back(uint32_t(k));
    if (covered.empty())
        throw Error(
            "{}: no texel centre of the {}×{} AO map lies inside a UV triangle (UVs "
            "degenerate or outside [0, 1]²?)",
            name, size, size);
    result.coveredTexels = int64_t(covered.size());

    // ---- Embree scene (object space: the bake ignores scene transforms) -------------
    std::vector<glm::vec3> positions(mesh.vertices.size());
    for (size_t v = 0; v < mesh.vertices.size(); ++v) positions[v] = mesh.vertices[v].posObject;
    // A bake traces ~10^8 rays against one static mesh: the slower, better BVH pays off.
    const raycast::TriangleScene scene(positions, mesh.indices, name, raycast::BuildQuality::High);

    // ---- rays ------------------------------------------------------------------------
    std::vector<float> visibility(texelCount, 1.0f);
    const int rays = options.raysPerTexel;
    const int strata = int(std::sqrt(double(rays)));  // ⌊√N⌋, exact for perfect squares
    const int stratifiedRays = strata * strata;
    const uint64_t seedState = mixSeed(options.seed);
    const float tfar = float(result.maxDistance);
    const double bias = result.bias;

    auto bakeTexel = [&](uint32_t texel) {
        const int i = int(texel % uint32_t(size)), j = int(texel / uint32_t(size));
        const uint32_t t = owner[texel];
        const Vertex& v0 = mesh.vertices[mesh.indices[3 * t]];
        const Vertex& v1 = mesh.vertices[mesh.indices[3 * t + 1]];
        const Vertex& v2 = mesh.vertices[mesh.indices[3 * t + 2]];
        const glm::dvec3 w = texelBarycentrics(mesh, t, i, j, size);
        const glm::dvec3 pos = w.x * glm::dvec3(v0.posObject) + w.y * glm::dvec3(v1.posObject) +
                               w.z * glm::dvec3(v2.posObject);
        glm::dvec3 n = w.x * glm::dvec3(v0.normalObject) + w.y * glm::dvec3(v1.normalObject) +
                       w.z * glm::dvec3(v2.normalObject);
        double length = glm::length(n);
        if (!(length > 1e-6) || !std::isfinite(length)) {
            // Vertex normals cancel (or are missing on a hand-made mesh): the face normal,
            // which exists because zero-area triangles were skipped.
            n = glm::cross(glm::dvec3(v1.posObject) - glm::dvec3(v0.posObject),
                           glm::dvec3(v2.posObject) - glm::dvec3(v0.posObject));
            length = glm::length(n);
        }
        n /= length;
        glm::dvec3 tangent, bitangent;
        basisAround(n, tangent, bitangent);
        const glm::dvec3 origin = pos + bias * n;

        // PCG streams that differ only in their increment are correlated when they also
        // share the starting state, so the state is hashed per texel as well.
        Pcg32 rng(mixSeed(seedState ^ uint64_t(texel)), texel);
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
        // Packets of 16 rays from the one origin: Embree traverses them together
        // (SIMD over the packet), which pays even for incoherent directions because the
        // shared origin keeps them in the same BVH nodes near the top.
        int hits = 0;
        for (int first = 0; first < rays; first += kPacket) {
            alignas(64) RTCRay16 packet;
            alignas(64) int valid[kPacket];
            const int count = std::min(kPacket, rays - first);
            for (int k = 0; k < kPacket; ++k) {
                const int r = first + k;
                valid[k] = k < count ? -1 : 0;
                glm::dvec3 dir = n;
                if (k < count) {
                    // Jittered strata for the first ⌊√N⌋² rays, independent uniform points after.
                    double u1 = rng.uniform(), u2 = rng.uniform();
                    if (r < stratifiedRays) {
                        u1 = (double(r % strata) + u1) / strata;
                        u2 = (double(r / strata) + u2) / strata;
                    }
                    const glm::dvec3 local = cosineHemisphere(u1, u2);
                    dir = local.x * tangent + local.y * bitangent + local.z * n;
                }
                packet.org_x[k] = float(origin.x);
                packet.org_y[k] = float(origin.y);
                packet.org_z[k] = float(origin.z);
                packet.tnear[k] = 0.0f;
                packet.dir_x[k] = float(dir.x);
                packet.dir_y[k] = float(dir.y);
                packet.dir_z[k] = float(dir.z);
                packet.time[k] = 0.0f;
                packet.tfar[k] = tfar;
                packet.mask[k] = 0xFFFFFFFFu;
                packet.id[k] = 0;
                packet.flags[k] = 0;
            }
            rtcOccluded16(valid, scene.handle(), &context, &packet);
            for (int k = 0; k < count; ++k)
                if (packet.tfar[k] < 0.0f) ++hits;  // Embree sets tfar = −inf on an occlusion hit
        }
        visibility[texel] = float(1.0 - double(hits) / double(rays));
    };

    const int threadCount = std::max(
        1, options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency()));
    std::atomic<size_t> nextChunk{0};
    std::atomic<size_t> texelsDone{0};
    std::atomic<bool> stop{false};
    std::mutex mutex;
    std::condition_variable workerFinished;
    int finishedWorkers = 0;
    std::exception_ptr workerError;
    auto worker = [&] {
        try {
            while (!stop.load(std::memory_order_relaxed)) {
                const size_t begin = nextChunk.fetch_add(kChunkTexels);
                if (begin >= covered.size()) break;
                const size_t end = std::min(covered.size(), begin + kChunkTexels);
                for (size_t k = begin; k < end; ++k) bakeTexel(covered[k]);
                texelsDone.fetch_add(end - begin, std::memory_order_relaxed);
            }
        } catch (...) {
            std::lock_guard lock(mutex);
            if (!workerError) workerError = std::current_exception();
            stop = true;
        }
        std::lock_guard lock(mutex);
        ++finishedWorkers;
        workerFinished.notify_all();
    };
    std::vector<std::thread> workers;
    workers.reserve(size_t(threadCount));
    try {
        for (int k = 0; k < threadCount; ++k) workers.emplace_back(worker);
    } catch (...) {
        // Could not start them all: stop and join the ones that did start (a joinable
        // std::thread must never be destroyed).
        stop = true;
        for (auto& thread : workers) thread.join();
        throw Error("{}: cannot start {} AO bake threads", name, threadCount);
    }

    // The calling thread only reports progress, so the callback never runs concurrently
    // with itself and needs no locking of its own.
    std::exception_ptr progressError;
    {
        std::unique_lock lock(mutex);
        while (finishedWorkers < threadCount) {
            workerFinished.wait_for(lock, std::chrono::milliseconds(100));
            if (options.progress && !progressError && finishedWorkers < threadCount) {
                lock.unlock();
                try {
                    options.progress(double(texelsDone.load()) / double(covered.size()));
                } catch (...) {
                    progressError = std::current_exception();
                    stop = true;
                }
                lock.lock();
            }
        }
    }
    for (auto& thread : workers) thread.join();
    if (workerError) std::rethrow_exception(workerError);
    if (progressError) std::rethrow_exception(progressError);
    scene.throwIfFailed("tracing rays");
    if (options.progress) options.progress(1.0);

    std::vector<uint8_t> filled(texelCount, 0);
    for (uint32_t k : covered) filled[k] = 1;
    result.dilatedTexels = dilate(visibility, filled, size, options.dilateTexels);

    result.visibility.width = size;
    result.visibility.height = size;
    result.visibility.channels = 1;
    result.visibility.pixels = std::move(visibility);
    return result;
}

Image8 toAo8(const ImageF& visibility) {
    Image8 out;
    out.width = visibility.width;
    out.height = visibility.height;
    out.channels = visibility.channels;
    out.pixels.resize(visibility.pixels.size());
    for (size_t k = 0; k < visibility.pixels.size(); ++k) {
        const float v = visibility.pixels[k];
        out.pixels[k] =
            std::isnan(v) ? 0 : uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    }
    return out;
}

Image8 bakeAmbientOcclusion(const Mesh& mesh, const AoBakeOptions& options) {
    return toAo8(computeAmbientOcclusion(mesh, options).visibility);
}

}  // namespace dermis::bake
