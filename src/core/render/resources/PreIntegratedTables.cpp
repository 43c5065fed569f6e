#include "dermis/render/resources/PreIntegratedTables.h"

#include <cmath>
#include <list>
#include <mutex>
#include <numbers>
#include <utility>

#include "dermis/physics/PreIntegrated.h"

namespace dermis {

namespace {

struct CpuTables {
    physics::PreIntegratedLut ring;
    physics::PenumbraLut penumbra;
};

using ProfileKey = std::vector<double>;
ProfileKey keyOf(const physics::GaussianSum& p) {
    ProfileKey k;
    for (const auto& t : p.terms)
        k.insert(k.end(), {t.varianceMm2, t.weightsRgb.r, t.weightsRgb.g, t.weightsRgb.b});
    return k;
}

// The last few profiles' tables (a renderer switching methods, tests, the gallery), most
// recent first. Bounded: dragging a profile term in the viewer makes a new profile per
// frame, and each pair of tables is ~120 KB.
constexpr size_t kCachedProfiles = 8;

CpuTables cpuTables(const physics::GaussianSum& profile) {
    static std::mutex mutex;
    static std::list<std::pair<ProfileKey, CpuTables>> cache;
    const ProfileKey key = keyOf(profile);
    {
        const std::lock_guard lock(mutex);
        for (auto it = cache.begin(); it != cache.end(); ++it)
            if (it->first == key) {
                cache.splice(cache.begin(), cache, it);
                return cache.front().second;
            }
    }
    using T = PreIntegratedTables;
    CpuTables t{physics::bakePreIntegratedLut(profile, T::kCosTexels, T::kCurvatureTexels,
                                              T::kMaxCurvaturePerMm),
                physics::bakePenumbraLut(profile, T::kShadowTexels, T::kWidthTexels,
                                         std::max(physics::widestSigmaMm(profile), 1e-6))};
    const std::lock_guard lock(mutex);
    cache.emplace_front(key, t);
    if (cache.size() > kCachedProfiles) cache.pop_back();
    return t;
}

gl::Texture lutTexture(const std::vector<float>& rgb, int width, int height,
                       const std::string& label) {
    std::vector<float> rgba(size_t(width) * height * 4, 1.0f);
    for (size_t i = 0; i < size_t(width) * height; ++i)
        for (int c = 0; c < 3; ++c) rgba[i * 4 + c] = rgb[i * 3 + c];
    gl::Texture t({.internalFormat = GL_RGBA16F, .width = width, .height = height}, label);
    t.upload(GL_RGBA, GL_FLOAT, rgba.data());
    t.setFilter(GL_LINEAR, GL_LINEAR);
    t.setWrap(GL_CLAMP_TO_EDGE);
    return t;
}

}  // namespace

PreIntegratedTables PreIntegratedTables::bake(const physics::GaussianSum& profile,
                                              const std::string& label) {
    const CpuTables cpu = cpuTables(profile);
    PreIntegratedTables t;
    t.ring = lutTexture(cpu.ring.rgb, kCosTexels, kCurvatureTexels, label + " ring lut");
    t.penumbra = lutTexture(cpu.penumbra.rgb, kShadowTexels, kWidthTexels, label + " penumbra lut");
    t.penumbraScaleMm = float(cpu.penumbra.scaleMm);
    t.profile = profile;
    return t;
}

glm::vec3 scatteringTransfer(const physics::GaussianSum& profile, double periodMm) {
    glm::dvec3 sum(0.0), kept(0.0);
    constexpr double kTwoPi2 = 2.0 * std::numbers::pi * std::numbers::pi;
    for (const auto& term : profile.terms) {
        sum += term.weightsRgb;
        kept += term.weightsRgb * std::exp(-kTwoPi2 * term.varianceMm2 / (periodMm * periodMm));
    }
    glm::vec3 out(1.0f);
    for (int c = 0; c < 3; ++c)
        if (sum[c] > 0.0 && periodMm > 0.0) out[c] = float(kept[c] / sum[c]);
    return out;
}

}  // namespace dermis
