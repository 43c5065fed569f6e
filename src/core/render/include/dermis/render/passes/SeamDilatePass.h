#pragma once
// Seam dilation (technique §3.5 option 5), for render.seams = "dilate":
//   in:  a UV-space texture rendered inside the charts, the nearest-covered map, coverage
//   out: the same inside the charts; outside, the nearest covered texel's value within
//        the widest kernel's reach (3σ), 0 beyond
// Run on the irradiance every frame (raw → level 0) and on the stretch once per layout.
#include "dermis/gl/Program.h"
#include "dermis/render/resources/Fullscreen.h"
#include "dermis/render/resources/Targets.h"

namespace dermis {

class SeamDilatePass {
public:
    explicit SeamDilatePass(const gl::ShaderLibrary& library);
    // destination = source dilated by layout's nearest-covered map and coverage.
    void run(const gl::Texture& source, const UvLayout& layout, const gl::Framebuffer& destination);

private:
    gl::Program mDilate;
    FullscreenTriangle mTriangle;
};

}  // namespace dermis
