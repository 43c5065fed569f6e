#pragma once
// Named scattering materials for `dermis fit --preset` (docs/profiles.md lists them with
// their sources):
//  - the measured materials of Jensen, Marschner, Levoy & Hanrahan, "A Practical Model
//    for Subsurface Light Transport", SIGGRAPH 2001 (its table of σs′ and σa in mm⁻¹ for
//    R, G, B; η = 1.3 as used there), as dipoles;
//  - "marble-notebook": the GPU Gems 3 notebook's worked example (technique §2.6, η = 1.5);
//  - "skin3": a three-layer skin (epidermis, upper dermis, bloody dermis after the
//    structure Donner & Jensen 2005 and the talk describe), with coefficients from the
//    spectral skin model of Donner & Jensen 2006 evaluated at 650/550/450 nm.
#include <string>
#include <string_view>
#include <vector>

#include "dermis/physics/Dipole.h"
#include "dermis/physics/Layered.h"

namespace dermis::physics {

enum class ProfileModel { Dipole, Multipole, Layers };

struct MaterialPreset {
    std::string name;         // lower case, e.g. "skin1"
    std::string description;  // one line
    std::string source;       // where the numbers come from
    ProfileModel model = ProfileModel::Dipole;
    ScatteringMedium medium;             // Dipole and Multipole
    double thicknessMm = kSemiInfinite;  // Multipole
    std::vector<Layer> layers;           // Layers
};

// Every preset, in a fixed order.
const std::vector<MaterialPreset>& materialPresets();
// The preset called `name` (case-insensitive), or nullptr.
const MaterialPreset* findMaterialPreset(std::string_view name);
// "apple, chicken1, …" for help texts and error messages.
std::string materialPresetNames();

// Chromophore description of a three-layer skin (the "skin3" preset's defaults).
struct SkinChromophores {
    double melaninFraction = 0.02;  // C_m, volume fraction of melanosomes in the epidermis, [0, 1]
    double eumelaninRatio = 0.7;    // β_m, eumelanin share of the melanin, [0, 1]
    double upperDermisBloodFraction = 0.002;  // C_h of the upper dermis, [0, 1]
    double deepDermisBloodFraction = 0.02;    // C_h of the bloody dermis, [0, 1]
    double epidermisMm = 0.25;   // thickness (the talk, DJ05), > 1/σt′ (≈ 0.19 mm red)
    double upperDermisMm = 1.0;  // thickness, > 1/σt′ (≈ 0.41 mm red)
    double eta = 1.4;            // every layer (IOR 1.4 as in the talk), so inner faces match
};

// Layers epidermis / upper dermis / semi-infinite bloody dermis with σa and σs′ (mm⁻¹) at
// λ = 650, 550, 450 nm for R, G, B, after Donner & Jensen 2006 ("A Spectral BSSRDF for
// Shading Human Skin", EGSR 2006):
//   σs′_epi(λ) = 14.74 λ^−0.22 + 2.2·10¹¹ λ^−4,   σs′_derm = σs′_epi / 2,
//   σa_base(λ) = 0.0244 + 8.53 e^(−(λ−154)/66.2),
//   σa_epi = C_m (β_m 6.6·10¹⁰ λ^−3.33 + (1−β_m) 2.9·10¹⁴ λ^−4.75) + (1 − C_m) σa_base,
//   σa_derm = C_h (0.75 σa_HbO2 + 0.25 σa_Hb) + (1 − C_h) σa_base,
// with whole blood's σa_HbO2, σa_Hb (150 g/L, from Prahl's haemoglobin extinction table).
// Throws dermis::Error for fractions outside [0, 1] (the thicknesses and η are checked by
// LayeredProfile).
std::vector<Layer> threeLayerSkin(const SkinChromophores& skin = {});

}  // namespace dermis::physics
