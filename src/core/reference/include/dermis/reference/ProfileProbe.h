#pragma once
// The profile mode's exit-point sampling, a separable BSSRDF's spatial term after pbrt-v3
// (SeparableBSSRDF::Sample_Sp, Pdf_Sp) and King, Kulla, Conty & Fajardo, "BSSRDF Importance
// Sampling" (SIGGRAPH 2013 talk): from a point on an object, pick one of the three axes of
// its frame (the normal with probability ½, each tangent ¼) and a channel (⅓ each), draw a
// radius from that channel's profile (ProfileSampling.h) and an angle, and cast a probe
// segment along the axis through the disk point; one of the object's surface crossings on
// it, chosen uniformly, is the other point. The density of that point over the surface is
// the sum over axes and channels (multiple importance sampling), so probes that run along
// the surface (and miss) cost variance, not bias, and probes reach the far side of thin
// parts, where the transmission appears without any shadow map.
//
// The profile is used normalised to white (each channel integrates to 1 over the plane),
// as dermis's blur chain uses it; the albedo enters at either end as the caller's
// pre/post-scatter split says. Lengths mm.
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dermis/physics/Sampling.h"
#include "dermis/raycast/TriangleScene.h"
#include "dermis/reference/ProfileSampling.h"

namespace dermis::reference {

// A triangle mesh in mm that probes may cross anywhere (open meshes included).
class ProbeSurface {
public:
    ProbeSurface(std::span<const glm::vec3> positionsMm, std::span<const uint32_t> indices,
                 const std::string& name);

    struct Crossing {
        glm::dvec3 positionMm{0.0};
        glm::dvec3 normal{0.0};  // the face's unit normal, as wound
        uint32_t triangle = 0;
    };
    // Every crossing of the segment from `originMm` along unit `direction` over lengthMm,
    // nearest first (appended to `out`, which is cleared).
    void crossings(const glm::dvec3& originMm, const glm::dvec3& direction, double lengthMm,
                   std::vector<Crossing>& out) const;

private:
    std::vector<glm::dvec3> mFaceNormals;
    std::unique_ptr<raycast::TriangleScene> mScene;
    double mEpsilonMm = 0.0;
};

// A point with its frame: tangent, bitangent, normal (orthonormal).
struct FramedPoint {
    glm::dvec3 positionMm{0.0};
    glm::dvec3 tangent{1.0, 0.0, 0.0}, bitangent{0.0, 1.0, 0.0}, normal{0.0, 0.0, 1.0};
};

struct ProbeResult {
    bool found = false;
    ProbeSurface::Crossing other;
    // Per channel: R̂_c(|p − other|) × (number of crossings) / pdf, the estimate of
    // ∫ R̂_c(|p − q|) f(q) dA_q for f evaluated at `other`. Zero when nothing was found.
    glm::dvec3 weight{0.0};
};

// Profile and reach: the probe segment of channel c spans the sphere of radius
// `reachMm[c]` about the point, so a channel finds only points within its reach (radii
// sampled beyond it are refused, and at most 1 − reachShare of the profile is lost:
// choose the share near 1).
class ProfileProbe {
public:
    ProfileProbe(const physics::GaussianSum& profile, double reachShare, const char* what);

    ProbeResult sample(const ProbeSurface& surface, const FramedPoint& from,
                       physics::Pcg32& rng) const;
    // The density over the surface (mm⁻²) with which sample() returns `other` (before the
    // uniform choice among crossings) from `from`.
    double pdf(const FramedPoint& from, const glm::dvec3& otherMm,
               const glm::dvec3& otherNormal) const;

    const ProfileSampler& sampler() const { return mSampler; }
    double reachMm(int channel) const { return mReachMm[channel]; }

private:
    ProfileSampler mSampler;  // of the profile normalised to white
    glm::dvec3 mReachMm{0.0};
};

}  // namespace dermis::reference
