// One direction of one blur step (technique §2.8, §3.1–3.2): 7 taps spaced by
// Δσ [mm] · S [texels/mm] / size, where S is the stretch at this texel along the blur
// direction. Taps are bilinear (fractional positions). With uUseMask, taps that land
// outside the UV charts are rejected and the remaining weights renormalised (technique §3.5):
// a normalised convolution Σ w·src / Σ w·mask, exact because texels outside the charts
// hold 0 in every masked level (this pass writes 0 there).
in vec2 vUv;
#include "common/limits.h"
layout(binding = DERMIS_UNIT_SOURCE) uniform sampler2D uSource;
layout(binding = DERMIS_UNIT_STRETCH) uniform sampler2D uStretch;     // RG = texels per mm along U, V
layout(binding = DERMIS_UNIT_BLUR_COVERAGE) uniform sampler2D uCoverage;    // 1 inside the charts
uniform vec2 uDirection;            // (1,0) for the U pass, (0,1) for the V pass
uniform float uDeltaSigmaMm;        // incremental standard deviation of this step
uniform float uSpacingScale;        // 1/sqrt(kernel variance in spacing²), technique §3.1
uniform vec2 uUniformStretch;       // used instead of the map when uUseStretchMap == 0
uniform int uUseStretchMap;
uniform int uUseMask;
uniform float uWeights[DERMIS_BLUR_TAPS];
// The last pass of a level also adds weight ⊙ level to the diffusion target, drawn as a
// second buffer with additive blending (RenderTargets: irradiance k + diffusion); other
// framebuffers have no second buffer and the output is dropped.
uniform vec3 uAccumulateWeight;
layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outDiffusion;
void main() {
    vec2 texel = 1.0 / vec2(textureSize(uSource, 0));
    vec2 s = uUseStretchMap != 0 ? texture(uStretch, vUv).rg : uUniformStretch;
    float texelsPerMm = dot(s, uDirection);
    vec2 stepUv = uDirection * texel * (uDeltaSigmaMm * texelsPerMm * uSpacingScale);
    if (uUseMask != 0 && texture(uCoverage, vUv).r < 0.5) {
        outColor = vec4(0.0);
        outDiffusion = vec4(0.0);
        return;
    }
    vec4 sum = vec4(0.0);
    float weightSum = 0.0;
    for (int j = 0; j < DERMIS_BLUR_TAPS; ++j) {
        vec2 uv = vUv + float(j - DERMIS_BLUR_TAPS / 2) * stepUv;
        float w = uWeights[j];
        sum += w * texture(uSource, uv);
        weightSum += w * (uUseMask != 0 ? texture(uCoverage, uv).r : 1.0);
    }
    outColor = weightSum > 1e-6 ? sum / weightSum : texture(uSource, vUv);
    outDiffusion = vec4(uAccumulateWeight * outColor.rgb, 0.0);
}
