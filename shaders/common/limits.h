// Limits and binding points of the pipeline: the one definition, included by the C++
// (core/render/Limits.h, core/scene/SceneLoader.h) and by the GLSL (#include
// "common/limits.h"), so the scene keys, the uploads and the shaders cannot disagree.
// Only preprocessor lines and // comments: it must parse as both languages.
#ifndef DERMIS_LIMITS_H
#define DERMIS_LIMITS_H

// ---- counts the scene keys accept -------------------------------------------------
#define DERMIS_MAX_LIGHTS 8              // lights[]
#define DERMIS_MAX_SPECULAR_LOBES 8      // materials.*.specular.lobes[]
#define DERMIS_MAX_PROFILE_GAUSSIANS 16  // materials.*.profile.gaussians[]
// Irradiance levels: level 0 (unblurred) + one per Gaussian at most.
#define DERMIS_MAX_LEVELS (DERMIS_MAX_PROFILE_GAUSSIANS + 1)
#define DERMIS_MAX_DETAIL_TILES 4        // materials.*.detail.tiles[]
#define DERMIS_MAX_TEXTURE_SIZE 16384    // render.width/height/irradiance_size/shadow_size
#define DERMIS_BLUR_TAPS 7               // the separable kernel (technique §3.1)

// ---- texture units -----------------------------------------------------------------
// Material maps and tables, bound by the lit passes (irradiance, composite).
#define DERMIS_UNIT_ALBEDO 0
#define DERMIS_UNIT_NORMAL 1
#define DERMIS_UNIT_SPECULAR 2
#define DERMIS_UNIT_AO 3
#define DERMIS_UNIT_BECKMANN_LUT 4
#define DERMIS_UNIT_RHO_DT 5
#define DERMIS_UNIT_SHADOW_MAPS 6
#define DERMIS_UNIT_ROUGHNESS 7
#define DERMIS_UNIT_DETAIL_TILES 8
// Composite: the combined diffusion Σ w·level (alpha: chart coverage) and the nearest-covered map.
#define DERMIS_UNIT_DIFFUSION 9
#define DERMIS_UNIT_NEAREST_COVERED 11
// Full-screen UV-space and output passes (blur, dilation, texture view, output).
#define DERMIS_UNIT_SOURCE 0
#define DERMIS_UNIT_STRETCH 1
#define DERMIS_UNIT_BLUR_COVERAGE 2
#define DERMIS_UNIT_DILATE_NEAREST 1

#endif  // DERMIS_LIMITS_H
