#include "dermis/reference/RandomWalk.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "dermis/reference/Medium.h"

namespace dermis::reference {

double fresnelDielectric(double cosIncident, double etaRatio) {
    const double cosI = std::clamp(cosIncident, 0.0, 1.0);
    const double sin2T = (1.0 - cosI * cosI) / (etaRatio * etaRatio);
    if (sin2T >= 1.0) return 1.0;
    const double cosT = std::sqrt(1.0 - sin2T);
    const double rs = (cosI - etaRatio * cosT) / (cosI + etaRatio * cosT);
    const double rp = (etaRatio * cosI - cosT) / (etaRatio * cosI + cosT);
    return 0.5 * (rs * rs + rp * rp);
}

glm::dvec3 refractDirection(const glm::dvec3& direction, const glm::dvec3& normal,
                            double etaRatio) {
    const double cosI = -glm::dot(direction, normal);
    const double sin2T = etaRatio * etaRatio * std::max(0.0, 1.0 - cosI * cosI);
    const double cosT = std::sqrt(std::max(0.0, 1.0 - sin2T));
    return glm::normalize(etaRatio * direction + (etaRatio * cosI - cosT) * normal);
}

glm::dvec3 reflectDirection(const glm::dvec3& direction, const glm::dvec3& normal) {
    return direction - 2.0 * glm::dot(direction, normal) * normal;
}

Entry enterMedium(const glm::dvec3& direction, const glm::dvec3& outwardNormal, double ior,
                  double u) {
    const double cosI = -glm::dot(direction, outwardNormal);
    if (ior != 1.0 && u < fresnelDielectric(cosI, ior))
        return {false, reflectDirection(direction, outwardNormal)};
    return {true, ior == 1.0 ? direction : refractDirection(direction, outwardNormal, 1.0 / ior)};
}

namespace {

// Light inside reaching the boundary along d: whether it reflects back, with the smooth
// dielectric's Fresnel probability (total internal reflection included). Index matched it
// never does, and nothing is drawn.
bool reflectsInside(const glm::dvec3& d, const glm::dvec3& outwardNormal, double ior,
                    physics::Pcg32& rng) {
    return ior != 1.0 && rng.uniform() < fresnelDielectric(glm::dot(d, outwardNormal), 1.0 / ior);
}

// A walk's result where it leaves through `hit` at p, moving along d inside.
template <typename Result>
void escape(Result& r, const glm::dvec3& p, const glm::dvec3& d, const BoundaryHit& hit,
            double ior) {
    r.end = WalkEnd::Escaped;
    r.positionMm = p;
    r.direction = ior == 1.0 ? d : refractDirection(d, -hit.outwardNormal, ior);
    r.normal = hit.outwardNormal;
    r.triangle = hit.triangle;
}

}  // namespace

WalkResult walk(const Boundary& boundary, const ChannelMedium& medium, const glm::dvec3& startMm,
                const glm::dvec3& direction, physics::Pcg32& rng, const WalkLimits& limits,
                bool startsOnSurface) {
    WalkResult r;
    glm::dvec3 p = startMm, d = direction;
    bool onSurface = startsOnSurface;
    while (true) {
        // 1 − u ∈ (0, 1], so the flight is finite.
        const double flightMm = -std::log(1.0 - rng.uniform()) / medium.sigmaTPerMm;
        if (const auto hit = boundary.exit(p, d, flightMm, onSurface)) {
            p += hit->distanceMm * d;
            // The flight's remainder is redrawn after a reflection: the exponential
            // distribution has no memory.
            if (reflectsInside(d, hit->outwardNormal, medium.ior, rng)) {
                d = reflectDirection(d, hit->outwardNormal);
                onSurface = true;
                ++r.internalReflections;
                if (r.internalReflections > limits.maxCollisions) break;
                continue;
            }
            escape(r, p, d, *hit, medium.ior);
            return r;
        }
        p += flightMm * d;
        onSurface = false;
        ++r.collisions;
        if (rng.uniform() >= medium.albedo) {
            r.end = WalkEnd::Absorbed;
            r.positionMm = p;
            return r;
        }
        if (r.collisions >= limits.maxCollisions) break;
        d = physics::sampleHenyeyGreenstein(d, medium.g, rng.uniform(), rng.uniform());
    }
    r.end = WalkEnd::Truncated;
    r.positionMm = p;
    return r;
}

SpectralWalkResult walkSpectral(const Boundary& boundary, const VolumeMedium& medium,
                                const glm::dvec3& startMm, const glm::dvec3& direction,
                                physics::Pcg32& rng, const WalkLimits& limits,
                                bool startsOnSurface) {
    SpectralWalkResult r;
    double sigmaT[3], logAlbedo[3];
    for (int c = 0; c < 3; ++c) {
        const ChannelMedium ch = medium.channel(c);
        sigmaT[c] = ch.sigmaTPerMm;
        logAlbedo[c] = ch.albedo > 0.0 ? std::log(ch.albedo) : -INFINITY;
    }
    const int hero = std::min(2, int(3.0 * rng.uniform()));
    // Per channel: the log of the path's density, and of its contribution (the density
    // times α^n); the roulette's survival probabilities divided out.
    double logDensity[3] = {0.0, 0.0, 0.0}, logContribution[3] = {0.0, 0.0, 0.0};
    double survival = 1.0;
    auto weights = [&] {
        const double top = std::max({logDensity[0], logDensity[1], logDensity[2]});
        double mean = 0.0;
        for (double l : logDensity) mean += std::exp(l - top) / 3.0;
        glm::dvec3 w;
        for (int c = 0; c < 3; ++c) w[c] = std::exp(logContribution[c] - top) / mean / survival;
        return w;
    };
    glm::dvec3 p = startMm, d = direction;
    bool onSurface = startsOnSurface;
    uint64_t reflections = 0;
    const double ior = medium.ior;
    while (true) {
        const double flightMm = -std::log(1.0 - rng.uniform()) / sigmaT[hero];
        if (const auto hit = boundary.exit(p, d, flightMm, onSurface)) {
            for (int c = 0; c < 3; ++c) {
                logDensity[c] -= sigmaT[c] * hit->distanceMm;
                logContribution[c] -= sigmaT[c] * hit->distanceMm;
            }
            p += hit->distanceMm * d;
            if (reflectsInside(d, hit->outwardNormal, ior, rng)) {
                d = reflectDirection(d, hit->outwardNormal);
                onSurface = true;
                if (++reflections > limits.maxCollisions) break;
                continue;
            }
            escape(r, p, d, *hit, ior);
            r.weight = weights();
            return r;
        }
        p += flightMm * d;
        onSurface = false;
        ++r.collisions;
        for (int c = 0; c < 3; ++c) {
            const double l = std::log(sigmaT[c]) - sigmaT[c] * flightMm;
            logDensity[c] += l;
            logContribution[c] += l + logAlbedo[c];
        }
        const glm::dvec3 w = weights();
        const double keep = std::min(1.0, std::max({w.x, w.y, w.z}));
        if (!(keep > 0.0) || rng.uniform() >= keep) {
            r.end = WalkEnd::Absorbed;
            r.positionMm = p;
            return r;
        }
        survival *= keep;
        if (r.collisions >= limits.maxCollisions) break;
        d = physics::sampleHenyeyGreenstein(d, medium.g, rng.uniform(), rng.uniform());
    }
    r.end = WalkEnd::Truncated;
    r.positionMm = p;
    return r;
}

double semiInfiniteReflectance(const ChannelMedium& medium, size_t walks, uint64_t seed) {
    const HalfSpace half;
    const double c = diffuseTransmittanceFromInside(medium.ior);
    double sum = 0.0;
    for (size_t i = 0; i < walks; ++i) {
        physics::Pcg32 rng = physics::streamFor(seed, i);
        const glm::dvec3 local = physics::cosineHemisphere(rng.uniform(), rng.uniform());
        const double weight = (1.0 - fresnelDielectric(local.z, 1.0 / medium.ior)) / c;
        if (weight <= 0.0) continue;
        if (walk(half, medium, {0.0, 0.0, 0.0}, -local, rng).end == WalkEnd::Escaped) sum += weight;
    }
    return walks ? sum / double(walks) : 0.0;
}

}  // namespace dermis::reference
