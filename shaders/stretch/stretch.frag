// Stretch map (technique §3.3): S = 1/|∂P_world/∂x_tex| along U and V. The UV-space render
// has one fragment per texel, so dFdx/dFdy of the world position are the world distance
// between neighbouring texels; dividing by units_mm gives texels per millimetre. The
// coverage target marks texels inside the UV charts (for seam handling, technique §3.5).
in vec3 vPosWorld;
in vec3 vNormalWorld;
in vec4 vTangentWorld;
in vec2 vUv;
uniform float uUnitsMm;   // millimetres per scene unit
layout(location = 0) out vec2 outStretchTexelsPerMm;
layout(location = 1) out float outCoverage;
void main() {
    float duMm = length(dFdx(vPosWorld)) * uUnitsMm;
    float dvMm = length(dFdy(vPosWorld)) * uUnitsMm;
    outStretchTexelsPerMm = vec2(duMm > 0.0 ? 1.0 / duMm : 0.0, dvMm > 0.0 ? 1.0 / dvMm : 0.0);
    outCoverage = 1.0;
}
