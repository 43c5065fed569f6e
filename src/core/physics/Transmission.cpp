#include "dermis/physics/Transmission.h"

#include <cmath>

namespace dermis::physics {

double transmittedFactor(double thicknessMm, double varianceMm2) {
    return std::exp(-thicknessMm * thicknessMm / (2.0 * varianceMm2));
}

bool carriesTransmission(double varianceMm2) {
    return varianceMm2 > 0.0 &&
           transmittedFactor(kTransmissionReferenceMm, varianceMm2) >= kTransmissionMinFactor;
}

std::vector<int> transmittingTerms(const GaussianSum& profile) {
    std::vector<int> terms;
    for (size_t i = 0; i < profile.terms.size(); ++i)
        if (carriesTransmission(profile.terms[i].varianceMm2)) terms.push_back(static_cast<int>(i));
    return terms;
}

}  // namespace dermis::physics
