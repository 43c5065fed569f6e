#pragma once
// render.method "pre-integrated" (Penner & Borshukov 2011; docs/methods.md): per material with
// a profile, the two LUTs the composite samples, from the material's own diffusion profile. Rebuilt
// with the layout (a profile's terms or the method changed).
#include <glm/vec3.hpp>

#include "dermis/gl/Texture.h"
#include "dermis/physics/GaussianSum.h"

namespace dermis {

struct PreIntegratedTables {
    // The LUTs' sizes and ranges (physics/PreIntegrated.h): 128 N·L texels (−1 to 1, 0.016
    // apart) over 64 curvatures (0 to 1 /mm: radii from flat down to 1 mm, below which
    // curvature clamps); 64 shadow values over 32 widths (0 to ∞, half of them below the
    // profile's widest σ).
    static constexpr int kCosTexels = 128, kCurvatureTexels = 64;
    static constexpr double kMaxCurvaturePerMm = 1.0;
    static constexpr int kShadowTexels = 64, kWidthTexels = 32;

    gl::Texture ring;      // RGBA16F kCosTexels × kCurvatureTexels: D(θ, r) per channel
    gl::Texture penumbra;  // RGBA16F kShadowTexels × kWidthTexels: the scattered shadow edge
    float penumbraScaleMm = 1.0f;  // the width axis' scale: the profile's widest σ
    physics::GaussianSum profile;  // what they were baked from (the per-term normal blur reads it)

    // Bakes both LUTs (~80 ms; the last 8 profiles' CPU tables are kept per process, so a
    // renderer that switches back and forth, or many renderers, bake each profile once).
    // `profile` has at least one term.
    static PreIntegratedTables bake(const physics::GaussianSum& profile, const std::string& label);
};

// The per-channel shares of a detail tile of `periodMm` that scattering keeps: the profile's
// 1-D transfer function at that period, Σ w_i exp(−2π² v_i / λ²) / Σ w_i.
glm::vec3 scatteringTransfer(const physics::GaussianSum& profile, double periodMm);

}  // namespace dermis
