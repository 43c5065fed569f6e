// One direction of one blur step (technique §2.8, §3.1–3.2): 7 taps spaced by
// Δσ [mm] · S [texels/mm] / size, where S is the stretch at this texel along the blur
// direction. Taps are bilinear (fractional positions). With BLUR_MASK, taps that land
// outside the UV charts are rejected and the remaining weights renormalised (technique §3.5):
// a normalised convolution Σ w·src / Σ w·mask, exact because texels outside the charts
// hold 0 in every masked level (this pass writes 0 there).
// Specialised at compile time (BlurChainPass builds every combination), so a variant runs
// no branch and no fetch it does not need (on llvmpipe a uniform-selected path still costs
// both sides):
//   BLUR_MASK         0/1  seams = "mask": reject and renormalise
//   BLUR_STRETCH_MAP  0/1  spacing from the stretch map at this texel, else uUniformStretch
//   BLUR_ACCUMULATE   0/1  also add weight ⊙ result to the diffusion, the second draw
//                          buffer (blended additively: irradiance k + diffusion)
in vec2 vUv;
#include "common/limits.h"
layout(binding = DERMIS_UNIT_SOURCE) uniform sampler2D uSource;
#if BLUR_STRETCH_MAP
layout(binding = DERMIS_UNIT_STRETCH) uniform sampler2D uStretch;  // RG = texels per mm along U, V
#else
uniform vec2 uUniformStretch;  // texels per mm along U, V
#endif
#if BLUR_MASK
layout(binding = DERMIS_UNIT_BLUR_COVERAGE) uniform sampler2D uCoverage;  // 1 inside the charts
#else
uniform float uInverseWeightSum;  // 1 / Σ w_j: the unmasked normalisation
#endif
uniform vec2 uDirection;      // (1,0) for the U pass, (0,1) for the V pass
uniform float uDeltaSigmaMm;  // incremental standard deviation of this step
uniform float uSpacingScale;  // 1/sqrt(kernel variance in spacing²), technique §3.1
uniform float uWeights[DERMIS_BLUR_TAPS];
layout(location = 0) out vec4 outColor;
#if BLUR_ACCUMULATE
uniform vec3 uAccumulateWeight;
layout(location = 1) out vec4 outDiffusion;
#endif
void main() {
    vec2 texel = 1.0 / vec2(textureSize(uSource, 0));
#if BLUR_STRETCH_MAP
    float texelsPerMm = dot(texture(uStretch, vUv).rg, uDirection);
#else
    float texelsPerMm = dot(uUniformStretch, uDirection);
#endif
    vec2 stepUv = uDirection * texel * (uDeltaSigmaMm * texelsPerMm * uSpacingScale);
    vec4 sum = vec4(0.0);
#if BLUR_MASK
    float weightSum = 0.0;
    for (int j = 0; j < DERMIS_BLUR_TAPS; ++j) {
        vec2 uv = vUv + float(j - DERMIS_BLUR_TAPS / 2) * stepUv;
        sum += uWeights[j] * texture(uSource, uv);
        weightSum += uWeights[j] * texture(uCoverage, uv).r;
    }
    bool inside = texture(uCoverage, vUv).r >= 0.5;
    outColor = !inside ? vec4(0.0) : weightSum > 1e-6 ? sum / weightSum : texture(uSource, vUv);
#else
    for (int j = 0; j < DERMIS_BLUR_TAPS; ++j)
        sum += uWeights[j] * texture(uSource, vUv + float(j - DERMIS_BLUR_TAPS / 2) * stepUv);
    outColor = sum * uInverseWeightSum;
#endif
#if BLUR_ACCUMULATE
    outDiffusion = vec4(uAccumulateWeight * outColor.rgb, 0.0);
#endif
}
