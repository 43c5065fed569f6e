#include "dermis/reference/ReferenceRenderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <glm/geometric.hpp>
#include <memory>
#include <mutex>
#include <numbers>
#include <thread>

#include "TriangleGeometry.h"
#include "dermis/base/Error.h"
#include "dermis/physics/Brdf.h"
#include "dermis/physics/Luts.h"
#include "dermis/physics/Sampling.h"
#include "dermis/physics/Srgb.h"
#include "dermis/raycast/TriangleScene.h"
#include "dermis/reference/EnvironmentSampler.h"
#include "dermis/reference/Medium.h"
#include "dermis/reference/MeshBoundary.h"
#include "dermis/reference/ProfileProbe.h"
#include "dermis/reference/RandomWalk.h"
#include "dermis/scene/Limits.h"

namespace dermis::reference {

namespace {
constexpr double kPi = std::numbers::pi;
// The renderer's ρdt table: 64², f0 = 0.02778, 48² quadrature nodes (render/ShaderUniforms).
constexpr int kRhoDtSize = 64;
// The share of each channel's profile the probes reach (ProfileProbe).
constexpr double kProbeReachShare = 0.9999;
// Walks per channel for a medium's R∞: a standard error under 0.0005.
constexpr size_t kReflectanceWalks = size_t(1) << 20;

// R∞ of one channel, computed once per process for each medium (about a second for 2²⁰
// walks): --second, the gallery and every render of one medium read the same number.
double mediumReflectance(const ChannelMedium& m) {
    static std::mutex mutex;
    static std::map<std::array<double, 4>, double> cache;
    const std::array<double, 4> key{m.sigmaTPerMm, m.albedo, m.g, m.ior};
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    return cache[key] = semiInfiniteReflectance(m, kReflectanceWalks);
}
}  // namespace

// --- Maps ------------------------------------------------------------------------------------

namespace {
// Throws naming `name` unless `image` is a well-formed 8-bit image of 1–4 channels.
void checkImage(const Image8& image, const std::string& name) {
    if (image.width < 1 || image.height < 1 || image.channels < 1 || image.channels > 4 ||
        image.pixels.size() != image.expectedSize())
        throw Error("{}: not a valid 8-bit image ({}x{}x{})", name, image.width, image.height,
                    image.channels);
}
}  // namespace

template <typename Decode>
ReferenceTexture ReferenceTexture::decoded(const Image8& image, const std::string& name,
                                           Decode decode) {
    checkImage(image, name);
    ReferenceTexture t;
    t.mWidth = image.width;
    t.mHeight = image.height;
    t.mTexels.resize(size_t(image.width) * image.height);
    for (size_t i = 0; i < t.mTexels.size(); ++i)
        t.mTexels[i] = decode(&image.pixels[i * image.channels], image.channels);
    return t;
}

ReferenceTexture ReferenceTexture::colour(const Image8& image, bool srgb, const std::string& name) {
    return decoded(image, name, [srgb](const uint8_t* p, int channels) {
        glm::vec3 c;
        for (int k = 0; k < 3; ++k) {
            const uint8_t v = channels >= 3 ? p[k] : p[0];
            c[k] = srgb ? physics::decodeSrgb8(v) : float(v) / 255.0f;
        }
        return c;
    });
}

ReferenceTexture ReferenceTexture::grey(const Image8& image, const std::string& name) {
    return decoded(image, name, [](const uint8_t* p, int channels) {
        const int v = channels >= 3 ? (p[0] * 77 + p[1] * 150 + p[2] * 29) >> 8 : p[0];
        return glm::vec3(float(v) / 255.0f);
    });
}

glm::dvec3 ReferenceTexture::sample(const glm::dvec2& uv) const {
    // Texel centres at (i + ½)/w; GL_REPEAT wraps both the coordinate and the neighbours.
    const double x = uv.x * mWidth - 0.5, y = uv.y * mHeight - 0.5;
    if (!std::isfinite(x) || !std::isfinite(y)) return glm::dvec3(mTexels[0]);
    const double fx = std::floor(x), fy = std::floor(y);
    const double tx = x - fx, ty = y - fy;
    auto wrap = [](double i, int n) {
        const long long m = static_cast<long long>(std::fmod(i, double(n)));
        return int(m < 0 ? m + n : m);
    };
    const int x0 = wrap(fx, mWidth), x1 = wrap(fx + 1.0, mWidth);
    const int y0 = wrap(fy, mHeight), y1 = wrap(fy + 1.0, mHeight);
    auto at = [&](int xi, int yi) { return glm::dvec3(mTexels[size_t(yi) * mWidth + xi]); };
    return (at(x0, y0) * (1.0 - tx) + at(x1, y0) * tx) * (1.0 - ty) +
           (at(x0, y1) * (1.0 - tx) + at(x1, y1) * tx) * ty;
}

ReferenceMaterial makeReferenceMaterial(const MaterialDesc& desc, const SceneAssets& assets,
                                        bool gamma) {
    ReferenceMaterial m;
    m.desc = desc;
    auto image = [&](const std::string& path) -> const Image8& {
        auto it = assets.images.find(path);
        if (it == assets.images.end())
            throw Error("{}: image not among the scene's loaded assets", path);
        return it->second;
    };
    if (!desc.albedoMap.empty())
        m.albedo = ReferenceTexture::colour(image(desc.albedoMap), gamma, desc.albedoMap);
    if (!desc.normalMap.empty())
        m.normal = ReferenceTexture::colour(image(desc.normalMap), false, desc.normalMap);
    if (!desc.specularMap.empty())
        m.specular = ReferenceTexture::grey(image(desc.specularMap), desc.specularMap);
    if (!desc.aoMap.empty()) m.ao = ReferenceTexture::grey(image(desc.aoMap), desc.aoMap);
    if (!desc.roughnessMap.empty())
        m.roughness = ReferenceTexture::grey(image(desc.roughnessMap), desc.roughnessMap);
    return m;
}

// --- The renderer ----------------------------------------------------------------------------

namespace {

// albedo^e with albedo^0 = 1 (shaders/common/material.glsl albedoPower).
glm::dvec3 albedoPower(const glm::dvec3& albedo, double e) {
    if (e <= 0.0) return glm::dvec3(1.0);
    if (e == 1.0) return albedo;
    glm::dvec3 r;
    for (int c = 0; c < 3; ++c) r[c] = albedo[c] > 0.0 ? std::pow(albedo[c], e) : 0.0;
    return r;
}

// A point of an object's surface with what shading needs there.
struct SurfacePoint {
    size_t object = 0;
    uint32_t triangle = 0;  // of the object
    glm::dvec3 positionWorld{0.0};
    glm::dvec3 faceNormal{0.0};     // as wound
    glm::dvec3 normal{0.0};         // interpolated, unit (the renderer's vNormalWorld)
    glm::dvec3 shadingNormal{0.0};  // normal-mapped
    glm::dvec2 uv{0.0};
    const ReferenceMaterial* material = nullptr;
};

// Per-material constants derived once.
struct MaterialState {
    std::unique_ptr<ProfileProbe> probe;  // null: profile "none"
    std::vector<physics::Lobe> lobes;
    // Blinn-Phong/Phong: each lobe's exponent matched to its m as the renderer's uniforms
    // match it, n = max(2/m² − 2, 1), not scaled by the roughness map (nor is the shader's).
    std::vector<double> exponents;
    // Volume mode, a material with a medium: the medium and its coupling's c (Medium.h).
    std::optional<VolumeMedium> medium;
    double coupling = 1.0;
    glm::dvec3 scale{1.0};  // 1/R∞ per channel (MediumAlbedo::Normalised), else 1
};

class Tracer {
public:
    Tracer(const Scene& scene, std::span<const ReferenceObject> objects,
           const ReferenceOptions& options)
        : mScene(scene), mObjects(objects), mOptions(options) {
        // Computed once per process (0.2 s), as the renderer does.
        static const std::vector<float> rhoDtTable =
            physics::computeRhoDtTable(kRhoDtSize, 0.02778, 48, 48);
        mRhoDtTable = &rhoDtTable;
        buildGeometry();
        for (const ReferenceObject& o : objects) {
            const ReferenceMaterial* m = o.material;
            if (!m) throw Error("{}: the object has no material", o.name);
            if (mMaterials.count(m)) continue;
            MaterialState s;
            const physics::GaussianSum profile = m->desc.profile.gaussians();
            if (!profile.terms.empty())
                s.probe = std::make_unique<ProfileProbe>(profile, kProbeReachShare, o.name.c_str());
            if (m->desc.specular.lobes.size() > size_t(kMaxSpecularLobes))
                throw Error("{}: {} specular lobes, more than the {} a material may have", o.name,
                            m->desc.specular.lobes.size(), kMaxSpecularLobes);
            if (options.mode == ReferenceOptions::Mode::Volume && m->desc.medium) {
                s.medium = volumeMedium(*m->desc.medium, o.name + ": medium");
                s.coupling = diffuseTransmittanceFromInside(s.medium->ior);
                if (options.mediumAlbedo == ReferenceOptions::MediumAlbedo::Normalised)
                    for (int c = 0; c < 3; ++c) {
                        const double r = mediumReflectance(s.medium->channel(c));
                        if (!(r > 0.0))
                            throw Error(
                                "{}: the medium reflects nothing in {} (R = {}); its "
                                "albedo cannot be normalised",
                                o.name,
                                c == 0   ? "red"
                                : c == 1 ? "green"
                                         : "blue",
                                r);
                        s.scale[c] = 1.0 / r;
                    }
            }
            for (const SpecularLobe& l : m->desc.specular.lobes) {
                s.lobes.push_back({l.weight, l.roughness});
                s.exponents.push_back(
                    std::max(physics::blinnPhongExponentForRoughness(l.roughness), 1.0));
            }
            mMaterials.emplace(m, std::move(s));
        }
        buildVolumes();
        if (options.environment)
            mEnvironment = std::make_unique<EnvironmentSampler>(
                *options.environment, scene.environmentIntensity,
                physics::EquirectFrame{scene.environmentRotationDeg}, "environment");
        if (mEnvironment && mEnvironment->black()) mEnvironment.reset();
        setupCamera();
    }

    glm::dvec3 pixelSample(int px, int py, physics::Pcg32& rng) const {
        glm::dvec3 origin, direction;
        cameraRay(px + rng.uniform(), py + rng.uniform(), origin, direction);
        const auto hit = mWorld->closestHit(origin, direction, 0.0, 1e30);
        if (!hit) return glm::dvec3(mScene.render.background);
        SurfacePoint x = pointOnTriangle(hit->triangle, hit->u, hit->v);
        return shade(x, -direction, rng);
    }

    void finish() const { mWorld->throwIfFailed("tracing"); }

private:
    void buildGeometry() {
        std::vector<glm::vec3> positions;
        std::vector<uint32_t> indices;
        for (size_t k = 0; k < mObjects.size(); ++k) {
            const ReferenceObject& o = mObjects[k];
            const size_t n = o.positionsWorld.size();
            if (o.normalsWorld.size() != n || o.tangentsWorld.size() != n || o.uvs.size() != n ||
                o.indices.size() % 3 != 0)
                throw Error("{}: positions, normals, tangents and UVs differ in count", o.name);
            for (uint32_t i : o.indices)
                if (i >= n) throw Error("{}: a triangle names vertex {} of {}", o.name, i, n);
            mFirstTriangle.push_back(indices.size() / 3);
            const uint32_t base = uint32_t(positions.size());
            positions.insert(positions.end(), o.positionsWorld.begin(), o.positionsWorld.end());
            for (uint32_t i : o.indices) indices.push_back(base + i);
            std::vector<glm::vec3> mm(n);
            for (size_t i = 0; i < n; ++i) mm[i] = o.positionsWorld[i] * float(mScene.unitsMm);
            mProbeSurfaces.push_back(std::make_unique<ProbeSurface>(mm, o.indices, o.name));
        }
        mFirstTriangle.push_back(indices.size() / 3);
        mWorld = std::make_unique<raycast::TriangleScene>(positions, indices, "scene",
                                                          raycast::BuildQuality::High);
        mWorld->throwIfFailed("building the scene's ray caster");
        // Shadow rays leave a point this far along its face normal (scene units).
        mEpsilon = 16.0 * detail::surfaceEpsilonMm(positions);
        if (!(mEpsilon > 0.0)) mEpsilon = 1e-6;
    }

    // Volume mode: each object whose material has a medium as the closed boundary it is.
    void buildVolumes() {
        mVolumes.resize(mObjects.size());
        for (size_t k = 0; k < mObjects.size(); ++k) {
            const ReferenceObject& o = mObjects[k];
            if (!state(o.material).medium) continue;
            std::vector<glm::vec3> mm(o.positionsWorld.size());
            for (size_t i = 0; i < mm.size(); ++i)
                mm[i] = o.positionsWorld[i] * float(mScene.unitsMm);
            mVolumes[k] = std::make_unique<MeshBoundary>(mm, o.indices, o.name);
        }
    }

    void setupCamera() {
        const CameraDesc& c = mScene.camera;
        mEye = glm::dvec3(c.eye);
        mForward = glm::normalize(glm::dvec3(c.target) - mEye);
        mRight = glm::normalize(glm::cross(mForward, glm::dvec3(c.up)));
        mUp = glm::cross(mRight, mForward);
        mAspect = double(mScene.render.width) / mScene.render.height;
        mHalfHeight = c.projection == Projection::Perspective
                          ? std::tan(0.5 * double(c.fovYDeg) * kPi / 180.0)
                          : 0.5 * double(c.orthoHeight);
    }

    // The ray through film point (x, y) in pixels (row 0 at the top).
    void cameraRay(double x, double y, glm::dvec3& origin, glm::dvec3& direction) const {
        const double sx = (2.0 * x / mScene.render.width - 1.0) * mAspect * mHalfHeight;
        const double sy = (1.0 - 2.0 * y / mScene.render.height) * mHalfHeight;
        if (mScene.camera.projection == Projection::Perspective) {
            origin = mEye;
            direction = glm::normalize(mForward + sx * mRight + sy * mUp);
        } else {
            origin = mEye + sx * mRight + sy * mUp;
            direction = mForward;
        }
    }

    // Object and local triangle of a triangle of the combined scene.
    size_t objectOf(uint32_t triangle) const {
        const auto it = std::upper_bound(mFirstTriangle.begin(), mFirstTriangle.end(), triangle);
        return size_t(it - mFirstTriangle.begin()) - 1;
    }

    SurfacePoint pointOnTriangle(uint32_t globalTriangle, double u, double v) const {
        const size_t k = objectOf(globalTriangle);
        return pointOnObject(k, uint32_t(globalTriangle - mFirstTriangle[k]), u, v);
    }

    SurfacePoint pointOnObject(size_t k, uint32_t t, double u, double v) const {
        const ReferenceObject& o = mObjects[k];
        const uint32_t i0 = o.indices[3 * t], i1 = o.indices[3 * t + 1], i2 = o.indices[3 * t + 2];
        const double w = 1.0 - u - v;
        SurfacePoint p;
        p.object = k;
        p.triangle = t;
        p.material = o.material;
        const glm::dvec3 p0(o.positionsWorld[i0]), p1(o.positionsWorld[i1]),
            p2(o.positionsWorld[i2]);
        p.positionWorld = w * p0 + u * p1 + v * p2;
        const glm::dvec3 face = glm::cross(p1 - p0, p2 - p0);
        const double faceLength = glm::length(face);
        p.faceNormal = faceLength > 0.0 ? face / faceLength : glm::dvec3(0.0, 0.0, 1.0);
        glm::dvec3 n = w * glm::dvec3(o.normalsWorld[i0]) + u * glm::dvec3(o.normalsWorld[i1]) +
                       v * glm::dvec3(o.normalsWorld[i2]);
        const double nLength = glm::length(n);
        p.normal = nLength > 1e-12 ? n / nLength : p.faceNormal;
        p.uv = w * glm::dvec2(o.uvs[i0]) + u * glm::dvec2(o.uvs[i1]) + v * glm::dvec2(o.uvs[i2]);
        p.shadingNormal = p.normal;
        if (p.material->normal) {
            // shaders/common/material.glsl shadingNormal.
            const glm::dvec4 tw = w * glm::dvec4(o.tangentsWorld[i0]) +
                                  u * glm::dvec4(o.tangentsWorld[i1]) +
                                  v * glm::dvec4(o.tangentsWorld[i2]);
            glm::dvec3 T = glm::dvec3(tw) - p.normal * glm::dot(p.normal, glm::dvec3(tw));
            if (glm::dot(T, T) >= 1e-12) {
                T = glm::normalize(T);
                const glm::dvec3 B = glm::cross(p.normal, T) * (tw.w < 0.0 ? -1.0 : 1.0);
                const glm::dvec3 m = p.material->normal->sample(p.uv) * 2.0 - 1.0;
                p.shadingNormal =
                    glm::normalize(T * m.x + B * m.y + p.normal * std::max(m.z, 1e-3));
            }
        }
        return p;
    }

    // The point of object k's triangle t at positionMm (barycentrics solved from it): a
    // probe's crossing or a walk's exit.
    SurfacePoint pointAtMm(size_t k, uint32_t t, const glm::dvec3& positionMm) const {
        const ReferenceObject& o = mObjects[k];
        const double mm = mScene.unitsMm;
        const glm::dvec3 a = glm::dvec3(o.positionsWorld[o.indices[3 * t]]) * mm;
        const glm::dvec3 e1 = glm::dvec3(o.positionsWorld[o.indices[3 * t + 1]]) * mm - a;
        const glm::dvec3 e2 = glm::dvec3(o.positionsWorld[o.indices[3 * t + 2]]) * mm - a;
        const glm::dvec3 d = positionMm - a;
        const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
        const double b1 = glm::dot(d, e1), b2 = glm::dot(d, e2);
        const double det = d11 * d22 - d12 * d12;
        double u = det > 0.0 ? (d22 * b1 - d12 * b2) / det : 0.0;
        double v = det > 0.0 ? (d11 * b2 - d12 * b1) / det : 0.0;
        u = std::clamp(u, 0.0, 1.0);
        v = std::clamp(v, 0.0, 1.0 - u);
        return pointOnObject(k, t, u, v);
    }

    const MaterialState& state(const ReferenceMaterial* m) const { return mMaterials.at(m); }

    double rhoS(const SurfacePoint& p) const {
        const double map = p.material->specular ? p.material->specular->sample(p.uv).r : 1.0;
        return double(p.material->desc.specular.rhoS) * map;
    }
    double roughnessScale(const SurfacePoint& p) const {
        return std::max(p.material->roughness ? p.material->roughness->sample(p.uv).r : 1.0, 1e-3);
    }
    glm::dvec3 albedo(const SurfacePoint& p) const {
        const glm::dvec3 factor =
            p.material->albedo ? glm::dvec3(1.0) : glm::dvec3(p.material->desc.albedo);
        return p.material->albedo ? p.material->albedo->sample(p.uv) : factor;
    }

    // ρdt = max(1 − ρs Σ_j w_j T(c, m_j), 0) (shaders/common/energy.glsl).
    double rhoDt(const SurfacePoint& p, double cosTheta, double rs, double scale) const {
        if (!mScene.render.energyConservation ||
            p.material->desc.specular.model != SpecularModel::Ksk)
            return 1.0;
        double t = 0.0;
        for (const physics::Lobe& l : state(p.material).lobes)
            t += l.weight * physics::sampleTable(*mRhoDtTable, kRhoDtSize,
                                                 std::clamp(cosTheta, 0.0, 1.0),
                                                 std::min(l.roughnessM * scale, 1.0));
        return std::max(1.0 - rs * t, 0.0);
    }

    // The specular BRDF factor of shaders/common/specular.glsl (no pixel filtering: the
    // reference averages the pixel's normals itself).
    double specularBrdf(const SurfacePoint& p, const glm::dvec3& N, const glm::dvec3& V,
                        const glm::dvec3& L, double scale) const {
        const SpecularDesc& s = p.material->desc.specular;
        const MaterialState& st = state(p.material);
        if (glm::dot(N, L) <= 0.0 || glm::dot(N, V) <= 0.0) return 0.0;
        if (s.model == SpecularModel::Ksk) {
            // One half vector and Fresnel term for every lobe, m scaled by the roughness map.
            std::array<physics::Lobe, kMaxSpecularLobes> scaled;
            const size_t n = std::min(st.lobes.size(), scaled.size());
            for (size_t j = 0; j < n; ++j)
                scaled[j] = {st.lobes[j].weight, std::min(st.lobes[j].roughnessM * scale, 1.0)};
            return physics::kskSpecularLobes(N, V, L, std::span(scaled.data(), n), s.f0);
        }
        double sum = 0.0;
        for (size_t j = 0; j < st.lobes.size(); ++j) {
            const double n = st.exponents[j];
            if (s.model == SpecularModel::BlinnPhong)
                sum += st.lobes[j].weight * s.f0 * physics::blinnPhongSpecular(N, V, L, n);
            else if (s.model == SpecularModel::Phong)
                sum += st.lobes[j].weight * s.f0 * physics::phongSpecular(N, V, L, n);
        }
        return sum;
    }

    // Whether nothing blocks the way from p toward unit L over `distance`.
    bool visible(const SurfacePoint& p, const glm::dvec3& L, double distance) const {
        const double side = glm::dot(p.faceNormal, L) >= 0.0 ? 1.0 : -1.0;
        const glm::dvec3 origin = p.positionWorld + p.faceNormal * (side * mEpsilon);
        return !mWorld->closestHit(origin, L, 0.0, distance - 2.0 * mEpsilon).has_value();
    }

    // Light i at p: the unit direction toward it, its irradiance facing it, its distance.
    void incidence(const LightDesc& l, const glm::dvec3& p, glm::dvec3& L, glm::dvec3& E,
                   double& distance) const {
        const glm::dvec3 colour = glm::dvec3(l.color) * double(l.intensity);
        if (l.type == LightType::Directional) {
            L = glm::normalize(glm::dvec3(l.toLight));
            E = colour;
            distance = 1e30;
            return;
        }
        const glm::dvec3 d = glm::dvec3(l.position) - p;
        const double dist2 = std::max(glm::dot(d, d), 1e-8);
        distance = std::sqrt(dist2);
        L = d / distance;
        E = colour / dist2;
        if (l.type == LightType::Spot) {
            const double c = glm::dot(-L, glm::normalize(glm::dvec3(l.direction)));
            const double lo = std::cos(double(l.outerConeDeg) * kPi / 180.0);
            const double hi = std::cos(double(l.innerConeDeg) * kPi / 180.0);
            const double t = hi > lo ? std::clamp((c - lo) / (hi - lo), 0.0, 1.0) : (c >= hi);
            E *= t * t * (3.0 - 2.0 * t);  // GLSL smoothstep
        }
    }

    // E(x): the subsurface irradiance at p (shaders/common/irradiance.glsl, with ray-cast
    // shadows and the environment integrated rather than projected on SH).
    glm::dvec3 irradiance(const SurfacePoint& p, physics::Pcg32& rng) const {
        const glm::dvec3 N = p.shadingNormal;
        const double rs = rhoS(p), scale = roughnessScale(p);
        glm::dvec3 sum(0.0);
        for (const LightDesc& l : mScene.lights) {
            glm::dvec3 L, E;
            double distance;
            incidence(l, p.positionWorld, L, E, distance);
            const double cosL = glm::dot(N, L);
            if (cosL <= 0.0 || E == glm::dvec3(0.0)) continue;
            if (l.shadow && !visible(p, L, distance)) continue;
            sum += E * cosL * rhoDt(p, cosL, rs, scale);
        }
        const double ao = p.material->ao ? p.material->ao->sample(p.uv).r : 1.0;
        sum += glm::dvec3(mScene.ambient) * ao;
        if (mEnvironment) sum += environmentIrradiance(p, N, rng);
        return sum;
    }

    // ∫ L_env(ω) V(ω) max(N·ω, 0) dω by one environment-importance sample and one cosine
    // sample, combined by the balance heuristic.
    glm::dvec3 environmentIrradiance(const SurfacePoint& p, const glm::dvec3& N,
                                     physics::Pcg32& rng) const {
        glm::dvec3 sum(0.0);
        const double u1 = rng.uniform(), u2 = rng.uniform();
        const EnvironmentSampler::Sample s = mEnvironment->sample(u1, u2);
        const double cosE = glm::dot(N, s.direction);
        if (s.pdf > 0.0 && cosE > 0.0 && visible(p, s.direction, 1e30))
            sum += s.radiance * cosE / (s.pdf + cosE / kPi);
        glm::dvec3 t, b;
        physics::basisAround(N, t, b);
        const glm::dvec3 local = physics::cosineHemisphere(rng.uniform(), rng.uniform());
        const glm::dvec3 w = glm::normalize(t * local.x + b * local.y + N * local.z);
        const double cosC = glm::dot(N, w);
        if (cosC > 0.0 && visible(p, w, 1e30))
            sum += mEnvironment->radiance(w) * cosC / (mEnvironment->pdf(w) + cosC / kPi);
        return sum;
    }

    // D(x_o) = ∫ R̂(|x_o − x_i|) pre(x_i) E(x_i) dA_i, one probe sample.
    glm::dvec3 diffusion(const SurfacePoint& x, const ProfileProbe& probe,
                         physics::Pcg32& rng) const {
        FramedPoint from;
        from.positionMm = x.positionWorld * mScene.unitsMm;
        from.normal = x.normal;
        physics::basisAround(from.normal, from.tangent, from.bitangent);
        const ProbeResult r = probe.sample(*mProbeSurfaces[x.object], from, rng);
        if (!r.found || r.weight == glm::dvec3(0.0)) return glm::dvec3(0.0);
        const SurfacePoint xi = pointAtMm(x.object, r.other.triangle, r.other.positionMm);
        const glm::dvec3 pre = albedoPower(albedo(xi), double(xi.material->desc.mix));
        return r.weight * pre * irradiance(xi, rng);
    }

    // Volume mode's D(x_o): one walk from x_o into the medium for all three channels
    // (walkSpectral), scoring pre(x_i) E(x_i) where it leaves, weighted by the start's
    // coupling and each channel's walk weight.
    glm::dvec3 volumeDiffusion(const SurfacePoint& x, const MeshBoundary& boundary,
                               const MaterialState& st, const glm::dvec3& V,
                               physics::Pcg32& rng) const {
        const glm::dvec3 n = boundary.outwardNormal(x.triangle);
        if (glm::dot(n, V) <= 0.0) return glm::dvec3(0.0);  // seen from inside
        glm::dvec3 t, b;
        physics::basisAround(n, t, b);
        const glm::dvec3 local = physics::cosineHemisphere(rng.uniform(), rng.uniform());
        const glm::dvec3 inward = -glm::normalize(t * local.x + b * local.y + n * local.z);
        const double weight =
            (1.0 - fresnelDielectric(local.z, 1.0 / st.medium->ior)) / st.coupling;
        if (weight <= 0.0) return glm::dvec3(0.0);
        const SpectralWalkResult w =
            walkSpectral(boundary, *st.medium, x.positionWorld * mScene.unitsMm, inward, rng);
        if (w.end != WalkEnd::Escaped || w.weight == glm::dvec3(0.0)) return glm::dvec3(0.0);
        const SurfacePoint xi = pointAtMm(x.object, w.triangle, w.positionMm);
        const glm::dvec3 pre = albedoPower(albedo(xi), double(xi.material->desc.mix));
        return weight * st.scale * w.weight * pre * irradiance(xi, rng);
    }

    glm::dvec3 shade(SurfacePoint x, const glm::dvec3& V, physics::Pcg32& rng) const {
        glm::dvec3 N = x.shadingNormal;
        if (glm::dot(x.normal, V) < 0.0) N = -N;  // back faces seen through open meshes
        const MaterialState& st = state(x.material);
        const glm::dvec3 a = albedo(x);
        const double rs = rhoS(x), scale = roughnessScale(x);
        glm::dvec3 diffuse;
        if (const MeshBoundary* volume = mVolumes.empty() ? nullptr : mVolumes[x.object].get()) {
            diffuse = albedoPower(a, 1.0 - double(x.material->desc.mix)) *
                      volumeDiffusion(x, *volume, st, V, rng);
        } else if (st.probe) {
            diffuse =
                albedoPower(a, 1.0 - double(x.material->desc.mix)) * diffusion(x, *st.probe, rng);
        } else {
            SurfacePoint front = x;
            front.shadingNormal = N;
            diffuse = irradiance(front, rng) * a;
        }
        diffuse *= rhoDt(x, std::max(glm::dot(N, V), 0.0), rs, scale);

        glm::dvec3 specular(0.0);
        if (x.material->desc.specular.model != SpecularModel::None && rs > 0.0) {
            for (const LightDesc& l : mScene.lights) {
                glm::dvec3 L, E;
                double distance;
                incidence(l, x.positionWorld, L, E, distance);
                const double cosL = glm::dot(N, L);
                if (cosL <= 0.0 || E == glm::dvec3(0.0)) continue;
                const double f = specularBrdf(x, N, V, L, scale);
                if (f <= 0.0) continue;
                if (l.shadow && !visible(x, L, distance)) continue;
                specular += E * rs * cosL * f;
            }
        }
        switch (mOptions.component) {
            case ReferenceOptions::Component::Diffuse:
                return diffuse;
            case ReferenceOptions::Component::Specular:
                return specular;
            case ReferenceOptions::Component::R:
                return glm::dvec3((diffuse + specular).r);
            case ReferenceOptions::Component::G:
                return glm::dvec3((diffuse + specular).g);
            case ReferenceOptions::Component::B:
                return glm::dvec3((diffuse + specular).b);
            case ReferenceOptions::Component::Final:
                break;
        }
        return diffuse + specular;
    }

    const Scene& mScene;
    std::span<const ReferenceObject> mObjects;
    const ReferenceOptions& mOptions;
    const std::vector<float>* mRhoDtTable = nullptr;
    std::unique_ptr<raycast::TriangleScene> mWorld;
    std::vector<uint32_t> mFirstTriangle;  // per object, and the total at the end
    std::vector<std::unique_ptr<ProbeSurface>> mProbeSurfaces;
    std::map<const ReferenceMaterial*, MaterialState> mMaterials;
    std::vector<std::unique_ptr<MeshBoundary>> mVolumes;  // per object; null: not walked
    std::unique_ptr<EnvironmentSampler> mEnvironment;
    double mEpsilon = 1e-6;
    glm::dvec3 mEye{0.0}, mForward{0.0, 0.0, -1.0}, mRight{1.0, 0.0, 0.0}, mUp{0.0, 1.0, 0.0};
    double mAspect = 1.0, mHalfHeight = 1.0;
};

}  // namespace

std::optional<ImageF> renderReference(const Scene& scene, std::span<const ReferenceObject> objects,
                                      const ReferenceOptions& options) {
    const int width = scene.render.width, height = scene.render.height;
    if (width < 1 || height < 1) throw Error("render size {}x{} is empty", width, height);
    if (objects.empty())
        throw Error(
            "scene has no objects to render (add one to objects[], e.g. --set "
            "objects.0.mesh=builtin:sphere --set objects.0.material=NAME)");
    if (options.samplesPerPixel < 1)
        throw Error("samples per pixel must be at least 1, not {}", options.samplesPerPixel);
    const Tracer tracer(scene, objects, options);

    ImageF image;
    image.width = width;
    image.height = height;
    image.channels = 4;
    image.pixels.assign(image.expectedSize(), 1.0f);
    const int tile = std::max(options.tileSize, 1);
    const int tilesX = (width + tile - 1) / tile, tilesY = (height + tile - 1) / tile;
    const int tiles = tilesX * tilesY;
    std::atomic<int> nextTile{0};
    std::atomic<bool> failed{false};
    int done = 0;
    std::mutex progressMutex;
    std::exception_ptr error;
    auto cancelled = [&] { return failed.load() || (options.cancel && options.cancel->load()); };
    auto work = [&] {
        try {
            for (int t = nextTile++; t < tiles && !cancelled(); t = nextTile++) {
                const int x0 = (t % tilesX) * tile, y0 = (t / tilesX) * tile;
                for (int y = y0; y < std::min(y0 + tile, height) && !cancelled(); ++y)
                    for (int x = x0; x < std::min(x0 + tile, width); ++x) {
                        const uint64_t pixel = uint64_t(y) * uint64_t(width) + uint64_t(x);
                        physics::Pcg32 rng = physics::streamFor(options.seed, pixel);
                        glm::dvec3 sum(0.0);
                        for (int s = 0; s < options.samplesPerPixel; ++s) {
                            // A pixel of many samples may take seconds: look every 64.
                            if ((s & 63) == 63 && cancelled()) break;
                            sum += tracer.pixelSample(x, y, rng);
                        }
                        sum /= double(options.samplesPerPixel);
                        float* out = &image.pixels[size_t(pixel) * 4];
                        out[0] = float(sum.r);
                        out[1] = float(sum.g);
                        out[2] = float(sum.b);
                    }
                if (cancelled()) break;
                std::lock_guard<std::mutex> lock(progressMutex);
                ++done;
                if (options.progress) options.progress(done, tiles);
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(progressMutex);
            if (!error) error = std::current_exception();
            failed = true;
        }
    };
    int threads = options.threads > 0 ? options.threads
                                      : int(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min(threads, tiles);
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
    tracer.finish();
    if (options.cancel && options.cancel->load() && done < tiles) return std::nullopt;
    return image;
}

}  // namespace dermis::reference
