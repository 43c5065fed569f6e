#pragma once
// The scene as plain data: what a scene file (docs/scene-format.md, docs/scene-format.md) says,
// after parsing, validation and --set overrides. The renderer, the viewer's panels and
// the CLI all read and edit these structs; defaults here are the documented defaults.
#include <filesystem>
#include <glm/vec3.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dermis/physics/GaussianSum.h"

namespace dermis {

enum class Projection { Perspective, Orthographic };

struct CameraDesc {
    Projection projection = Projection::Perspective;
    glm::vec3 eye{0.0f, 0.0f, 10.0f};    // scene units
    glm::vec3 target{0.0f, 0.0f, 0.0f};  // scene units
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovYDeg = 30.0f;       // perspective: full vertical field of view, (0, 180)
    float orthoHeight = 100.0f;  // orthographic: full visible height, scene units, > 0
};

enum class LightType { Directional, Point, Spot };

struct LightDesc {
    LightType type = LightType::Directional;
    glm::vec3 toLight{0.0f, 0.0f, 1.0f};     // directional: from the surface toward the light
    glm::vec3 position{0.0f, 0.0f, 10.0f};   // point/spot: scene units
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // spot: the direction the spot points to
    float innerConeDeg = 20.0f;              // spot: full intensity inside this half-angle
    float outerConeDeg = 30.0f;              // spot: zero outside this half-angle
    glm::vec3 color{1.0f, 1.0f, 1.0f};       // linear RGB
    // Directional: irradiance C·I on a surface facing the light. Point/spot: irradiance
    // C·I/d² at distance d in scene units (so C·I at one scene unit).
    float intensity = 1.0f;
    bool shadow = true;
    // Receiver normal offset of the shadow lookup, in shadow texels, at grazing light (it
    // scales with sin θ, so a surface facing the light gets none): common/shadow.glsl.
    float shadowBiasTexels = 1.0f;
    // Radius of the percentage-closer filter in shadow texels: 0 one bilinear tap (hard),
    // 1 a 3 × 3 grid, up to 4 (a 9 × 9 grid spaced radius / 4).
    float shadowPcfRadiusTexels = 1.0f;
};

struct TransformDesc {
    glm::vec3 translate{0.0f};  // scene units
    glm::vec3 rotateDeg{0.0f};  // Euler angles, applied X, then Y, then Z
    glm::vec3 scale{1.0f};
};

// Which of the mesh's glTF animations plays, and how (core/scene/Rig.h). At scene time T
// (dermis render --time T, the frames of a sequence) the clip is sampled at
// time + speed × T, wrapped into its duration when loop is on, else clamped to it.
struct AnimationDesc {
    std::string clip;    // the animation's name, or its index as decimal digits; "" = none
    double time = 0.0;   // s
    double speed = 1.0;  // clip seconds per scene second
    bool loop = true;
    bool operator==(const AnimationDesc&) const = default;
};

// One joint's pose edit, applied after the animation (or to the rest pose): the rotation
// multiplies the joint's local rotation on the right (Euler X, then Y, then Z, about the
// joint's own axes), the translation adds to its local translation (glTF node units).
struct JointPoseDesc {
    std::string joint;  // glTF node name
    glm::vec3 rotateDeg{0.0f};
    glm::vec3 translate{0.0f};
    bool operator==(const JointPoseDesc&) const = default;
};

struct ObjectDesc {
    std::string mesh;  // resolved path (see Scene::resolveAsset) or "builtin:NAME"
    TransformDesc transform;
    std::string material = "skin";
    // The mesh's UVs put v = 0 at the bottom of the images (OpenGL's convention, e.g. the
    // Lee Perry-Smith GLB, whose maps three.js loads with flipY): v is flipped on load.
    bool flipV = false;
    AnimationDesc animation;
    std::vector<JointPoseDesc> pose;
    // Morph target weights in the mesh's order (its glTF meshes' targets, in file order),
    // overriding the file's defaults and the animation; fewer than the targets: the rest keep
    // theirs.
    std::vector<float> morphWeights;
};

enum class ProfileKind { GpuGems3, Gdc2007, None, Custom };

struct ProfileDesc {
    ProfileKind kind = ProfileKind::GpuGems3;
    physics::GaussianSum custom;  // used when kind == Custom
    // The Gaussian sum the renderer uses (the table for presets, `custom` otherwise);
    // empty for None.
    physics::GaussianSum gaussians() const;
};

enum class SpecularModel { Ksk, BlinnPhong, Phong, None };

struct SpecularLobe {
    float weight = 1.0f;     // relative lobe weight (technique §5.4)
    float roughness = 0.3f;  // Beckmann m, (0, 1]
};

struct SpecularDesc {
    SpecularModel model = SpecularModel::Ksk;
    float rhoS = 0.18f;   // specular intensity ρs, multiplied by the specular map
    float f0 = 0.02778f;  // Fresnel reflectance at normal incidence (IOR 1.4)
    std::vector<SpecularLobe> lobes{SpecularLobe{}};
    // Beckmann term from the 512² lookup texture (technique §5.2). Off by default: the table
    // under-reads the peak at N·H → 1 for small m (−54 % at m = 0.05, clamp-to-edge at the last
    // texel centre; physics/Luts.h), and evaluating P_H is as cheap on current GPUs.
    bool lut = false;
};

// Optional rim light (technique §7, talk "optional rim light"; the formula is ours, technique §7's
// [D] suggestion): C·I·(1 − N·V)^power, white by default, added in the final pass and
// scaled by the AO map. Off while intensity is 0.
struct RimDesc {
    float intensity = 0.0f;             // ≥ 0; 0 = off
    glm::vec3 color{1.0f, 1.0f, 1.0f};  // linear RGB
    float power = 4.0f;                 // ≥ 1: higher is a thinner rim
};

// Tileable detail bumps (technique §7, the talk): heights of several small tiling height maps
// are summed and one normal is derived from the sum (averaging per-tile normals instead
// is only there for the talk's comparison, technique §9 row 16), then combined with the base
// normal map. The tiles are procedural pore fields
// (physics/DetailBumps.h), one per entry, each with its own seed. Off without tiles.
struct DetailTileDesc {
    float scale = 32.0f;  // tile repeats per UV unit, > 0
    float weight = 1.0f;  // height weight of this tile, ≥ 0
};
enum class DetailCombine { Heights, Normals };
struct DetailDesc {
    std::vector<DetailTileDesc> tiles;  // 0–4 tiles; empty = no detail bumps
    float strength =
        4096.0f;   // K: heights per UV unit giving a 45° slope (talk: 4048); larger is flatter
    int seed = 1;  // first tile's pattern; tile i uses seed + i
    int tileSizeTexels = 256;  // side of each generated tile, 16–2048
    // Heights: the talk's method. Normals: each tile's own normal, averaged (flattens the
    // bumps; for the comparison only).
    DetailCombine combine = DetailCombine::Heights;
};

// The participating medium `dermis reference --mode volume` walks inside the object
// (docs/reference.md, "Volume mode"); the real-time renderer does not read it. Either a
// named single-medium preset of `dermis fit` (skin1, marble, ...: its σa and σs′ with g = 0
// and its η) or explicit coefficients. Lengths mm, coefficients mm⁻¹.
struct MediumDesc {
    std::string preset;           // non-empty: the preset, and the numbers below unused
    glm::vec3 sigmaAPerMm{0.0f};  // absorption σa, each ≥ 0
    glm::vec3 sigmaSPerMm{0.0f};  // scattering σs (not reduced), each ≥ 0; σa + σs > 0
    float g = 0.0f;               // Henyey–Greenstein mean cosine, (−1, 1)
    float ior = 1.4f;             // the boundary's index, inside over outside, [1, 3]
    bool operator==(const MediumDesc&) const = default;
};

struct MaterialDesc {
    std::string albedoMap;               // sRGB colour map; empty: use `albedo`
    glm::vec3 albedo{0.8f, 0.6f, 0.5f};  // linear RGB constant, [0, 1]
    std::string normalMap;               // tangent-space normal map (linear)
    std::string specularMap;             // ρs multiplier map (linear, grey)
    std::string aoMap;                   // ambient occlusion (linear, grey)
    std::string roughnessMap;            // multiplies every lobe's roughness m (linear, grey)
    float mix = 0.5f;                    // pre-scatter exponent, [0, 1] (technique §4.3)
    // Scales the light transmitted through thin parts (technique §6), ≥ 0; 0: none for
    // this material. 1 is the physical amount of the profile's terms.
    float transmission = 1.0f;
    ProfileDesc profile;
    SpecularDesc specular;
    RimDesc rim;
    DetailDesc detail;
    std::optional<MediumDesc> medium;  // none: --mode volume walks skin1 and says so
};

enum class SeamMode { Mask, Dilate, ClearColor, None };
// How the diffusion profile reaches the image (docs/methods.md): texture-space diffusion
// (d'Eon & Luebke 2007, the UV-space passes), or pre-integrated skin (Penner & Borshukov
// 2011: a LUT over N·L and curvature, no UV-space passes).
enum class RenderMethod { TextureSpace, PreIntegrated };
// The render.method key's value for `m` ("texture-space", "pre-integrated"), from the key
// table (core/scene/keys/RenderKeys.cpp), the one list of the names.
const char* renderMethodName(RenderMethod m);
enum class Tonemap { None, Reinhard, Aces };

struct RenderDesc {
    RenderMethod method = RenderMethod::TextureSpace;
    int width = 1024;  // output pixels
    int height = 1024;
    int irradianceSize = 1024;      // texels per side of the UV-space targets
    int shadowSize = 2048;          // texels per side of each shadow map
    bool stretchCorrection = true;  // technique §3.3; false: one average stretch everywhere
    // Technique §3.4: level k's taps use the stretch map blurred like level k; false: every
    // level uses the raw stretch S₀ (the chapter's comparison; faceting on wide levels).
    bool blurredStretch = true;
    bool energyConservation = true;  // technique §4.4
    bool gamma = true;               // technique §7; false: no linearisation, no encoding
    // Light through thin parts by translucent shadow maps (technique §6), for every
    // shadowed light; false: no TSM is rendered and no thickness computed.
    bool transmission = true;
    SeamMode seams = SeamMode::Mask;  // technique §3.5
    // Texture-space culling (docs/architecture.md "Culling and LOD"): shade and blur only the
    // UV texels this view's pixels read, and those within the blur chain's reach of them.
    bool culling = true;
    // Irradiance LOD: the UV targets' resolution follows the object's size on screen
    // (halvings of irradiance_size: at most kMaxLodHalvings, none below kMinLodTexels,
    // core/render/Renderer.h); false pins it at irradiance_size.
    bool lod = true;
    float lodTexelsPerPixel = 1.0f;  // the LOD keeps at least this many texels per pixel across
    // Anti-aliasing: samples per pixel of the composite (MSAA), resolved in linear radiance
    // before exposure and tone mapping; 1: one sample at each pixel's centre (aliased edges).
    int msaa = 4;
    // Geometric specular anti-aliasing: every lobe's m² widened by the variance of the
    // normals across the pixel (composite.frag); false: the lobes as given (for comparisons).
    bool specularAa = true;
    float exposure = 0.0f;  // EV stops applied before tone mapping (PNG only)
    Tonemap tonemap = Tonemap::None;
    std::string view = "final";  // one of viewGrammar() (core/scene/View.h)
    glm::vec3 background{0.0f};  // linear RGB behind the objects
};

struct Scene {
    double unitsMm = 1.0;  // millimetres per scene unit, > 0
    CameraDesc camera;
    std::vector<LightDesc> lights;
    glm::vec3 ambient{0.0f};  // constant irradiance, linear RGB
    std::string environment;  // resolved path of an equirectangular .hdr, or empty
    float environmentIntensity = 1.0f;
    float environmentRotationDeg = 0.0f;  // about +Y; 0: the image centre faces −Z
    std::vector<ObjectDesc> objects;
    std::map<std::string, MaterialDesc> materials;
    RenderDesc render;
    std::filesystem::path sourcePath;  // the scene file, empty for built-in scenes
};

}  // namespace dermis
