#pragma once
// `dermis reference`'s renderer (docs/reference.md, "The command"): a Monte Carlo path tracer
// of the scene `dermis render` draws, in the same units, so the two images compare directly.
//
// Per pixel sample: a camera ray (box filter over the pixel) to its first surface x_o; there
//   L = post(x_o) · ρdt(N·V) · D(x_o) + Σ_lights E·s·ρs·(N·L)·f_spec(N, V, L),
//   D(x_o) = ∫ R̂(|x_o − x_i|) · pre(x_i) · E(x_i) dA_i,
//   E(x) = Σ_lights E·s·max(N·L, 0)·ρdt(N·L) + ambient·AO(x) + ∫ L_env(ω) V(ω) max(N·ω, 0) dω,
// the formulas of shaders/composite/composite.frag and shaders/common/irradiance.glsl with
// each approximation replaced by what it approximates: D by one sample of the profile as a
// separable BSSRDF (ProfileProbe: probe rays reach the far side of thin parts, so no
// shadow map and no translucency term), the shadow maps by ray-cast shadows s, the
// environment's SH irradiance by importance-sampled rays with ray-cast visibility V.
// R̂ is the material's profile normalised to white, pre = albedo^mix, post = albedo^(1−mix).
// With profile "none" the diffuse is albedo(x_o)·E(x_o), as in the renderer.
//
// Volume mode (options.mode) replaces D(x_o) for materials with a medium by a random walk
// (RandomWalk.h) from x_o into the object's closed mesh: the walk starts in a direction of
// density cos θ (1 − F(cos θ)) / (c π) (F the boundary's Fresnel reflectance from inside, c
// its normalisation, Medium.h), reflects internally by F, and where it leaves at x_i scores
// pre(x_i) · E(x_i), one spectral walk for the three channels (walkSpectral), divided by
// R∞ unless options say the
// albedo is absolute. The outside couples to the medium as the renderer couples them: what
// the specular lobes do not reflect (ρdt) enters, diffusely.
//
// Not modelled (the renderer's extras, not light transport): rim light, detail bumps,
// materials.*.transmission (the probes carry all transmission at its physical amount).
// Deterministic: pixel p's samples draw from their own stream of (seed, p), so the image
// depends on the seed and spp, never on the thread count or the tile order.
#include <atomic>
#include <cstdint>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dermis/asset/Image.h"
#include "dermis/scene/SceneAssets.h"
#include "dermis/scene/SceneDesc.h"

namespace dermis::reference {

// A material map as the renderer's shaders sample it: 8-bit texels decoded once (sRGB
// colour maps to linear, grey maps reduced to luma as the renderer's upload does),
// bilinear between texel centres, repeating (GL_REPEAT).
class ReferenceTexture {
public:
    // RGB from a colour map of 1–4 channels (grey is replicated); `srgb`: decode the sRGB curve.
    static ReferenceTexture colour(const Image8& image, bool srgb, const std::string& name);
    // One value per texel: the first channel of grey maps, (77 R + 150 G + 29 B) / 256 of
    // colour maps.
    static ReferenceTexture grey(const Image8& image, const std::string& name);
    glm::dvec3 sample(const glm::dvec2& uv) const;

private:
    // Every texel through decode(first byte, channel count) → linear RGB.
    template <typename Decode>
    static ReferenceTexture decoded(const Image8& image, const std::string& name, Decode decode);

    int mWidth = 0, mHeight = 0;
    std::vector<glm::vec3> mTexels;  // row 0 = top (v = 0)
};

// A material with its maps decoded; absent maps read as the renderer's 1×1 white.
struct ReferenceMaterial {
    MaterialDesc desc;
    std::optional<ReferenceTexture> albedo, normal, specular, ao, roughness;
};
// Decodes the maps `desc` names from `assets` (which must hold them: completeSceneAssets);
// `gamma` as render.gamma (false: the albedo's encoded values are used as linear).
ReferenceMaterial makeReferenceMaterial(const MaterialDesc& desc, const SceneAssets& assets,
                                        bool gamma);

// One object posed in the world (its transform, deformation at the scene time and flip_v
// applied), scene units; normals unit, tangents xyz unit with w the bitangent sign.
struct ReferenceObject {
    std::string name;
    std::vector<glm::vec3> positionsWorld, normalsWorld;
    std::vector<glm::vec4> tangentsWorld;
    std::vector<glm::vec2> uvs;
    std::vector<uint32_t> indices;  // triangle list
    const ReferenceMaterial* material = nullptr;
};

struct ReferenceOptions {
    int samplesPerPixel = 64;
    uint64_t seed = 1;
    int threads = 0;    // 0: one per hardware thread
    int tileSize = 16;  // pixels per tile side
    // Called after each finished tile (serialised; from a worker thread).
    std::function<void(int tilesDone, int tilesTotal)> progress;
    const std::atomic<bool>* cancel = nullptr;  // set: stop after the tiles in flight
    // The environment map (scene.environment's radiance, linear RGB(A)); null: none.
    const ImageF* environment = nullptr;
    // What the pixels hold, as render.view: the final image, its diffuse or specular part
    // alone, or one channel of the final image as grey.
    enum class Component { Final, Diffuse, Specular, R, G, B };
    Component component = Component::Final;
    // How light travels under the surface of a material with a profile. Profile: by the
    // profile as a separable BSSRDF. Volume: by a random walk through the material's
    // medium (materials.NAME.medium) inside the object's closed mesh, for every material
    // that has one; the others as in Profile.
    enum class Mode { Profile, Volume };
    Mode mode = Mode::Profile;
    // Volume mode: what the material's albedo means. Normalised: the colour a flat,
    // uniformly lit surface shows, as in `render` (each channel's walks are divided by the
    // medium's semi-infinite reflectance R∞, so the medium says how light spreads and the
    // albedo how much returns). Absolute: a thin pigment layer over the medium (pre/post as
    // mix splits it), the medium's own reflectance kept; albedo 1 is the medium alone.
    enum class MediumAlbedo { Normalised, Absolute };
    MediumAlbedo mediumAlbedo = MediumAlbedo::Normalised;
};

// Width × height from scene.render, 4 channels (alpha 1), linear radiance before exposure
// and tone mapping, as `dermis render --out x.exr` writes it. Nothing when cancelled.
// Throws dermis::Error naming the object for a mesh the ray caster refuses (in volume
// mode, a mesh with a medium that is not closed), or the material for an invalid profile
// or medium.
std::optional<ImageF> renderReference(const Scene& scene, std::span<const ReferenceObject> objects,
                                      const ReferenceOptions& options);

}  // namespace dermis::reference
