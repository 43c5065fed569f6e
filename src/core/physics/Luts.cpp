#include "dermis/physics/Luts.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dermis/base/Error.h"
#include "dermis/physics/Brdf.h"

namespace dermis::physics {

namespace {

// Texel-centre coordinate of texel `index` in a table of `size` texels (see Luts.h).
double texelCentre(int index, int size) {
    return (index + 0.5) / size;
}

}  // namespace

double sampleTable(const std::vector<float>& table, int size, double x, double y) {
    DERMIS_ASSERT(size > 0 && table.size() == static_cast<size_t>(size) * size);
    // GL_LINEAR: the sample sits between the texels whose centres bracket it; texel i's
    // centre is at (i + 0.5)/size, so the continuous texel index is x·size − 0.5.
    // CLAMP_TO_EDGE: both neighbours are clamped into [0, size − 1].
    auto axis = [size](double coord, int& i0, int& i1, double& frac) {
        const double texel = coord * size - 0.5;
        const double base = std::floor(texel);
        frac = texel - base;
        i0 = std::clamp(static_cast<int>(base), 0, size - 1);
        i1 = std::clamp(static_cast<int>(base) + 1, 0, size - 1);
    };
    int x0, x1, y0, y1;
    double fx, fy;
    axis(x, x0, x1, fx);
    axis(y, y0, y1, fy);
    auto at = [&](int i, int j) {
        return static_cast<double>(table[static_cast<size_t>(j) * size + i]);
    };
    const double bottom = at(x0, y0) + fx * (at(x1, y0) - at(x0, y0));
    const double top = at(x0, y1) + fx * (at(x1, y1) - at(x0, y1));
    return bottom + fy * (top - bottom);
}

double encodeBeckmann(double ph) {
    return std::clamp(0.5 * std::pow(std::max(ph, 0.0), 0.1), 0.0, 1.0);  // technique §5.2
}

double decodeBeckmannLut(double t) {
    return std::pow(2.0 * t, 10.0);
}  // technique §5.2

std::vector<float> computeBeckmannLut(int size) {
    DERMIS_ASSERT(size > 0);
    std::vector<float> lut(static_cast<size_t>(size) * size);
    for (int j = 0; j < size; ++j) {
        const double roughnessM = texelCentre(j, size);
        for (int i = 0; i < size; ++i) {
            const double cosNH = texelCentre(i, size);
            lut[static_cast<size_t>(j) * size + i] =
                static_cast<float>(encodeBeckmann(beckmannPH(cosNH, roughnessM)));
        }
    }
    return lut;
}

double specularAlbedoT(double cosTheta, double roughnessM, double f0, int polarSteps,
                       int azimuthSteps) {
    DERMIS_ASSERT(roughnessM > 0.0 && polarSteps > 0 && azimuthSteps > 0);
    // N = +z, the fixed direction V in the xz plane (technique §4.4 construction). The
    // integrand is mirror-symmetric in y, so φ runs over [0, π] and counts twice.
    const double c = std::clamp(cosTheta, 0.0, 1.0);
    const double sinTheta = std::sqrt(1.0 - c * c);
    const double m2 = roughnessM * roughnessM;
    const double du = 1.0 / polarSteps;
    const double dt = 1.0 / azimuthSteps;
    double sum = 0.0;
    for (int k = 0; k < polarSteps; ++k) {
        // s = 1 − exp(−tan²θ_H / m²) is uniform under P_H cosθ_H dω_H (Luts.h). The
        // midpoints are taken in u with s = smootherstep(u) = u³(10 − 15u + 6u²), which
        // clusters nodes at both ends: near s = 0 the support starts at θ_H ≈ c/2, a
        // tiny s ≈ (c/2m)² at grazing angles; near s = 1 the integrand has a
        // log(1 − s) end point. Both would otherwise cost a factor 10–100 in accuracy.
        const double u = (k + 0.5) * du;
        const double v = 1.0 - u;
        const double dsdu = 30.0 * u * u * v * v;
        const double oneMinusS = v * v * v * (10.0 - 15.0 * v + 6.0 * v * v);
        const double tan2 = -m2 * std::log(oneMinusS);
        const double cosH = 1.0 / std::sqrt(1.0 + tan2);
        const double sinH = std::sqrt(tan2) * cosH;
        // The support in φ: N·ω = 2(V·H)cosθ_H − c > 0 ⇔ cos φ > κ, which also implies
        // V·H > 0. Integrating over exactly [0, φ_max] leaves an integrand that is smooth
        // on the interval instead of a kink cutting through the grid.
        const double numerator = c / (2.0 * cosH) - c * cosH;
        const double denominator = sinTheta * sinH;
        const double phiMax = denominator > 0.0
                                  ? std::acos(std::clamp(numerator / denominator, -1.0, 1.0))
                                  : (numerator < 0.0 ? std::numbers::pi : 0.0);
        if (phiMax <= 0.0) continue;
        double inner = 0.0;
        for (int l = 0; l < azimuthSteps; ++l) {
            // φ = φ_max · t(2 − t) grades the nodes towards φ_max, where at grazing angles
            // g rises from 0 to 2F within δ(cos φ) ≈ c / (2 sinθ sinθ_H cosθ_H).
            const double t = (l + 0.5) * dt;
            const double phi = phiMax * t * (2.0 - t);
            const double dphidt = 2.0 * phiMax * (1.0 - t);
            const double cosVH = sinTheta * sinH * std::cos(phi) + c * cosH;
            const double cosNOmega = 2.0 * cosVH * cosH - c;  // N·ω, ω = 2(V·H)H − V
            if (cosVH <= 0.0 || cosNOmega <= 0.0) continue;   // only by rounding at φ_max
            inner += dphidt * fresnelSchlick(cosVH, f0) * cosNOmega / (cosVH * cosH);
        }
        sum += dsdu * inner;
    }
    // T = ½ ∫ds ∫₀^{2π}dφ g = ½ · 2 · Σ_k Σ_l g (ds/du)(dφ/dt) du dt.
    return sum * du * dt;
}

std::vector<float> computeRhoDtTable(int size, double f0, int polarSteps, int azimuthSteps) {
    DERMIS_ASSERT(size > 0);
    std::vector<float> table(static_cast<size_t>(size) * size);
    for (int j = 0; j < size; ++j) {
        const double roughnessM = texelCentre(j, size);
        for (int i = 0; i < size; ++i) {
            const double cosTheta = texelCentre(i, size);
            table[static_cast<size_t>(j) * size + i] = static_cast<float>(
                specularAlbedoT(cosTheta, roughnessM, f0, polarSteps, azimuthSteps));
        }
    }
    return table;
}

double rhoDt(double cosTheta, double roughnessM, double rhoS, const std::vector<float>& table,
             int size) {
    const double t = sampleTable(table, size, std::clamp(cosTheta, 0.0, 1.0), roughnessM);
    return std::max(1.0 - rhoS * t, 0.0);  // clamp: technique §4.4
}

double rhoDtExact(double cosTheta, double roughnessM, double rhoS, double f0) {
    return std::max(1.0 - rhoS * specularAlbedoT(cosTheta, roughnessM, f0), 0.0);
}

}  // namespace dermis::physics
