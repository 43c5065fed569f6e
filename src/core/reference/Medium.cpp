#include "dermis/reference/Medium.h"

#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/physics/MaterialPresets.h"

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

}  // namespace dermis::reference
