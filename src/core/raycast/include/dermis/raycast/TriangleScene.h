#pragma once
// One Embree device and BVH over a triangle list, for the CPU ray casts of the AO baker
// and the reference renderer: closest hits one ray at a time, and the raw scene handle for
// packet queries. Errors Embree reports (on any thread) become one dermis::Error naming the
// mesh and the step.
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>

struct RTCSceneTy;  // embree3/rtcore_scene.h

namespace dermis::raycast {

struct RayHit {
    double distance = 0.0;    // along the unit direction
    uint32_t triangle = 0;    // index into the triangle list
    double u = 0.0, v = 0.0;  // barycentrics of the triangle's second and third vertex
};

enum class BuildQuality { Fast, High };

class TriangleScene {
public:
    // `indices` holds three vertex indices per triangle, each < positions.size(); `name`
    // (a file name) prefixes every error. Watertight: Embree's robust mode, in which no ray
    // slips between two triangles that share an edge (a walk inside a closed mesh relies on
    // it; slower traversal).
    TriangleScene(std::span<const glm::vec3> positions, std::span<const uint32_t> indices,
                  std::string name, BuildQuality quality = BuildQuality::Fast,
                  bool watertight = false);
    ~TriangleScene();
    TriangleScene(const TriangleScene&) = delete;
    TriangleScene& operator=(const TriangleScene&) = delete;

    // The first triangle along unit `direction` from `origin` within (tNear, tFar), or
    // nothing. Thread-safe.
    std::optional<RayHit> closestHit(const glm::dvec3& origin, const glm::dvec3& direction,
                                     double tNear, double tFar) const;

    // For rtcOccluded16 and friends; valid while this object lives.
    RTCSceneTy* handle() const;
    // Throws when Embree reported an error since the scene was built (`step` says when).
    void throwIfFailed(const char* step) const;

private:
    struct State;
    std::unique_ptr<State> mState;
};

}  // namespace dermis::raycast
