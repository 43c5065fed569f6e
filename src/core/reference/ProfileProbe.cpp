#include "dermis/reference/ProfileProbe.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "TriangleGeometry.h"
#include "dermis/base/Error.h"

namespace dermis::reference {

namespace {

constexpr double kAxisProbability[3] = {0.25, 0.25, 0.5};  // tangent, bitangent, normal

}  // namespace

ProbeSurface::ProbeSurface(std::span<const glm::vec3> positionsMm,
                           std::span<const uint32_t> indices, const std::string& name) {
    mScene = std::make_unique<raycast::TriangleScene>(positionsMm, indices, name,
                                                      raycast::BuildQuality::Fast, true);
    mEpsilonMm = detail::surfaceEpsilonMm(positionsMm);
    mFaceNormals = detail::faceNormals(positionsMm, indices);
}

void ProbeSurface::crossings(const glm::dvec3& originMm, const glm::dvec3& direction,
                             double lengthMm, std::vector<Crossing>& out) const {
    out.clear();
    double start = 0.0;
    // A probe crosses a closed surface an even number of times; 64 is far past any mesh
    // a probe of a few mm meets, and bounds the loop on a pathological one.
    for (int k = 0; k < 64; ++k) {
        const auto hit = mScene->closestHit(originMm, direction, start, lengthMm);
        if (!hit) return;
        out.push_back(
            {originMm + hit->distance * direction, mFaceNormals[hit->triangle], hit->triangle});
        start = hit->distance + mEpsilonMm;
    }
}

ProfileProbe::ProfileProbe(const physics::GaussianSum& profile, double reachShare, const char* what)
    : mSampler(profile.normalizedToWhite(), what) {
    if (!(reachShare > 0.0 && reachShare < 1.0))
        throw Error("{}: the probe reach share {} must lie in (0, 1)", what, reachShare);
    for (int c = 0; c < 3; ++c) mReachMm[c] = mSampler.radiusContainingMm(c, reachShare);
}

ProbeResult ProfileProbe::sample(const ProbeSurface& surface, const FramedPoint& from,
                                 physics::Pcg32& rng) const {
    ProbeResult result;
    // The axis: the probe runs along vz, the disk spans vx, vy.
    const double ua = rng.uniform();
    glm::dvec3 vx = from.tangent, vy = from.bitangent, vz = from.normal;
    if (ua >= 0.75) {
        vx = from.normal, vy = from.tangent, vz = from.bitangent;
    } else if (ua >= 0.5) {
        vx = from.bitangent, vy = from.normal, vz = from.tangent;
    }
    const int channel = std::min(2, int(rng.uniform() * 3.0));
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const double phi = 2.0 * std::numbers::pi * rng.uniform();
    const double choice = rng.uniform();
    if (!(mSampler.totalReflectance()[channel] > 0.0)) return result;
    const double r = mSampler.sampleRadiusMm(channel, u1, u2);
    const double reach = mReachMm[channel];
    if (!(r < reach)) return result;
    const double half = std::sqrt(reach * reach - r * r);
    const glm::dvec3 start =
        from.positionMm + r * (std::cos(phi) * vx + std::sin(phi) * vy) - half * vz;
    thread_local std::vector<ProbeSurface::Crossing> found;
    surface.crossings(start, vz, 2.0 * half, found);
    if (found.empty()) return result;
    const size_t pick = std::min(found.size() - 1, size_t(choice * double(found.size())));
    result.found = true;
    result.other = found[pick];
    const double density = pdf(from, result.other.positionMm, result.other.normal);
    if (!(density > 0.0)) return {};
    const double distance = glm::length(result.other.positionMm - from.positionMm);
    const double scale = double(found.size()) / density;
    result.weight = mSampler.profile().evaluate(distance) * scale;
    return result;
}

double ProfileProbe::pdf(const FramedPoint& from, const glm::dvec3& otherMm,
                         const glm::dvec3& otherNormal) const {
    const glm::dvec3 d = otherMm - from.positionMm;
    const glm::dvec3 local{glm::dot(from.tangent, d), glm::dot(from.bitangent, d),
                           glm::dot(from.normal, d)};
    const glm::dvec3 n{glm::dot(from.tangent, otherNormal), glm::dot(from.bitangent, otherNormal),
                       glm::dot(from.normal, otherNormal)};
    // The distance from the probe's axis, for probes along tangent, bitangent, normal.
    const double projected[3] = {std::hypot(local.y, local.z), std::hypot(local.z, local.x),
                                 std::hypot(local.x, local.y)};
    // A channel's probes reach only the sphere of its reach about the point.
    const double distance = glm::length(d);
    double density = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
        const glm::dvec3 planar = mSampler.planarPdfRgb(projected[axis]);
        for (int c = 0; c < 3; ++c) {
            if (!(distance < mReachMm[c])) continue;
            density += kAxisProbability[axis] * (1.0 / 3.0) * planar[c] * std::abs(n[axis]);
        }
    }
    return density;
}

}  // namespace dermis::reference
