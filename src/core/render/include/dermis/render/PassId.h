#pragma once
// The passes of one frame, as the timer, `dermis bench`, the viewer's Timings panel and the
// stats name them. The order is the frame's (docs/architecture.md "One frame").
#include <array>
#include <string_view>

namespace dermis {

enum class PassId {
    Deform,      // 0  animated meshes skinned and morphed (compute)
    Stretch,     // 0  the stretch chain of a mesh that moved
    Shadow,      // 1  shadow maps (and the translucent shadow maps)
    Visibility,  // 1b texture-space culling: the tiles this view reads
    Irradiance,  // 2  irradiance into UV space (with the seam dilation)
    BlurChain,   // 3  the separable blurs and the diffusion sum
    Composite,   // 4  the screen-space composite (or a UV-space texture view)
    Output,      // 5  exposure, tone map, gamma
};

inline constexpr std::array kPassIds = {PassId::Deform,     PassId::Stretch,    PassId::Shadow,
                                        PassId::Visibility, PassId::Irradiance, PassId::BlurChain,
                                        PassId::Composite,  PassId::Output};

// "deform", "stretch", "shadow", "visibility", "irradiance", "blur chain", "composite",
// "output": the keys of `dermis bench` JSON and the debug groups' names.
constexpr std::string_view passName(PassId pass) {
    switch (pass) {
        case PassId::Deform:
            return "deform";
        case PassId::Stretch:
            return "stretch";
        case PassId::Shadow:
            return "shadow";
        case PassId::Visibility:
            return "visibility";
        case PassId::Irradiance:
            return "irradiance";
        case PassId::BlurChain:
            return "blur chain";
        case PassId::Composite:
            return "composite";
        case PassId::Output:
            return "output";
    }
    return "?";
}

// Passes that only some frames need (an animated mesh, culling): the Timings panel lists
// them only in frames that ran them; the others are listed every frame, "reused" when an
// earlier frame's results stand.
constexpr bool passIsOccasional(PassId pass) {
    return pass == PassId::Deform || pass == PassId::Stretch || pass == PassId::Visibility;
}

}  // namespace dermis
