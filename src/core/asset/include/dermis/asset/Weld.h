#pragma once
// Vertices that are one point of the surface: UV seams and hard edges split a mesh's
// vertices, and a UV sphere's seam and poles come out of sin and cos a few ulps apart.
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace dermis {

// One id per distinct position (0, 1, 2, … in order of first appearance), positions closer
// than 10⁻⁶ of the mesh's extent being one: each position takes the id of the first earlier
// one within that distance, found among the 27 grid cells of that size around it.
std::vector<uint32_t> weldPositions(std::span<const glm::vec3> positions);

}  // namespace dermis
