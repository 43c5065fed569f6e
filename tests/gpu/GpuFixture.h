#pragma once
// One headless GL 4.5 context per test process (EGL on llvmpipe in CI), shared by all
// GPU tests, plus helpers to build small scenes in code.
#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "dermis/gl/Program.h"
#include "dermis/gl/ShaderLibrary.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/platform/GlContext.h"
#include "dermis/render/Renderer.h"
#include "dermis/scene/SceneLoader.h"
#include "support/TestSupport.h"

namespace dermis::test {

class GpuTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!sContext) sContext = platform::createHeadlessContext();
        sContext->makeCurrent();
        gl::setStrictUniformChecks(true);  // a misspelt uniform fails the test that sets it
    }
    static gl::ShaderLibrary& library() {
        static gl::ShaderLibrary lib;
        return lib;
    }
    static inline std::unique_ptr<platform::GlContext> sContext;
};

// A unit-facing flat square (builtin:plane, 100 × 100 scene units in XY, facing +Z) seen
// head-on by an orthographic camera that frames it exactly, lit head-on by one
// directional light, specular off, energy conservation off: the baseline the colour
// and diffusion tests modify.
// Culling and LOD are off: the tests read whole UV-space textures at irradianceSize (the
// LOD tests turn them on). Anti-aliasing is off (render.msaa = 1): each pixel is the
// shading at its centre, which the tests compare with formulas.
inline nlohmann::json flatPlaneScene(int sizePx, int irradianceSize) {
    nlohmann::json doc = nlohmann::json::parse(R"({
      "units_mm": 1.0,
      "camera": {"projection": "orthographic", "eye": [0, 0, 100], "target": [0, 0, 0], "ortho_height": 100},
      "lights": [{"type": "directional", "to_light": [0, 0, 1], "intensity": 1.0, "shadow": false}],
      "objects": [{"mesh": "builtin:plane", "transform": {"scale": 100}, "material": "skin"}],
      "materials": {"skin": {"albedo": [0.5, 0.5, 0.5], "mix": 0.5, "profile": "none",
                              "specular": {"model": "none"}}},
      "render": {"energy_conservation": false, "seams": "mask", "culling": false, "lod": false,
                 "msaa": 1}
    })");
    doc["render"]["width"] = sizePx;
    doc["render"]["height"] = sizePx;
    doc["render"]["irradiance_size"] = irradianceSize;
    return doc;
}

}  // namespace dermis::test
