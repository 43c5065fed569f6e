#pragma once
// The participating medium of `dermis reference --mode volume`: what radiative transfer
// needs, per colour channel (docs/reference.md). Lengths mm, coefficients mm⁻¹.
#include <glm/vec3.hpp>
#include <string>
#include <string_view>

#include "dermis/scene/SceneDesc.h"

namespace dermis::reference {

// One colour channel of a medium, as a walk reads it.
struct ChannelMedium {
    double sigmaTPerMm = 1.0;  // extinction σt = σa + σs, > 0
    double albedo = 0.0;       // single-scattering albedo σs/σt, [0, 1]
    double g = 0.0;            // Henyey–Greenstein mean cosine, (−1, 1)
    double ior = 1.0;          // inside over outside, ≥ 1 (1 = index matched)
};

struct VolumeMedium {
    glm::dvec3 sigmaAPerMm{0.0};  // absorption σa, ≥ 0
    glm::dvec3 sigmaSPerMm{0.0};  // scattering σs (not reduced), ≥ 0; σa + σs > 0
    double g = 0.0;               // Henyey–Greenstein mean cosine, (−1, 1)
    double ior = 1.4;             // the boundary's index (inside over outside), [1, 3]

    ChannelMedium channel(int c) const;
    // Throws dermis::Error naming `what` and the offending value.
    void validate(const std::string& what) const;
};

// A measured medium that `dermis fit --preset` knows (Jensen et al. 2001's table and its
// variants): σs = σs′ with g = 0, which keeps the transport's similarity parameters
// (σa, σs′), and the preset's η. Throws dermis::Error naming the list for an unknown name
// or for a preset that is layered (skin3 has no single medium).
VolumeMedium mediumFromPreset(std::string_view name);

// A scene's materials.NAME.medium as a walk reads it (its preset looked up), validated;
// throws dermis::Error naming `what`.
VolumeMedium volumeMedium(const MediumDesc& desc, const std::string& what);

// The share of diffuse light inside the medium that crosses its boundary outward:
// c = 2 ∫₀¹ (1 − F(μ)) μ dμ, F the Fresnel reflectance from inside (1 past the critical
// angle). The normalisation of the diffuse coupling cos θ (1 − F(cos θ)) / (c π)
// (docs/reference.md, "Volume mode"); 1 for ior 1, 0.471 for 1.4.
double diffuseTransmittanceFromInside(double ior);

}  // namespace dermis::reference
