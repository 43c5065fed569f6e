#include "dermis/physics/MaterialPresets.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "dermis/base/Error.h"

namespace dermis::physics {

namespace {

// Representative wavelengths (nm) of the R, G, B channels for the spectral skin model.
constexpr double kWavelengthsNm[3] = {650.0, 550.0, 450.0};
// Whole blood (150 g/L haemoglobin, 64 500 g/mol) absorption, mm⁻¹, at those
// wavelengths: 2.303 · ε · 150/64500 / 10 with Prahl's molar extinction ε (cm⁻¹/M):
// HbO2 368, 43016, 62816 and Hb 3750.12, 53412, 103292 at 650, 550, 450 nm.
constexpr double kOxyBloodPerMm[3] = {0.1971, 23.04, 33.64};
constexpr double kDeoxyBloodPerMm[3] = {2.008, 28.61, 55.32};

double epidermisScatteringPerMm(double nm) {  // DJ06 (after Jacques), σs′ mm⁻¹
    return 14.74 * std::pow(nm, -0.22) + 2.2e11 * std::pow(nm, -4.0);
}
double baselineAbsorptionPerMm(double nm) {
    return 0.0244 + 8.53 * std::exp(-(nm - 154.0) / 66.2);
}

MaterialPreset jensen(const char* name, const char* description, glm::dvec3 sigmaSPrime,
                      glm::dvec3 sigmaA) {
    MaterialPreset p;
    p.name = name;
    p.description = description;
    p.source = "Jensen et al. 2001, measured (table of sigma_s', sigma_a); eta = 1.3";
    p.model = ProfileModel::Dipole;
    p.medium = ScatteringMedium{sigmaA, sigmaSPrime, 1.3};
    return p;
}

std::vector<MaterialPreset> makePresets() {
    std::vector<MaterialPreset> v;
    // Jensen et al. 2001, σs′ then σa, mm⁻¹, (R, G, B). The table's Spectralon row has
    // σa = 0, which the dipole cannot take (σtr = 0), so it is not offered.
    v.push_back(jensen("apple", "apple", {2.29, 2.39, 1.97}, {0.0030, 0.0034, 0.046}));
    v.push_back(jensen("chicken1", "chicken (sample 1)", {0.15, 0.21, 0.38}, {0.015, 0.077, 0.19}));
    v.push_back(jensen("chicken2", "chicken (sample 2)", {0.19, 0.25, 0.32}, {0.018, 0.088, 0.20}));
    v.push_back(jensen("cream", "cream", {7.38, 5.47, 3.15}, {0.0002, 0.0028, 0.0163}));
    v.push_back(jensen("ketchup", "ketchup", {0.18, 0.07, 0.03}, {0.061, 0.97, 1.45}));
    v.push_back(jensen("marble", "marble", {2.19, 2.62, 3.00}, {0.0021, 0.0041, 0.0071}));
    v.push_back(jensen("potato", "potato", {0.68, 0.70, 0.55}, {0.0024, 0.0090, 0.12}));
    v.push_back(jensen("skimmilk", "skim milk", {0.70, 1.22, 1.90}, {0.0014, 0.0025, 0.0142}));
    v.push_back(jensen("skin1", "skin (sample 1)", {0.74, 0.88, 1.01}, {0.032, 0.17, 0.48}));
    v.push_back(jensen("skin2", "skin (sample 2)", {1.09, 1.59, 1.79}, {0.013, 0.070, 0.145}));
    v.push_back(jensen("wholemilk", "whole milk", {2.55, 3.21, 3.77}, {0.0011, 0.0024, 0.014}));

    MaterialPreset notebook =
        jensen("marble-notebook", "marble with eta = 1.5, the GPU Gems 3 notebook's example",
               {2.19, 2.62, 3.00}, {0.0021, 0.0041, 0.0071});
    notebook.medium.eta = 1.5;
    notebook.source =
        "Jensen et al. 2001 marble; eta = 1.5 as in FittingGaussiansToDipoles.nb "
        "(technique §2.6)";
    v.push_back(notebook);

    MaterialPreset skin;
    skin.name = "skin3";
    skin.description =
        "three-layer skin: 0.25 mm epidermis, 1 mm upper dermis, semi-infinite bloody dermis";
    skin.source =
        "structure after Donner & Jensen 2005 and the GDC 2007 talk; coefficients from "
        "the Donner & Jensen 2006 spectral skin model at 650/550/450 nm with chosen "
        "chromophore fractions (approximate, see docs/profiles.md)";
    skin.model = ProfileModel::Layers;
    skin.layers = threeLayerSkin();
    v.push_back(skin);
    return v;
}

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

}  // namespace

const std::vector<MaterialPreset>& materialPresets() {
    static const std::vector<MaterialPreset> presets = makePresets();
    return presets;
}

const MaterialPreset* findMaterialPreset(std::string_view name) {
    const std::string key = lower(name);
    for (const auto& p : materialPresets())
        if (p.name == key) return &p;
    return nullptr;
}

std::string materialPresetNames() {
    std::string out;
    for (const auto& p : materialPresets()) out += (out.empty() ? "" : ", ") + p.name;
    return out;
}

std::vector<Layer> threeLayerSkin(const SkinChromophores& skin) {
    auto fraction = [](const char* name, double v) {
        if (!std::isfinite(v) || v < 0.0 || v > 1.0)
            throw Error("skin: {} must be a fraction in [0, 1], got {}", name, v);
    };
    fraction("melanin fraction", skin.melaninFraction);
    fraction("eumelanin ratio", skin.eumelaninRatio);
    fraction("upper dermis blood fraction", skin.upperDermisBloodFraction);
    fraction("deep dermis blood fraction", skin.deepDermisBloodFraction);

    Layer epidermis, upper, deep;
    for (int c = 0; c < 3; ++c) {
        const double nm = kWavelengthsNm[c];
        const double base = baselineAbsorptionPerMm(nm);
        const double melanin = skin.eumelaninRatio * 6.6e10 * std::pow(nm, -3.33) +
                               (1.0 - skin.eumelaninRatio) * 2.9e14 * std::pow(nm, -4.75);
        const double blood = 0.75 * kOxyBloodPerMm[c] + 0.25 * kDeoxyBloodPerMm[c];
        epidermis.medium.sigmaAPerMm[c] =
            skin.melaninFraction * melanin + (1.0 - skin.melaninFraction) * base;
        epidermis.medium.sigmaSPrimePerMm[c] = epidermisScatteringPerMm(nm);
        upper.medium.sigmaAPerMm[c] =
            skin.upperDermisBloodFraction * blood + (1.0 - skin.upperDermisBloodFraction) * base;
        deep.medium.sigmaAPerMm[c] =
            skin.deepDermisBloodFraction * blood + (1.0 - skin.deepDermisBloodFraction) * base;
        upper.medium.sigmaSPrimePerMm[c] = deep.medium.sigmaSPrimePerMm[c] =
            0.5 * epidermisScatteringPerMm(nm);
    }
    epidermis.medium.eta = upper.medium.eta = deep.medium.eta = skin.eta;
    epidermis.thicknessMm = skin.epidermisMm;
    upper.thicknessMm = skin.upperDermisMm;
    deep.thicknessMm = kSemiInfinite;
    return {epidermis, upper, deep};
}

}  // namespace dermis::physics
