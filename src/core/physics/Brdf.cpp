#include "dermis/physics/Brdf.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "dermis/base/Error.h"

namespace dermis::physics {

namespace {

double pow5(double x) {
    const double x2 = x * x;
    return x2 * x2 * x;
}

// f_KSK with the Fresnel factor and roughness split out, so the multi-lobe sum can share
// H, N·H, F and h·h between lobes (technique §5.4: "reusing H, N·H and F").
struct HalfVector {
    bool valid = false;  // false: N·L ≤ 0, N·V ≤ 0 or L = −V
    double cosNH = 0.0;
    double fresnel = 0.0;
    double hDotH = 0.0;  // |L + V|², unnormalised (technique §5.1)
};

HalfVector halfVector(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L, double f0) {
    HalfVector out;
    // N·V ≤ 0: the eye is below the surface the normal describes. An interpolated or
    // bumped shading normal turns away from the eye at silhouettes, where L ≈ −V for a
    // light behind the object would make h·h → 0 and f unbounded (fireflies).
    if (glm::dot(N, L) <= 0.0 || glm::dot(N, V) <= 0.0) return out;
    const glm::dvec3 h = L + V;
    out.hDotH = glm::dot(h, h);
    // L = −V: no half vector; the limit of P_H·F/(h·h) is not finite, but this direction
    // is below the surface for any V above it, so it only arises for V below it.
    if (out.hDotH <= 1e-12) return out;
    const glm::dvec3 H = h / std::sqrt(out.hDotH);
    out.cosNH = glm::dot(N, H);
    out.fresnel = fresnelSchlick(glm::dot(V, H), f0);
    out.valid = true;
    return out;
}

}  // namespace

double beckmannPH(double cosNH, double roughnessM) {
    DERMIS_ASSERT(roughnessM > 0.0);
    if (cosNH <= 0.0) return 0.0;
    const double c = std::min(cosNH, 1.0);
    const double c2 = c * c;
    const double m2 = roughnessM * roughnessM;
    const double tan2 = (1.0 - c2) / c2;  // tan²α without a tan() near α = 90° (technique §5.1)
    return std::exp(-tan2 / m2) / (m2 * c2 * c2);
}

double fresnelSchlick(double cosVH, double f0) {
    const double e = pow5(1.0 - std::clamp(cosVH, 0.0, 1.0));
    return f0 + (1.0 - f0) * e;  // = e + f0 (1 − e), the form in technique §5.1
}

double f0FromIor(double ior) {
    const double r = (ior - 1.0) / (ior + 1.0);
    return r * r;
}

double kskSpecular(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L, double roughnessM,
                   double f0) {
    const HalfVector hv = halfVector(N, V, L, f0);
    if (!hv.valid) return 0.0;
    return std::max(beckmannPH(hv.cosNH, roughnessM) * hv.fresnel / hv.hDotH, 0.0);
}

double kskSpecularLobes(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L,
                        std::span<const Lobe> lobes, double f0) {
    const HalfVector hv = halfVector(N, V, L, f0);
    if (!hv.valid) return 0.0;
    double ph = 0.0;
    for (const Lobe& lobe : lobes) ph += lobe.weight * beckmannPH(hv.cosNH, lobe.roughnessM);
    return std::max(ph * hv.fresnel / hv.hDotH, 0.0);
}

double blinnPhongSpecular(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L,
                          double exponent) {
    if (glm::dot(N, L) <= 0.0 || glm::dot(N, V) <= 0.0) return 0.0;
    const glm::dvec3 h = L + V;
    const double hLength = glm::length(h);
    if (hLength <= 1e-6) return 0.0;
    const double cosNH = std::max(glm::dot(N, h) / hLength, 0.0);
    return (exponent + 2.0) / 8.0 * std::pow(cosNH, exponent);  // normalisation: see Brdf.h
}

double phongSpecular(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L,
                     double exponent) {
    const double cosNL = glm::dot(N, L);
    if (cosNL <= 0.0 || glm::dot(N, V) <= 0.0) return 0.0;
    const glm::dvec3 R = 2.0 * cosNL * N - L;  // mirror direction of L about N
    const double cosRV = std::max(glm::dot(R, V), 0.0);
    return (exponent + 2.0) / 2.0 * std::pow(cosRV, exponent);  // normalisation: see Brdf.h
}

double blinnPhongExponentForRoughness(double roughnessM) {
    DERMIS_ASSERT(roughnessM > 0.0);
    return 2.0 / (roughnessM * roughnessM) - 2.0;
}

double phongExponentForBlinnPhong(double blinnPhongExponent) {
    return blinnPhongExponent / 4.0;
}

}  // namespace dermis::physics
