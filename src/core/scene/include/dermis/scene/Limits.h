#pragma once
// The pipeline's limits as C++ constants, from the one definition that the shaders
// include too (shaders/common/limits.h). The key table validates scene files against
// these, so a count a scene key accepts is a count the shaders handle.
#include "dermis/shaders/limits.h"

namespace dermis {

inline constexpr int kMaxTextureSizeTexels =
    DERMIS_MAX_TEXTURE_SIZE;  // width, height, irradiance/shadow size
inline constexpr int kMaxSceneLights = DERMIS_MAX_LIGHTS;
inline constexpr int kMaxSpecularLobes = DERMIS_MAX_SPECULAR_LOBES;
inline constexpr int kMaxProfileGaussians = DERMIS_MAX_PROFILE_GAUSSIANS;
inline constexpr int kMaxIrradianceLevels = DERMIS_MAX_LEVELS;
inline constexpr int kMaxDetailTiles = DERMIS_MAX_DETAIL_TILES;
inline constexpr double kThicknessPerMm = DERMIS_THICKNESS_PER_MM;  // technique §6.3 encoding

}  // namespace dermis
