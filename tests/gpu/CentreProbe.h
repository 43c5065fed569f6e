#pragma once
// The centre pixel of a scene rendered once: linear radiance (readRadiance) and the 8-bit
// output (readOutput8). Shared by the output pass's tests and the colour contract.
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "dermis/gl/ShaderLibrary.h"
#include "dermis/render/Renderer.h"
#include "dermis/scene/SceneLoader.h"

namespace dermis::test {

struct CentreProbe {
    glm::vec3 radiance;
    glm::ivec3 png;
};

inline CentreProbe renderCentre(const nlohmann::json& doc, gl::ShaderLibrary& lib) {
    Scene scene = parseScene(doc, {});
    Renderer r(scene, lib);
    r.render();
    const ImageF hdr = r.readRadiance();
    const Image8 png = r.readOutput8();
    const size_t i = (size_t(hdr.height / 2) * hdr.width + hdr.width / 2) * 4;
    return {{hdr.pixels[i], hdr.pixels[i + 1], hdr.pixels[i + 2]},
            {png.pixels[i], png.pixels[i + 1], png.pixels[i + 2]}};
}

}  // namespace dermis::test
