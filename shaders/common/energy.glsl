// Energy conservation (technique §4.4): light entering the skin is scaled by
// ρdt = max(1 − ρs·T(N·L, m), 0) and light leaving by the same table at N·V. T is the
// hemispherical integral of the KSK specular with ρs = 1 (π × the directional albedo,
// matching our π-scaled BRDF), tabulated on the CPU (physics/Luts) over x = cosθ, y = m.
#include "common/limits.h"
layout(binding = DERMIS_UNIT_RHO_DT) uniform sampler2D uRhoDtTable;
uniform int uEnergyConservation;

float specularAlbedoT(float cosTheta, float roughnessScale) {
    float t = 0.0;
    for (int j = 0; j < uLobeCount; ++j) {
        float m = min(uLobes[j].y * roughnessScale, 1.0);
        t += uLobes[j].x * texture(uRhoDtTable, vec2(clamp(cosTheta, 0.0, 1.0), m)).r;
    }
    return t;
}

float rhoDt(float cosTheta, float rhoS, float roughnessScale) {
    if (uEnergyConservation == 0 || uSpecModel != SPEC_KSK) return 1.0;
    return max(1.0 - rhoS * specularAlbedoT(cosTheta, roughnessScale), 0.0);
}
