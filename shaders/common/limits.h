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
// Deforming meshes (core/scene/Rig.h): joints in one mesh's palette (skin joints + rigid
// nodes) and morph targets over all its primitives, as the GPU deformation takes them.
#define DERMIS_MAX_JOINTS 256
#define DERMIS_MAX_MORPH_TARGETS 32
#define DERMIS_DEFORM_GROUP 64           // compute work group of the deformation pre-pass

// ---- encodings -------------------------------------------------------------------
// Thickness t [mm] through the object toward a light, stored in the irradiance alpha as
// exp(−k·t) and blurred with the irradiance (technique §6.3; the chapter's exp(−20·t) in
// its model units is k = 0.2 per mm at its 100 mm per unit). In fp16 the encoding's
// relative step is ≤ 2⁻¹⁰, a thickness step of 2⁻¹⁰/k: k = 0.5 per mm resolves 0.002 mm,
// which the narrowest transmitting term needs through 3 mm (its factor changes by 5.3 % per
// 0.01 mm there), and still covers 0–33 mm (fp16's subnormals end at exp(−16.6)), beyond
// which no skin term transmits 1e−10 of its light.
#define DERMIS_THICKNESS_PER_MM 0.5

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
// Transmission (technique §6): every irradiance level as one array and the chart coverage
// (composite); the stretch that UV distances are measured with (irradiance: level 0,
// composite: the widest level) and the translucent shadow maps (both).
#define DERMIS_UNIT_IRRADIANCE_LEVELS 10
#define DERMIS_UNIT_TSM_STRETCH 12
#define DERMIS_UNIT_TSM 13
#define DERMIS_UNIT_COVERAGE 14
#define DERMIS_UNIT_TSM_EXITS 15
// Composite with render.method "pre-integrated" (no UV-space targets, no transmission, so
// at most 12 of a fragment stage's 16 guaranteed units): the ring-integral LUT over
// (N·L, curvature) and the penumbra LUT over (shadow, width) of the object's profile.
#define DERMIS_UNIT_PRE_INTEGRATED 16
#define DERMIS_UNIT_PENUMBRA 17
// ... and the normal map again, through an isotropic trilinear sampler, for the per-term
// blurred normals (explicit mip levels; no anisotropic probes).
#define DERMIS_UNIT_NORMAL_BLURRED 18
// Full-screen UV-space and output passes (blur, dilation, texture view, output).
#define DERMIS_UNIT_SOURCE 0
#define DERMIS_UNIT_STRETCH 1
#define DERMIS_UNIT_BLUR_COVERAGE 2
#define DERMIS_UNIT_DILATE_NEAREST 1

#endif  // DERMIS_LIMITS_H
