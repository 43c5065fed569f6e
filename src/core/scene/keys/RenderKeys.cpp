// The render keys (render.*): output size and view, technique switches, exposure, tone curve.
#include "dermis/scene/View.h"
#include "keys/Schemas.h"

namespace dermis::scene_detail {

namespace {

const EnumTable<SeamMode> kSeamModes{{"mask", SeamMode::Mask},
                                     {"dilate", SeamMode::Dilate},
                                     {"clear-color", SeamMode::ClearColor},
                                     {"none", SeamMode::None}};
const EnumTable<RenderMethod> kMethods{{"texture-space", RenderMethod::TextureSpace},
                                       {"pre-integrated", RenderMethod::PreIntegrated}};
const EnumTable<Tonemap> kTonemaps{
    {"none", Tonemap::None}, {"reinhard", Tonemap::Reinhard}, {"aces", Tonemap::Aces}};

const Range kTextureSize = closed(1, kMaxTextureSizeTexels);

}  // namespace

const Schema<RenderDesc>& renderSchema() {
    static const Schema<RenderDesc> s = [] {
        Schema<RenderDesc> r{
            {
                tagged(Invalidates::Layout,
                       enumeration("method", &RenderDesc::method, kMethods, "docs/methods.md",
                                   "How the profile's diffusion is rendered: texture-space "
                                   "(d'Eon & Luebke 2007: irradiance in UV space, blurred) or "
                                   "pre-integrated (Penner & Borshukov 2011: a LUT over N.L and "
                                   "curvature, per-channel blurred normals, no UV-space passes).")),
                tagged(Invalidates::Screen,
                       integer("width", &RenderDesc::width, kTextureSize, "pixels", "dermis",
                               "Output image width (--width overrides it).")),
                tagged(Invalidates::Screen,
                       integer("height", &RenderDesc::height, kTextureSize, "pixels", "dermis",
                               "Output image height (--height overrides it).")),
                tagged(
                    Invalidates::Layout,
                    integer("irradiance_size", &RenderDesc::irradianceSize, kTextureSize, "texels",
                            "technique §1.3",
                            "Side of the square UV-space irradiance, stretch and blur targets.")),
                integer("shadow_size", &RenderDesc::shadowSize, kTextureSize, "texels",
                        "technique §7", "Side of each light's shadow map."),
                boolean(
                    "stretch_correction", &RenderDesc::stretchCorrection, "technique §3.3",
                    "Scale blur taps by the stretch map; false: one average stretch everywhere."),
                boolean("blurred_stretch", &RenderDesc::blurredStretch, "technique §3.4",
                        "Level k's taps use the stretch map blurred like level k; false: every "
                        "level uses the raw stretch map (faceting on the wide levels; for "
                        "comparisons)."),
                boolean("energy_conservation", &RenderDesc::energyConservation, "technique §4.4",
                        "Weight diffuse light by rho_dt, the energy the specular did not reflect."),
                tagged(Invalidates::Upload, boolean("gamma", &RenderDesc::gamma, "technique §7",
                                                    "Linearise sRGB maps and encode the output; "
                                                    "false: neither (for comparisons).")),
                boolean("transmission", &RenderDesc::transmission, "technique §6",
                        "Light through thin parts from every shadowed light (translucent "
                        "shadow maps); false: no TSM pass and no thickness."),
                tagged(Invalidates::Layout,
                       enumeration("seams", &RenderDesc::seams, kSeamModes, "technique §3.5",
                                   "How UV seams are kept out of the blurs.")),
                boolean("culling", &RenderDesc::culling, "Jimenez & Gutierrez 2008",
                        "Shade and blur only the UV texels this view reads (and those within "
                        "the blur chain's reach of them); false: every texel."),
                tagged(Invalidates::Layout,
                       boolean(
                           "lod", &RenderDesc::lod, "Jimenez & Gutierrez 2008",
                           "Irradiance resolution follows the object's size on screen (up to three "
                           "halvings of irradiance_size, none below 128); false: always "
                           "irradiance_size.")),
                number("lod_texels_per_pixel", &RenderDesc::lodTexelsPerPixel, closed(0.25, 16.0),
                       "texels per pixel", "dermis",
                       "With lod: the least irradiance texels per output pixel across, at the mean "
                       "UV density and the depth of the object's centre."),
                tagged(Invalidates::Screen,
                       withRange("one of: 1, 2, 4, 8, 16",
                                 integer("msaa", &RenderDesc::msaa, closed(1, 16),
                                         "samples per pixel", "dermis",
                                         "Anti-aliasing: 1, 2, 4, 8 or 16 samples per pixel of "
                                         "the final image (MSAA). The PNG averages what each "
                                         "sample displays (exposed, tone mapped, clamped), so "
                                         "a highlight narrower than a pixel is not a white "
                                         "dot; the EXR averages the linear radiance. 1: off "
                                         "(stair-stepped edges). The UV-space passes are "
                                         "unaffected."))),
                tagged(Invalidates::View,
                       boolean("specular_aa", &RenderDesc::specularAa, "Kaplanyan & Hill 2016",
                               "Specular anti-aliasing: widen every lobe's m^2 by the variance of "
                               "the normals the pixel covers (at most +0.18), so highlights "
                               "narrower than a pixel at silhouettes and fine bumps do not land "
                               "on single pixels as white dots; false: the lobes as given.")),
                tagged(Invalidates::View,
                       number("exposure", &RenderDesc::exposure, anyValue(), "EV stops", "dermis",
                              "Scales radiance by 2^exposure before tone mapping (PNG only; EXR is "
                              "linear).")),
                tagged(Invalidates::View,
                       enumeration("tonemap", &RenderDesc::tonemap, kTonemaps, "dermis",
                                   "Tone curve after exposure (PNG only).")),
            },
            [](const ParseContext& c, const json&, const std::string& p, RenderDesc& d) {
                const int n = d.msaa;
                if ((n & (n - 1)) != 0)
                    c.fail(joinKey(p, "msaa"),
                           fmt::format("{} is not a power of two (1, 2, 4, 8 or 16)", n));
            }};
        static const std::string views = "one of: " + viewGrammar();
        auto view = field<RenderDesc>(
            "view", "string", "—", views, "dermis",
            "What to output: the final image or an intermediate (--view overrides it).");
        view.read = [](const ParseContext& c, const json& j, const std::string& p, RenderDesc& d) {
            const std::string v = readString(c, j, p);
            std::string why;
            if (!parseView(v, &why)) c.fail(p, why);
            d.view = v;
        };
        view.write = [](const RenderDesc& d, const WriteOptions&) -> std::optional<json> {
            return d.view;
        };
        view.invalidates = Invalidates::View;
        r.fields.push_back(std::move(view));
        r.fields.push_back(tagged(Invalidates::View,
                                  vec3("background", &RenderDesc::background, VecKind::Color,
                                       "linear RGB", "dermis", "Radiance behind the objects.")));
        return r;
    }();
    return s;
}

}  // namespace dermis::scene_detail

namespace dermis {

const char* renderMethodName(RenderMethod m) {
    for (const auto& [name, value] : scene_detail::kMethods)
        if (value == m) return name.c_str();
    DERMIS_ASSERT(false && "render method missing from the key table");
    return "";
}

}  // namespace dermis
