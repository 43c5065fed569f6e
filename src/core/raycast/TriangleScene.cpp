#include "dermis/raycast/TriangleScene.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <mutex>

#include "dermis/base/Error.h"

namespace dermis::raycast {

namespace {

struct Errors {
    std::mutex mutex;
    std::string first;  // the first message Embree reported, if any
};

void recordError(void* user, RTCError code, const char* message) {
    auto* errors = static_cast<Errors*>(user);
    std::lock_guard lock(errors->mutex);
    if (errors->first.empty())
        errors->first = fmt::format("error {}: {}", int(code), message ? message : "(no message)");
}

}  // namespace

struct TriangleScene::State {
    std::string name;
    Errors errors;
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;

    ~State() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
    void throwIfFailed(const char* step) {
        const RTCError code = rtcGetDeviceError(device);
        std::lock_guard lock(errors.mutex);
        if (code != RTC_ERROR_NONE || !errors.first.empty())
            throw Error("{}: Embree failed while {} ({})", name, step,
                        errors.first.empty() ? fmt::format("error {}", int(code)) : errors.first);
    }
};

TriangleScene::TriangleScene(std::span<const glm::vec3> positions,
                             std::span<const uint32_t> indices, std::string name,
                             BuildQuality quality, bool watertight)
    : mState(std::make_unique<State>()) {
    State& s = *mState;
    s.name = std::move(name);
    if (indices.empty() || indices.size() % 3 != 0)
        throw Error("{}: no triangles to trace (or an index count not a multiple of 3)", s.name);
    for (uint32_t i : indices)
        if (i >= positions.size())
            throw Error("{}: index {} out of range ({} vertices)", s.name, i, positions.size());
    s.device = rtcNewDevice(nullptr);
    if (!s.device)
        throw Error("{}: cannot create an Embree device (error {})", s.name,
                    int(rtcGetDeviceError(nullptr)));
    rtcSetDeviceErrorFunction(s.device, recordError, &s.errors);
    s.scene = rtcNewScene(s.device);
    if (watertight) rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    s.throwIfFailed("creating the geometry");
    auto* vertexBuffer = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), positions.size()));
    auto* indexBuffer = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(uint32_t), indices.size() / 3));
    if (!vertexBuffer || !indexBuffer) {
        rtcReleaseGeometry(geometry);
        s.throwIfFailed("allocating buffers");
        throw Error("{}: Embree could not allocate the mesh buffers", s.name);
    }
    for (size_t v = 0; v < positions.size(); ++v) {
        vertexBuffer[3 * v] = positions[v].x;
        vertexBuffer[3 * v + 1] = positions[v].y;
        vertexBuffer[3 * v + 2] = positions[v].z;
    }
    std::copy(indices.begin(), indices.end(), indexBuffer);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(s.scene, geometry);
    rtcReleaseGeometry(geometry);  // the scene holds it now
    rtcSetSceneBuildQuality(
        s.scene, quality == BuildQuality::High ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM);
    rtcCommitScene(s.scene);
    s.throwIfFailed("building the BVH");
}

TriangleScene::~TriangleScene() = default;

std::optional<RayHit> TriangleScene::closestHit(const glm::dvec3& origin,
                                                const glm::dvec3& direction, double tNear,
                                                double tFar) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = float(origin.x);
    rh.ray.org_y = float(origin.y);
    rh.ray.org_z = float(origin.z);
    rh.ray.dir_x = float(direction.x);
    rh.ray.dir_y = float(direction.y);
    rh.ray.dir_z = float(direction.z);
    rh.ray.tnear = float(tNear);
    rh.ray.tfar = float(std::min(tFar, double(std::numeric_limits<float>::max())));
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(mState->scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return RayHit{double(rh.ray.tfar), rh.hit.primID, double(rh.hit.u), double(rh.hit.v)};
}

RTCSceneTy* TriangleScene::handle() const {
    return mState->scene;
}

void TriangleScene::throwIfFailed(const char* step) const {
    mState->throwIfFailed(step);
}

}  // namespace dermis::raycast
