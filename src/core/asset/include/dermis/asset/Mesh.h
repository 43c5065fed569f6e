#pragma once
// A triangle mesh on the CPU, as the loaders produce it and the renderer uploads it.
// UV convention: glTF's (u right, v down: v = 0 is the top row of an image). The OBJ
// loader flips v on load so every mesh follows it; images are uploaded top row first.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <string>
#include <vector>

namespace dermis {

struct Rig;  // core/scene/Rig.h

struct Vertex {
    glm::vec3 posObject{0.0f};      // object space, scene units
    glm::vec3 normalObject{0.0f};   // unit length
    glm::vec2 uv{0.0f};             // TEXCOORD_0
    glm::vec4 tangentObject{0.0f};  // xyz unit tangent along +u, w = bitangent sign (±1)
};

struct Mesh {
    std::string name;  // file name (for messages and GL labels)
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;               // triangle list
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // object space
    // Skins, morph targets, animations (Rig.h); null for a rigid mesh. The vertices above
    // are its rest (bind) pose.
    std::shared_ptr<const Rig> rig;
};

}  // namespace dermis
