#pragma once
// The sRGB transfer curves, and the 8-bit codes an SRGB8 texture or a PNG stores.
#include <cstdint>

namespace dermis::physics {

// The exact IEC 61966-2-1 sRGB curves on [0, 1] (values outside follow the same
// formulas: the linear segment below the knee, the power segment above it).
// srgbToLinear: c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4
// linearToSrgb: l <= 0.0031308 ? 12.92 l : 1.055 l^(1/2.4) - 0.055
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

// Linear [0, 1] → sRGB 8-bit code, rounded to nearest; clamps outside [0, 1], NaN → 0.
uint8_t encodeSrgb8(float linear);
// sRGB 8-bit code → linear value (exact curve; what an SRGB8 texture fetch returns).
float decodeSrgb8(uint8_t encoded);

}  // namespace dermis::physics
