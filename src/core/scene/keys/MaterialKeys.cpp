// A material's keys (materials.NAME.*): albedo, maps, profile, specular, rim, detail and
// the reference's medium.
#include <cmath>

#include "dermis/physics/MaterialPresets.h"
#include "keys/Schemas.h"

namespace dermis::scene_detail {

namespace {

const EnumTable<SpecularModel> kSpecularModels{{"ksk", SpecularModel::Ksk},
                                               {"blinn-phong", SpecularModel::BlinnPhong},
                                               {"phong", SpecularModel::Phong},
                                               {"none", SpecularModel::None}};
const EnumTable<DetailCombine> kDetailCombines{{"heights", DetailCombine::Heights},
                                               {"normals", DetailCombine::Normals}};
// Presets only; the object form {"gaussians": [...]} is ProfileKind::Custom.
const EnumTable<ProfileKind> kProfilePresets{{"gpu-gems-3", ProfileKind::GpuGems3},
                                             {"gdc-2007", ProfileKind::Gdc2007},
                                             {"none", ProfileKind::None}};

}  // namespace

const Schema<MediumDesc>& mediumObjectSchema();

namespace {

// materials.NAME.medium: a single-medium preset's name or the object form. Only
// `dermis reference --mode volume` reads it, so a change invalidates nothing the renderer holds.
Field<MaterialDesc> mediumField() {
    auto names = [] {
        std::vector<std::string> out;
        for (const physics::MaterialPreset& p : physics::materialPresets())
            if (p.model != physics::ProfileModel::Layers) out.push_back(p.name);
        return out;
    };
    std::string list;
    for (const std::string& n : names()) list += (list.empty() ? "" : ", ") + n;
    auto f = field<MaterialDesc>(
        "medium", "string or object", "—",
        "one of: " + list + "; or {\"sigma_a_per_mm\": [...], \"sigma_s_per_mm\": [...]}",
        "docs/reference.md",
        "The participating medium dermis reference --mode volume walks inside the object "
        "(a preset of dermis fit, or coefficients); render does not read it.");
    f.defaultText = "none (--mode volume walks skin1)";
    f.read = [names, list](const ParseContext& c, const json& j, const std::string& p,
                           MaterialDesc& d) {
        const std::string expected =
            "one of: " + list + ", or an object {\"sigma_a_per_mm\": [...], ...}";
        if (j.is_string()) {
            const auto name = j.get<std::string>();
            const physics::MaterialPreset* preset = physics::findMaterialPreset(name);
            if (!preset) c.fail(p, unknownValue(name, names(), expected));
            if (preset->model == physics::ProfileModel::Layers)
                c.fail(p, fmt::format("'{}' is layered; a volume walk needs one medium ({})",
                                      preset->name, expected));
            MediumDesc m;
            m.preset = preset->name;
            d.medium = m;
            return;
        }
        if (!j.is_object())
            c.fail(p, fmt::format("expected {}, got {}", expected, describeJson(j)));
        MediumDesc m;
        readObject(c, j, p, mediumObjectSchema(), m);
        d.medium = m;
    };
    f.write = [](const MaterialDesc& d, const WriteOptions& w) -> std::optional<json> {
        if (!d.medium) return std::nullopt;
        if (!d.medium->preset.empty()) return d.medium->preset;
        return writeObject(mediumObjectSchema(), *d.medium, w);
    };
    f.describeChildren = [](const MaterialDesc&, const std::string& p,
                            std::vector<SceneKeyDoc>& out) {
        describeSchema(mediumObjectSchema(), MediumDesc{}, p, out);
    };
    f.invalidates = Invalidates::None;
    f.changes = [](const MaterialDesc&, const MaterialDesc&, Invalidates) {
        return Invalidates::None;
    };
    return f;
}

}  // namespace

const Schema<SpecularLobe>& lobeSchema() {
    static const Schema<SpecularLobe> s{
        {
            number("weight", &SpecularLobe::weight, atLeast(0), "—", "technique §5.4",
                   "Relative lobe weight; the talk's four lobes sum to 1.1."),
            number("roughness", &SpecularLobe::roughness, openClosed(0, 1), "—", "technique §5.3",
                   "Beckmann roughness m (skin average 0.3)."),
        },
        {}};
    return s;
}

const Schema<SpecularDesc>& specularSchema() {
    static const Schema<SpecularDesc> s = [] {
        Schema<SpecularDesc> sp{
            {
                enumeration("model", &SpecularDesc::model, kSpecularModels, "technique §5.1",
                            "Specular BRDF: Kelemen/Szirmay-Kalos with Beckmann and Schlick, or a "
                            "comparison model, or none."),
                number("rho_s", &SpecularDesc::rhoS, atLeast(0), "—", "technique §5.3",
                       "Specular intensity; multiplied by specular_map where one is given."),
                number("f0", &SpecularDesc::f0, closed(0, 1), "—", "technique §5.1",
                       "Fresnel reflectance at normal incidence; 0.02778 is IOR 1.4."),
            },
            {}};
        // ior is another way to write f0, so it is read but never written back.
        auto ior = field<SpecularDesc>("ior", "number", "—", ">= 1", "technique §5.1",
                                       "Index of refraction; sets f0 = ((n-1)/(n+1))^2. Give "
                                       "f0 or ior, not both.");
        ior.defaultText = "1.4 (the f0 default)";
        ior.read = [](const ParseContext& c, const json& j, const std::string& p, SpecularDesc& d) {
            const double n = readNumber(c, j, p, atLeast(1));
            d.f0 = static_cast<float>(std::pow((n - 1.0) / (n + 1.0), 2.0));
        };
        sp.fields.push_back(std::move(ior));
        sp.fields.push_back(array("lobes", &SpecularDesc::lobes, &lobeSchema, 1,
                                  static_cast<size_t>(kMaxSpecularLobes), "technique §5.4",
                                  "KSK lobes summed as sum_j w_j KSK(m_j); the talk used four."));
        sp.fields.push_back(boolean("lut", &SpecularDesc::lut, "technique §5.2",
                                    "Beckmann term from the 512² lookup texture; false: "
                                    "evaluated analytically."));
        sp.check = [](const ParseContext& c, const json& j, const std::string& p, SpecularDesc&) {
            if (j.contains("f0") && j.contains("ior"))
                c.fail(joinKey(p, "ior"), "give either f0 or ior, not both");
        };
        return sp;
    }();
    return s;
}

const Schema<RimDesc>& rimSchema() {
    static const Schema<RimDesc> s{
        {
            number("intensity", &RimDesc::intensity, atLeast(0), "—", "technique §7",
                   "Rim light strength; 0 turns it off. Radiance C·I·(1 − N·V)^power, "
                   "scaled by the AO map."),
            vec3("color", &RimDesc::color, VecKind::Color, "linear RGB", "technique §7",
                 "Rim light colour."),
            number("power", &RimDesc::power, atLeast(1), "—", "technique §7",
                   "Falloff exponent of (1 − N·V): higher is a thinner rim."),
        },
        {}};
    return s;
}

const Schema<DetailTileDesc>& detailTileSchema() {
    static const Schema<DetailTileDesc> s{
        {
            number("scale", &DetailTileDesc::scale, above(0), "repeats per UV unit", "technique §7",
                   "How many times the tile repeats across the texture."),
            number("weight", &DetailTileDesc::weight, atLeast(0), "—", "technique §7",
                   "Weight of this tile's height in the sum."),
        },
        {}};
    return s;
}

const Schema<DetailDesc>& detailSchema() {
    static const Schema<DetailDesc> s{
        {
            tagged(
                Invalidates::Upload,
                array(
                    "tiles", &DetailDesc::tiles, &detailTileSchema, 0,
                    static_cast<size_t>(kMaxDetailTiles), "technique §7",
                    "Procedural pore tiles whose heights are summed before one normal is derived; "
                    "empty: no detail bumps. The talk used four.")),
            number("strength", &DetailDesc::strength, above(0), "heights per UV unit",
                   "technique §7",
                   "K of the talk's normal (h_c − h_o, s·(h_c − h_u), |ddx uv|·K): larger is "
                   "flatter."),
            tagged(
                Invalidates::Upload,
                integer("seed", &DetailDesc::seed, closed(0, 1000000), "—", "physics/DetailBumps.h",
                        "Pattern of the first tile; tile i uses seed + i.")),
            tagged(Invalidates::Upload,
                   integer("tile_size", &DetailDesc::tileSizeTexels, closed(16, 2048), "texels",
                           "physics/DetailBumps.h", "Side of each generated tile.")),
            enumeration("combine", &DetailDesc::combine, kDetailCombines, "technique §7",
                        "heights: sum the tiles' heights, then derive one normal (the talk's "
                        "method); normals: average each tile's own normal, which flattens the "
                        "bumps (for the comparison only)."),
        },
        {}};
    return s;
}

// The object form of a medium: {"sigma_a_per_mm": [...], "sigma_s_per_mm": [...], ...}.
const Schema<MediumDesc>& mediumObjectSchema() {
    static const Schema<MediumDesc> s = [] {
        Schema<MediumDesc> m{
            {
                vec3("sigma_a_per_mm", &MediumDesc::sigmaAPerMm, VecKind::Color, "mm⁻¹",
                     "technique §2.1", "Absorption coefficient σa per channel."),
                vec3("sigma_s_per_mm", &MediumDesc::sigmaSPerMm, VecKind::Color, "mm⁻¹",
                     "technique §2.1",
                     "Scattering coefficient σs per channel (not reduced: σs′ = σs (1 − g))."),
                number("g", &MediumDesc::g, open(-1, 1), "—", "docs/reference.md",
                       "Henyey–Greenstein mean cosine of the phase function (0 isotropic)."),
                number("ior", &MediumDesc::ior, closed(1, 3), "—", "docs/reference.md",
                       "Index of refraction of the boundary, inside over outside (1: index "
                       "matched)."),
            },
            [](const ParseContext& c, const json&, const std::string& p, MediumDesc& d) {
                for (int ch = 0; ch < 3; ++ch)
                    if (!(d.sigmaAPerMm[ch] + d.sigmaSPerMm[ch] > 0.0f))
                        c.fail(p, fmt::format("sigma_a_per_mm + sigma_s_per_mm is 0 in {}; a "
                                              "medium must attenuate every channel",
                                              ch == 0   ? "red"
                                              : ch == 1 ? "green"
                                                        : "blue"));
            }};
        m.fields[0].required = m.fields[1].required = true;
        return m;
    }();
    return s;
}

const Schema<MaterialDesc>& materialSchema() {
    static const Schema<MaterialDesc> s = [] {
        Schema<MaterialDesc> m;
        auto albedo = field<MaterialDesc>(
            "albedo", "file or [r, g, b]", "sRGB file or linear RGB", "a file, or each in [0, 1]",
            "technique §4.3", "Diffuse colour: an sRGB colour map, or a linear constant.");
        albedo.read = [](const ParseContext& c, const json& j, const std::string& p,
                         MaterialDesc& d) {
            if (j.is_string()) {
                d.albedoMap = readAsset(c, j, p, AssetRule{});
            } else if (j.is_array()) {
                d.albedo = glm::vec3(readVec3(c, j, p, VecKind::UnitColor));
                d.albedoMap.clear();
            } else {
                c.fail(p, fmt::format("expected a file name or an array of 3 numbers, got {}",
                                      describeJson(j)));
            }
        };
        albedo.write = [](const MaterialDesc& d, const WriteOptions& w) -> std::optional<json> {
            if (!d.albedoMap.empty()) return writeAsset(d.albedoMap, w);
            return vecJson(d.albedo);
        };
        albedo.invalidates = Invalidates::Upload;
        albedo.changes = [](const MaterialDesc& a, const MaterialDesc& b, Invalidates tag) {
            return a.albedoMap == b.albedoMap && a.albedo == b.albedo ? Invalidates::None : tag;
        };
        albedo.resolve = [](const ParseContext& c, const std::string& p, MaterialDesc& d) {
            d.albedoMap = resolveAssetName(c, p, d.albedoMap);
        };
        m.fields.push_back(std::move(albedo));
        m.fields.push_back(
            tagged(Invalidates::Upload,
                   asset("normal_map", &MaterialDesc::normalMap, AssetRule{}, "\"\": none",
                         "technique §7", "Tangent-space normal map (linear); needs tangents.")));
        m.fields.push_back(
            tagged(Invalidates::Upload,
                   asset("specular_map", &MaterialDesc::specularMap, AssetRule{}, "\"\": none",
                         "technique §5.3", "Grey rho_s multiplier map (linear).")));
        m.fields.push_back(tagged(
            Invalidates::Upload,
            asset("ao_map", &MaterialDesc::aoMap, AssetRule{}, "\"\": none", "technique §7",
                  "Ambient occlusion (linear); scales ambient and environment light only.")));
        m.fields.push_back(
            tagged(Invalidates::Upload,
                   asset("roughness_map", &MaterialDesc::roughnessMap, AssetRule{}, "\"\": none",
                         "technique §5.3",
                         "Grey map (linear) multiplying every lobe's roughness m, e.g. "
                         "painted per facial region (Weyrich et al. 2006).")));
        m.fields.push_back(number("mix", &MaterialDesc::mix, closed(0, 1), "—", "technique §4.3",
                                  "Pre-scatter exponent: albedo^mix before the blurs, "
                                  "albedo^(1-mix) after (0 post-scatter, 1 pre-scatter)."));
        auto profile = field<MaterialDesc>(
            "profile", "string or object", "—",
            "one of: " + enumNames(kProfilePresets) + "; or {\"gaussians\": [...]}",
            "technique §2.7",
            "Diffusion profile: a preset table or a custom sum of Gaussians; none: no "
            "subsurface blur.");
        profile.read = [](const ParseContext& c, const json& j, const std::string& p,
                          MaterialDesc& d) {
            const std::string expected =
                "one of: " + enumNames(kProfilePresets) + ", or an object {\"gaussians\": [...]}";
            if (j.is_string()) {
                const auto name = j.get<std::string>();
                for (const auto& [preset, kind] : kProfilePresets) {
                    if (preset == name) {
                        d.profile = ProfileDesc{kind, {}};
                        return;
                    }
                }
                std::vector<std::string> names;
                for (const auto& entry : kProfilePresets) names.push_back(entry.first);
                c.fail(p, unknownValue(name, names, expected));
            }
            if (!j.is_object())
                c.fail(p, fmt::format("expected {}, got {}", expected, describeJson(j)));
            ProfileDesc custom;
            readObject(c, j, p, profileObjectSchema(), custom);
            d.profile = std::move(custom);
        };
        profile.write = [](const MaterialDesc& d, const WriteOptions& w) -> std::optional<json> {
            if (d.profile.kind == ProfileKind::Custom)
                return writeObject(profileObjectSchema(), d.profile, w);
            return enumName(kProfilePresets, d.profile.kind);
        };
        profile.describeChildren = [](const MaterialDesc&, const std::string& p,
                                      std::vector<SceneKeyDoc>& out) {
            describeSchema(profileObjectSchema(), ProfileDesc{ProfileKind::Custom, {}}, p, out);
        };
        // Any change of the written profile reruns the UV work; one of its Gaussian terms
        // (a preset and the same terms written out are one profile) changes the layout too.
        profile.invalidates = Invalidates::Layout;
        profile.changes = [](const MaterialDesc& a, const MaterialDesc& b, Invalidates tag) {
            Invalidates out = Invalidates::None;
            if (a.profile.kind != b.profile.kind ||
                (a.profile.kind == ProfileKind::Custom &&
                 any(changesOf(profileObjectSchema(), a.profile, b.profile))))
                out |= Invalidates::UvWork;
            const physics::GaussianSum ga = a.profile.gaussians(), gb = b.profile.gaussians();
            bool same = ga.terms.size() == gb.terms.size();
            for (size_t i = 0; same && i < ga.terms.size(); ++i)
                same = ga.terms[i].varianceMm2 == gb.terms[i].varianceMm2 &&
                       ga.terms[i].weightsRgb == gb.terms[i].weightsRgb;
            if (!same) out |= tag;
            return out;
        };
        m.fields.push_back(std::move(profile));
        m.fields.push_back(
            number("transmission", &MaterialDesc::transmission, atLeast(0), "—", "technique §6",
                   "Scales the light transmitted through thin parts (ears, nostrils); 1 is the "
                   "profile's physical amount, 0 none for this material."));
        m.fields.push_back(object("specular", &MaterialDesc::specular, &specularSchema,
                                  "technique §5", "Surface reflection, never blurred."));
        m.fields.push_back(object("rim", &MaterialDesc::rim, &rimSchema, "technique §7",
                                  "Optional rim light, off by default."));
        m.fields.push_back(
            object("detail", &MaterialDesc::detail, &detailSchema, "technique §7",
                   "Tileable detail bumps (summed heights, one normal), off by default."));
        m.fields.push_back(mediumField());
        return m;
    }();
    return s;
}

}  // namespace dermis::scene_detail
