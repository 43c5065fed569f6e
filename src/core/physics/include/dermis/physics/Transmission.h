#pragma once
// Light through thin parts (technique §6): which profile terms carry it, and the factor a
// term keeps after d millimetres of tissue.
//
// A light-facing point A and the shaded point C on the far side of a slab of thickness d:
// a sample at surface distance r from A lies √(r² + d²) from C's projection B, and each
// Gaussian factorises, G(v, √(r² + d²)) = exp(−d²/(2v))·G(v, r) (the /2v form; the printed
// e^(−d²/v) is a transcription error). So level i, already convolved on the lit side,
// fetched at uv_A and weighted by w_i·exp(−d²/(2v_i)), is the light transmitted by term i.
#include <vector>

#include "dermis/physics/GaussianSum.h"

namespace dermis::physics {

// exp(−d²/(2v)): the share of term v's light that reaches through d mm (d ≥ 0, v > 0).
double transmittedFactor(double thicknessMm, double varianceMm2);

// The rule for "which terms carry transmission", for any profile: a term does if it
// keeps at least kTransmissionMinFactor of its light through kTransmissionReferenceMm of
// tissue, the thinnest skin that transmits visibly (an ear's rim, a nostril's wall).
// Narrower terms vanish through millimetres and would only cost fetches. The threshold is
// v ≥ 1/(2·ln 10) = 0.217 mm² (σ ≥ 0.466 mm); for the GPU Gems 3 table it selects the
// three widest terms (v = 0.567, 1.99, 7.41 mm²), exactly the chapter's choice.
inline constexpr double kTransmissionReferenceMm = 1.0;
inline constexpr double kTransmissionMinFactor = 0.1;
bool carriesTransmission(double varianceMm2);

// Indices into profile.terms of the terms that carry transmission, narrowest first.
std::vector<int> transmittingTerms(const GaussianSum& profile);

}  // namespace dermis::physics
