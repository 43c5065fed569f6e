#pragma once
// Input checks shared by the profile models (bad input is a dermis::Error whose
// one-line message names the object, the parameter and the value).
#include <cmath>
#include <string>

#include "dermis/base/Error.h"

namespace dermis::physics::detail {

inline const char* channelName(int c) {
    static const char* const kNames[3] = {"red", "green", "blue"};
    return c >= 0 && c < 3 ? kNames[c] : "?";
}

// Throws unless value is finite and > 0. `param` names the parameter and its unit.
inline void requirePositive(const std::string& what, const std::string& param, double value) {
    if (!std::isfinite(value) || value <= 0.0)
        throw Error("{}: {} must be a finite number > 0, got {}", what, param, value);
}

// Largest index accepted: the F_dr polynomial fit (technique §2.2) is made for ordinary
// dielectrics and turns unphysical (F_dr → 1, A → ∞) near η ≈ 3.9.
constexpr double kMaxEta = 3.0;

// Throws unless value is finite and in (1, kMaxEta] (an index of refraction relative to
// the outside, air).
inline void requireEtaAboveOne(const std::string& what, const std::string& param, double value) {
    if (!std::isfinite(value) || value <= 1.0 || value > kMaxEta)
        throw Error(
            "{}: {} must be a finite number > 1 and <= {} (index of refraction "
            "relative to air), got {}",
            what, param, kMaxEta, value);
}

}  // namespace dermis::physics::detail
