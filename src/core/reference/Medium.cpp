#include "dermis/reference/Medium.h"

#include <algorithm>
#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/physics/MaterialPresets.h"
#include "dermis/reference/RandomWalk.h"

namespace dermis::reference {

ChannelMedium VolumeMedium::channel(int c) const {
    const double sigmaT = sigmaAPerMm[c] + sigmaSPerMm[c];
    return {sigmaT, sigmaT > 0.0 ? sigmaSPerMm[c] / sigmaT : 0.0, g, ior};
}

void VolumeMedium::validate(const std::string& what) const {
    static constexpr const char* kChannel[3] = {"red", "green", "blue"};
    for (int c = 0; c < 3; ++c) {
        if (!std::isfinite(sigmaAPerMm[c]) || sigmaAPerMm[c] < 0.0)
            throw Error("{}: sigma_a_per_mm ({}) is {}; it must be finite and >= 0", what,
                        kChannel[c], sigmaAPerMm[c]);
        if (!std::isfinite(sigmaSPerMm[c]) || sigmaSPerMm[c] < 0.0)
            throw Error("{}: sigma_s_per_mm ({}) is {}; it must be finite and >= 0", what,
                        kChannel[c], sigmaSPerMm[c]);
        if (sigmaAPerMm[c] + sigmaSPerMm[c] <= 0.0)
            throw Error("{}: sigma_a + sigma_s ({}) is 0; a medium must attenuate", what,
                        kChannel[c]);
    }
    if (!std::isfinite(g) || g <= -1.0 || g >= 1.0)
        throw Error("{}: g is {}; it must lie in (-1, 1)", what, g);
    if (!std::isfinite(ior) || ior < 1.0 || ior > 3.0)
        throw Error("{}: ior is {}; it must lie in [1, 3]", what, ior);
}

VolumeMedium mediumFromPreset(std::string_view name) {
    const physics::MaterialPreset* p = physics::findMaterialPreset(name);
    if (!p)
        throw Error("medium preset '{}' is unknown; known: {}", name,
                    physics::materialPresetNames());
    if (p->model == physics::ProfileModel::Layers)
        throw Error("medium preset '{}' is layered; a volume walk needs one medium ({})", name,
                    "use sigma_a_per_mm / sigma_s_per_mm, or a single-medium preset");
    VolumeMedium m;
    m.sigmaAPerMm = p->medium.sigmaAPerMm;
    m.sigmaSPerMm = p->medium.sigmaSPrimePerMm;
    m.g = 0.0;
    m.ior = p->medium.eta;
    return m;
}

VolumeMedium volumeMedium(const MediumDesc& desc, const std::string& what) {
    VolumeMedium m;
    if (!desc.preset.empty()) {
        m = mediumFromPreset(desc.preset);
    } else {
        m.sigmaAPerMm = glm::dvec3(desc.sigmaAPerMm);
        m.sigmaSPerMm = glm::dvec3(desc.sigmaSPerMm);
        m.g = desc.g;
        m.ior = desc.ior;
    }
    m.validate(what);
    return m;
}

double diffuseTransmittanceFromInside(double ior) {
    if (ior == 1.0) return 1.0;
    // Below the critical cosine μc nothing crosses (F = 1); above it the integrand is
    // smooth, and a midpoint rule of 4096 nodes gives 6 digits.
    const double muCritical = std::sqrt(std::max(0.0, 1.0 - 1.0 / (ior * ior)));
    constexpr int kNodes = 4096;
    double sum = 0.0;
    for (int i = 0; i < kNodes; ++i) {
        const double mu = muCritical + (1.0 - muCritical) * (i + 0.5) / kNodes;
        sum += (1.0 - fresnelDielectric(mu, 1.0 / ior)) * mu;
    }
    return 2.0 * sum * (1.0 - muCritical) / kNodes;
}

}  // namespace dermis::reference
