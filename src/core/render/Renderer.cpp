#include "dermis/render/Renderer.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "dermis/asset/Curvature.h"
#include "dermis/base/Error.h"
#include "dermis/physics/SphericalHarmonics.h"
#include "dermis/render/resources/Camera.h"
#include "dermis/scene/SceneLoader.h"

namespace dermis {

Renderer::Renderer(const Scene& scene, const gl::ShaderLibrary& library)
    : Renderer(scene, SceneAssets{}, library) {}

Renderer::Renderer(const Scene& scene, SceneAssets assets, const gl::ShaderLibrary& library)
    : mScene(scene),
      mAssets(std::move(assets)),
      mLibrary(library),
      mTables(LookupTables::compute()),
      mShadowPass(library),
      mStretchPass(library),
      mIrradiancePass(library),
      mSeamDilatePass(library),
      mBlurChain(library),
      mCompositePass(library),
      mOutputPass(library),
      mDeformPass(library),
      mVisibility(library) {
    apply(scene::ChangeSet::everything());
}

void Renderer::loadEnvironment() {
    mEnvironmentSh = {};
    if (mScene.environment.empty()) return;
    const ImageF& map = mAssets.environments.at(mScene.environment);
    // RGB, or RGBA with the alpha unused; a grey map (Y, or Y and A: OpenEXR) lights in
    // grey. The one place that handles the channel count (SceneAssets keeps the file's).
    std::vector<float> rgb(size_t(map.width) * map.height * 3);
    for (size_t i = 0; i < size_t(map.width) * map.height; ++i)
        for (int c = 0; c < 3; ++c)
            rgb[i * 3 + c] = map.pixels[i * map.channels + (map.channels >= 3 ? c : 0)];
    const auto sh = physics::projectEquirect(rgb, map.width, map.height,
                                             {.rotationYDeg = mScene.environmentRotationDeg},
                                             mScene.environment);
    mEnvironmentSh = physics::shaderCoefficients(sh);
    for (auto& k : mEnvironmentSh) k *= mScene.environmentIntensity;
}

void Renderer::uploadScene() {
    loadEnvironment();
    mGpu = GpuScene::upload(mScene, mAssets);
    resolveDeformations();
    mScreen.allocate(mScene.render.width, mScene.render.height, mScene.render.gamma,
                     mScene.render.msaa);
    mOutputPass.prepare(mScreen.samples);
    allocateUvTargets();
}

UvPlan Renderer::planFor(const GpuObject& obj, int sizeTexels) const {
    return planUvLevels(mScene.materials.at(obj.material).profile.gaussians(),
                        obj.uvTexelsPerUnit * sizeTexels / mScene.unitsMm);
}

void Renderer::checkView() const {
    if (mScene.render.method == RenderMethod::PreIntegrated &&
        (mView.isUvSpace() || mView.kind == View::Kind::Transmission ||
         mView.kind == View::Kind::Thickness))
        throw Error(
            "render.view: '{}' is a view of texture-space diffusion{}; render.method "
            "\"pre-integrated\" has {} (set render.method \"texture-space\")",
            mView.name(), mView.isUvSpace() ? " (a UV-space texture)" : "",
            mView.isUvSpace() ? "no UV-space passes" : "no transmission through thin parts");
    if (mView.kind == View::Kind::Transmission || mView.kind == View::Kind::Thickness) {
        const bool anyShadowed = std::any_of(mScene.lights.begin(), mScene.lights.end(),
                                             [](const LightDesc& l) { return l.shadow; });
        if (!mScene.render.transmission)
            throw Error("render.view: '{}' needs render.transmission true", mView.name());
        if (!anyShadowed)
            throw Error(
                "render.view: '{}' shows light through thin parts from shadowed lights; no "
                "light in this scene has shadow true",
                mView.name());
        return;
    }
    if (!mView.isUvSpace()) return;
    // UV-space views show the full-resolution targets (render() uses LOD 0 for them).
    const UvTargets* uv = mUv.empty() || mUv[0].lods.empty() ? nullptr : mUv[0].lods[0].get();
    if (!uv)
        throw Error(
            "render.view: '{}' shows a UV-space texture of the first object, whose profile is "
            "\"none\"",
            mView.name());
    const int levels = uv->plan.levelCount();
    if (mView.irradianceLevel() >= levels)
        throw Error(
            "render.view: blur:{} does not exist; the first object's profile has levels 0..{} "
            "(blur:1 to blur:{})",
            mView.level, levels - 1, levels - 1);
}

void Renderer::allocateUvTargets() {
    const auto start = std::chrono::steady_clock::now();
    const bool dilate = mScene.render.seams == SeamMode::Dilate;
    checkTextureSize(mScene.render.irradianceSize, "render.irradiance_size");
    // Plans first (CPU only), so the memory budget and the view are checked before any
    // allocation.
    // render.lod: the halvings of irradiance_size down to kMinLodTexels, each with its own
    // plan (fewer levels where more terms fall below half a texel) and stretch chain.
    std::vector<int> lodSizes{mScene.render.irradianceSize};
    while (mScene.render.lod && int(lodSizes.size()) <= kMaxLodHalvings &&
           lodSizes.back() / 2 >= kMinLodTexels)
        lodSizes.push_back(lodSizes.back() / 2);
    std::vector<std::vector<UvPlan>> plans;  // per object, per LOD; empty for profile "none"
    uint64_t bytes = 0;
    int diffusing = 0;
    const bool textureSpace = mScene.render.method == RenderMethod::TextureSpace;
    for (const auto& obj : mGpu.objects) {
        plans.emplace_back();
        // Only texture-space diffusion has UV-space targets.
        if (!textureSpace || planFor(obj, lodSizes[0]).levelCount() == 0) continue;
        ++diffusing;
        for (int size : lodSizes) {
            plans.back().push_back(planFor(obj, size));
            bytes += UvTargets::bytesFor(size, plans.back().back().levelCount(), dilate);
        }
    }
    if (bytes > kMaxUvTargetBytes)
        throw Error(
            "render.irradiance_size: {} diffusing objects at {}² need {:.1f} GiB of UV-space "
            "targets, over "
            "the {} GiB budget; lower render.irradiance_size or give fewer objects a profile",
            diffusing, mScene.render.irradianceSize, double(bytes) / double(1u << 30),
            kMaxUvTargetBytes >> 30);
    mUv.clear();
    mUvTargetBytes = bytes;
    for (size_t i = 0; i < mGpu.objects.size(); ++i) {
        ObjectUv& o = mUv.emplace_back();
        for (size_t k = 0; k < plans[i].size(); ++k) {
            auto t = std::make_unique<UvTargets>();
            t->allocate(lodSizes[k], plans[i][k], dilate);
            o.lods.push_back(std::move(t));
        }
    }
    if (glGetError() == GL_OUT_OF_MEMORY)
        throw Error(
            "render.irradiance_size: the GL implementation ran out of memory allocating {:.1f} GiB "
            "of "
            "UV-space targets",
            double(bytes) / double(1u << 30));
    checkView();
    preparePreIntegrated();
    // Once per layout (deforming meshes posed first): coverage, stretch level 0 (dilated past
    // the borders with seams = "dilate") and the blurred stretch chain (technique §3.4).
    {
        const PassScope pass(nullptr, PassId::Deform);
        deformObjects(Deform::All);
    }
    {
        const PassScope pass(nullptr, PassId::Stretch);
        for (size_t i = 0; i < mGpu.objects.size(); ++i)
            for (size_t k = 0; k < mUv[i].lods.size(); ++k)
                runStretchChain(i, int(k), StretchChain::Layout);
    }
    glFinish();
    mLayoutMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void Renderer::preparePreIntegrated() {
    mPreIntegrated.clear();
    if (mScene.render.method != RenderMethod::PreIntegrated) return;
    mCompositePass.prepare(RenderMethod::PreIntegrated);
    for (size_t i = 0; i < mGpu.objects.size(); ++i) {
        GpuObject& obj = mGpu.objects[i];
        const physics::GaussianSum profile = mScene.materials.at(obj.material).profile.gaussians();
        if (profile.terms.empty()) continue;
        if (!mPreIntegrated.contains(obj.material))
            mPreIntegrated.emplace(obj.material, PreIntegratedTables::bake(profile, obj.material));
        if (!obj.mesh.curvature)
            // The model's linear part: translation cannot change curvature, and far from the
            // origin float world positions would no longer weld at the seams.
            obj.mesh.attachCurvature(vertexMeanCurvature(mAssets.meshes.at(mScene.objects[i].mesh),
                                                         glm::mat4(glm::mat3(obj.model))));
    }
}

void Renderer::setScene(const Scene& scene) {
    setScene(scene, SceneAssets{});
}

void Renderer::setScene(const Scene& scene, SceneAssets extraAssets) {
    for (auto& [k, v] : extraAssets.meshes) mAssets.meshes.insert_or_assign(k, std::move(v));
    for (auto& [k, v] : extraAssets.images) mAssets.images.insert_or_assign(k, std::move(v));
    for (auto& [k, v] : extraAssets.environments)
        mAssets.environments.insert_or_assign(k, std::move(v));
    const scene::ChangeSet changes = scene::changesBetween(mScene, scene);
    Scene old = std::move(mScene);
    mScene = scene;
    try {
        apply(changes);
    } catch (...) {
        // Back to the previous scene, so the renderer keeps rendering what it rendered.
        mScene = std::move(old);
        try {
            apply(scene::ChangeSet::everything());
        } catch (...) {
        }
        throw;
    }
}

bool Renderer::isViewOnlyChange(const Scene& a, const Scene& b) {
    return scene::changesBetween(a, b).viewOnly();
}

void Renderer::apply(const scene::ChangeSet& changes) {
    // What each key invalidates comes from the key table (dermis/scene/ChangeSet.h).
    // Anything but a view-only change (or an error below, which restores the previous
    // scene with a full apply) re-runs the view-independent passes.
    using scene::Invalidates;
    const bool viewOnly = changes.viewOnly();
    mUvDirty = mUvDirty || !viewOnly;
    std::string why;
    const auto view = parseView(mScene.render.view, &why);
    if (!view) throw Error("render.view: {}", why);
    if (mScene.objects.empty())
        throw Error(
            "scene has no objects to render (add one to objects[], e.g. --set "
            "objects.0.mesh=builtin:sphere --set objects.0.material=NAME)");
    completeSceneAssets(mScene, mAssets);
    mView = *view;
    checkTextureSize(mScene.render.shadowSize, "render.shadow_size");
    const int shadowed = static_cast<int>(std::count_if(
        mScene.lights.begin(), mScene.lights.end(), [](const LightDesc& l) { return l.shadow; }));
    // Translucent shadow maps only where they are drawn (texture-space diffusion).
    const bool translucentMaps =
        mScene.render.transmission && mScene.render.method == RenderMethod::TextureSpace;
    const uint64_t shadowBytes =
        ShadowTargets::bytesFor(mScene.render.shadowSize, shadowed, translucentMaps);
    if (shadowed > 0 && shadowBytes > kMaxShadowTargetBytes)
        throw Error(
            "render.shadow_size: {} shadowed lights at {}² need {:.1f} GiB of shadow{} maps, over "
            "the {} GiB budget; lower render.shadow_size or shadow fewer lights",
            shadowed, mScene.render.shadowSize, double(shadowBytes) / double(1u << 30),
            translucentMaps ? " and translucent shadow" : "", kMaxShadowTargetBytes >> 30);
    const Scene& scene = mScene;
    if (changes.has(Invalidates::Upload)) {
        uploadScene();
        return;
    }
    // A view-only change leaves every object's animation, pose and morph weights as they
    // were: no need to re-pose the rigs (16 CPU deformations each for the bounds) per orbit.
    bool deformChanged = false;
    if (!viewOnly) {
        const std::vector<ObjectDeformation> oldDeform = mDeform;
        resolveDeformations();
        deformChanged = oldDeform != mDeform;
    }
    if (changes.has(Invalidates::Environment)) loadEnvironment();
    if (changes.has(Invalidates::Screen)) {
        mScreen.allocate(scene.render.width, scene.render.height, scene.render.gamma,
                         scene.render.msaa);
        mOutputPass.prepare(mScreen.samples);
    }
    // A profile's terms change the layout of the objects that use it only.
    bool uvChanged = any(changes.scene & Invalidates::Layout);
    for (const auto& obj : mGpu.objects)
        uvChanged = uvChanged || any(changes.material(obj.material) & Invalidates::Layout);
    if (uvChanged) {
        allocateUvTargets();
    } else {
        checkView();
        if (deformChanged) {
            {
                const PassScope pass(nullptr, PassId::Deform);
                deformObjects(Deform::All);
            }
            const PassScope pass(nullptr, PassId::Stretch);
            for (size_t i = 0; i < mGpu.objects.size(); ++i)
                if (mDeform[i].rig && !mStretchFrozen)
                    for (size_t k = 0; k < mUv[i].lods.size(); ++k)
                        runStretchChain(i, int(k), StretchChain::Layout);
        }
    }
}

// ---- deforming meshes (docs/architecture.md, "Deforming meshes") ------------------------

namespace {

// A rig or morph can wreck a mesh that loaded fine: zero inverse-bind matrices collapse it
// to a point, a morph weight of 3e38 throws it past float range. Found here (setScene),
// with what happened, instead of as "covers no texel of its UV space" or a black image.
void checkPosedExtent(const ObjectDesc& object, const Mesh& rest, glm::vec3 lo, glm::vec3 hi,
                      size_t index) {
    const glm::vec3 restExtent = rest.boundsMax - rest.boundsMin;
    const float restSize = std::max({restExtent.x, restExtent.y, restExtent.z});
    const glm::vec3 extent = hi - lo;
    const float size = std::max({extent.x, extent.y, extent.z});
    const bool finite = std::isfinite(lo.x) && std::isfinite(lo.y) && std::isfinite(lo.z) &&
                        std::isfinite(hi.x) && std::isfinite(hi.y) && std::isfinite(hi.z);
    // 1e18 scene units: past that a camera's matrices overflow float on the way to clip space.
    if (!finite || size > 1e18f || std::max(glm::length(lo), glm::length(hi)) > 1e18f)
        throw Error(
            "objects[{}] ({}): posed by its skin, morphs or animation the mesh reaches beyond "
            "float range (bounds {} to {}); a joint transform or morph weight is out of range",
            index, object.mesh, fmt::format("[{}, {}, {}]", lo.x, lo.y, lo.z),
            fmt::format("[{}, {}, {}]", hi.x, hi.y, hi.z));
    if (restSize > 0.0f && size <= 1e-6f * restSize)
        throw Error(
            "objects[{}] ({}): posed by its skin, morphs or animation the mesh collapses to a "
            "point (extent {} of its rest extent {}); e.g. inverse-bind matrices of zeros",
            index, object.mesh, size, restSize);
}

}  // namespace

void Renderer::resolveDeformations() {
    mDeform.clear();
    bool first = true;
    for (size_t i = 0; i < mGpu.objects.size(); ++i) {
        GpuObject& g = mGpu.objects[i];
        const GpuDeform& gd = g.mesh.deform;
        mDeform.push_back(resolveDeformation(mScene.objects[i], gd.rig.get(), i));
        if (gd.rig) {
            // The frame's fits (camera, shadows) use the posed mesh's bounds over its clip.
            glm::vec3 lo, hi;
            deformedBounds(*gd.rest, mDeform.back(), 16, lo, hi);
            checkPosedExtent(mScene.objects[i], *gd.rest, lo, hi, i);
            g.boundsMinWorld = glm::vec3(1e30f);
            g.boundsMaxWorld = glm::vec3(-1e30f);
            for (int c = 0; c < 8; ++c) {
                const glm::vec3 corner{(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y,
                                       (c & 4) ? hi.z : lo.z};
                const glm::vec3 w = glm::vec3(g.model * glm::vec4(corner, 1.0f));
                g.boundsMinWorld = glm::min(g.boundsMinWorld, w);
                g.boundsMaxWorld = glm::max(g.boundsMaxWorld, w);
            }
        }
        mGpu.boundsMinWorld =
            first ? g.boundsMinWorld : glm::min(mGpu.boundsMinWorld, g.boundsMinWorld);
        mGpu.boundsMaxWorld =
            first ? g.boundsMaxWorld : glm::max(mGpu.boundsMaxWorld, g.boundsMaxWorld);
        first = false;
    }
}

void Renderer::deformObjects(Deform which) {
    for (size_t i = 0; i < mGpu.objects.size(); ++i) {
        const ObjectDeformation& d = mDeform[i];
        if (!d.rig || (which == Deform::AnimatedOnly && !d.animated())) continue;
        mDeformPass.run(mGpu.objects[i].mesh, frameAt(d, mTime));
    }
    mDeformedTime = mTime;
}

void Renderer::runStretchChain(size_t i, int lod, StretchChain kind) {
    const bool layout = kind == StretchChain::Layout;
    if (mUv[i].lods.empty()) return;
    UvTargets* uv = mUv[i].lods.at(lod).get();
    uv->layout.stretchStale = false;
    const bool dilate = mScene.render.seams == SeamMode::Dilate;
    const StretchPass::LayoutReadback readback = mStretchPass.run(
        {.object = mGpu.objects[i],
         .unitsMm = mScene.unitsMm,
         .plan = uv->plan,
         .seams = dilate ? StretchPass::Seams::Dilated : StretchPass::Seams::AsDrawn,
         .redraw = layout ? StretchPass::Redraw::Layout : StretchPass::Redraw::Level0Only},
        uv->layout);
    if (dilate) mSeamDilatePass.run(uv->layout.stretchScratch, uv->layout, uv->layout.stretchFb[0]);
    mBlurChain.runStretchChain(
        uv->plan,
        dilate ? BlurChainPass::OutsideCharts::Filled : BlurChainPass::OutsideCharts::Rejected,
        uv->layout);
    if (!layout) {
        // A deforming mesh's per-frame chain takes the masked kernel everywhere rather than
        // read its stretch back every frame; its culling reach stays the layout's.
        uv->layout.interiorPasses = 0;
        return;
    }
    // Per layout, from the stretch pass's readback: the culling's per-tile reach of the blur
    // chain and the chain's interior split (which also needs the blurred stretch levels).
    prepareCullTiles(uv->plan, uv->sizeTexels, readback.coverage, readback.stretch, uv->cull);
    mBlurChain.prepareInterior(uv->plan, readback.coverage, uv->layout, uv->cull);
}

const UvTargets* Renderer::uvTargets(size_t object) const {
    return object < mUv.size() ? mUv[object].current() : nullptr;
}

std::vector<const UvTargets*> Renderer::uvLods(size_t object) const {
    std::vector<const UvTargets*> out;
    if (object < mUv.size())
        for (const auto& t : mUv[object].lods) out.push_back(t.get());
    return out;
}

CameraMatrices Renderer::frameCamera() const {
    const float aspect = float(mScene.render.width) / float(mScene.render.height);
    return cameraMatrices(mScene.camera, aspect, mGpu.boundsMinWorld, mGpu.boundsMaxWorld);
}

FrameObject Renderer::frameObject(size_t i) const {
    const ObjectUv& o = mUv.at(i);
    const GpuObject& g = mGpu.objects.at(i);
    FrameObject f;
    for (const auto& t : o.lods) {
        f.lodSizes.push_back(t->sizeTexels);
        f.lodStretchStale.push_back(t->layout.stretchStale);
    }
    f.activeLod = o.active;
    f.animated = mDeform.at(i).animated();
    f.boundsMinWorld = g.boundsMinWorld;
    f.boundsMaxWorld = g.boundsMaxWorld;
    f.uvTexelsPerUnit = g.uvTexelsPerUnit;
    return f;
}

int Renderer::chooseLod(size_t i, const CameraDesc& camera) const {
    return dermis::chooseLod(frameObject(i), camera, mScene.render);
}

Renderer::CullStats Renderer::cullStats(size_t object) const {
    CullStats s;
    const ObjectUv& o = mUv.at(object);
    const UvTargets* t = o.current();
    if (!t) return s;
    s.lodSizeTexels = t->sizeTexels;
    if (o.shadedFraction < 0.0)
        o.shadedFraction = t->cull.computedAll ? 1.0 : VisibilityPass::shadedFraction(t->cull);
    s.shadedFraction = o.shadedFraction;
    return s;
}

void Renderer::render(PassTimer* timer) {
    if (timer) timer->newFrame();
    const RenderDesc& render = mScene.render;
    const CameraMatrices camera = frameCamera();
    const bool uvView = mView.isUvSpace();
    std::vector<FrameObject> objects;
    for (size_t i = 0; i < mGpu.objects.size(); ++i) objects.push_back(frameObject(i));
    const FramePlan plan = planFrame(objects, {.camera = &mScene.camera,
                                               .render = &render,
                                               .uvView = uvView,
                                               .uvDirty = mUvDirty,
                                               .timeChanged = mTime != mDeformedTime,
                                               .stretchFrozen = mStretchFrozen});

    // 0 Deforming meshes at the scene time, and their stretch chains (technique §1.2): the LOD in
    // use now; the others are redone when a later frame picks them.
    if (plan.deform) {
        {
            const PassScope pass(timer, PassId::Deform);
            deformObjects(Deform::AnimatedOnly);
        }
        if (plan.deformStretch) {
            const PassScope pass(timer, PassId::Stretch);
            for (size_t i = 0; i < mGpu.objects.size(); ++i) {
                if (!plan.objects[i].deformStretch) continue;
                for (auto& set : mUv[i].lods) set->layout.stretchStale = true;
                runStretchChain(i, plan.objects[i].lod, StretchChain::PerFrame);
            }
        }
    }
    mUvDirty = plan.uvDirty;

    // 1 Shadows.
    FrameLighting lighting;
    lighting.scene = &mScene;
    lighting.environmentSh = &mEnvironmentSh;
    const int shadowed = static_cast<int>(std::count_if(
        mScene.lights.begin(), mScene.lights.end(), [](const LightDesc& l) { return l.shadow; }));
    // Light through thin parts is a texture-space diffusion feature (technique §6).
    const bool transmission = render.transmission && render.method == RenderMethod::TextureSpace;
    if (shadowed > 0) {
        if (plan.uvDirty) {
            // With the translucent shadow maps when transmission is on.
            const PassScope pass(timer, PassId::Shadow);
            mShadows.ensure(render.shadowSize, shadowed, transmission);
            mShadowViews = mShadowPass.run(mScene, mGpu, mShadows);
        }
        lighting.shadows = mShadowViews;
        lighting.shadowMaps = &mShadows.maps;
        if (transmission) {
            lighting.translucent = &mShadows.translucent;
            lighting.exits = &mShadows.exits;
        }
    }

    // LOD: the plan's resolution per object (a new one reruns its levels), and a stretch
    // chain a deforming mesh left stale there.
    std::vector<char> runObject(mGpu.objects.size(), 0);
    for (size_t i = 0; i < mGpu.objects.size(); ++i) {
        const ObjectPlan& p = plan.objects[i];
        runObject[i] = p.runUv ? 1 : 0;
        if (mUv[i].lods.empty()) continue;
        mUv[i].active = p.lod;
        if (p.staleStretch) {
            const PassScope pass(timer, PassId::Stretch);
            runStretchChain(i, p.lod, StretchChain::PerFrame);
        }
    }

    // Texture-space culling: the tiles this view reads. After a view-only change an object
    // whose levels already hold every needed tile runs nothing in UV space; one that lacks
    // some computes the union, widened by a guard band, so an orbit soon runs without UV work.
    auto transmits = [&](size_t i) {
        const MaterialDesc& m = mScene.materials.at(mGpu.objects[i].material);
        const UvTargets* uv = mUv[i].current();
        return uv && lighting.translucent && m.transmission > 0.0f &&
               !uv->plan.transmitTerms.empty();
    };
    if (plan.cull) {
        const PassScope pass(timer, PassId::Visibility);
        mVisibility.depthPrepass(mGpu, camera, mScreen);
        for (size_t i = 0; i < mGpu.objects.size(); ++i) {
            UvTargets* uv = mUv[i].current();
            if (!uv || !plan.objects[i].cull) continue;
            mVisibility.mark({.object = mGpu.objects[i],
                              .objectId = int(i + 1),
                              .lighting = lighting,
                              .camera = camera,
                              .transmits = transmits(i),
                              .layout = uv->layout,
                              .screen = mScreen},
                             uv->cull);
            mVisibility.dilate(VisibilityPass::Needed::MarksOnly, uv->cull);
        }
        for (size_t i = 0; i < mGpu.objects.size(); ++i) {
            UvTargets* uv = mUv[i].current();
            if (!uv || !plan.objects[i].cull || runObject[i] || uv->cull.computedAll) continue;
            if (mVisibility.missingTiles(uv->cull) == 0) continue;
            runObject[i] = 1;
            // With a guard band of 1/16 of the texture, so the next few frames of a camera
            // move find their tiles computed.
            mVisibility.dilate(VisibilityPass::Needed::WithComputed, uv->cull,
                               std::max(2, uv->cull.tilesPerSide / 16));
        }
    }

    // 2–3 Texture-space diffusion per object.
    std::vector<CompositePass::ObjectInputs> inputs;
    for (size_t i = 0; i < mGpu.objects.size(); ++i) {
        const GpuObject& obj = mGpu.objects[i];
        const MaterialDesc& material = mScene.materials.at(obj.material);
        const GpuMaterial& gpuMaterial = mGpu.materials.at(obj.material);
        CompositePass::ObjectInputs in{&obj, &gpuMaterial, &material, nullptr};
        if (auto t = mPreIntegrated.find(obj.material); t != mPreIntegrated.end())
            in.preIntegrated = &t->second;
        if (UvTargets* uv = mUv[i].current()) {
            in.uv = uv;
            inputs.push_back(in);
            if (!runObject[i]) continue;  // its levels of an earlier frame still hold
            mUv[i].shadedFraction = -1.0;
            // Clear colour for seams = "clear-color": a typical lit-skin value, the mean
            // albedo^mix under half the directional light plus the ambient (technique §3.5 option
            // 1).
            glm::vec3 typical = mScene.ambient;
            for (const auto& l : mScene.lights)
                if (l.type == LightType::Directional) typical += 0.5f * l.color * l.intensity;
            const glm::vec3 clear =
                typical * glm::pow(gpuMaterial.meanAlbedo, glm::vec3(material.mix));
            if (plan.objects[i].cull)
                mVisibility.writeStencil(uv->cull);
            else
                mVisibility.writeStencilAll(uv->cull);
            const ScopedCullStencil stencil;
            {
                const PassScope pass(timer, PassId::Irradiance);
                mIrradiancePass.run({.object = obj,
                                     .objectId = static_cast<int>(i + 1),
                                     .gpuMaterial = gpuMaterial,
                                     .material = material,
                                     .lighting = lighting,
                                     .tables = mTables,
                                     .render = render,
                                     .clearColor = clear,
                                     .plan = uv->plan,
                                     .layout = uv->layout},
                                    uv->levels);
                if (render.seams == SeamMode::Dilate)
                    mSeamDilatePass.run(uv->levels.irradianceRaw, uv->layout,
                                        uv->levels.irradianceFb[0]);
            }
            {
                const PassScope pass(timer, PassId::BlurChain);
                mBlurChain.runIrradianceChain(uv->plan, uv->layout, render, uv->levels);
            }
            continue;
        }
        inputs.push_back(in);
    }
    mUvDirty = false;

    // 4 Composite (or a UV-space texture for the intermediate views; checkView made sure
    // it exists).
    {
        const PassScope pass(timer, PassId::Composite);
        if (plan.uvView) {
            const UvTargets& uv = *mUv[0].lods[0];
            if (mView.kind == View::Kind::Stretch) {
                // Raw texels/mm in the EXR; scaled so the mean shows mid-grey in the PNG.
                const float s = 0.18f / std::max(0.5f * (uv.layout.meanStretchTexelsPerMm.x +
                                                         uv.layout.meanStretchTexelsPerMm.y),
                                                 1e-6f);
                mOutputPass.showTexture(uv.layout.stretch[0], glm::vec4(s, s, 0, 1), mScreen);
            } else {
                mOutputPass.showTexture(uv.levels.irradiance[mView.irradianceLevel()],
                                        glm::vec4(1.0f), mScreen);
            }
        } else {
            static constexpr CompositeView kViews[] = {CompositeView::Final,
                                                       CompositeView::Diffuse,
                                                       CompositeView::Specular,
                                                       CompositeView::R,
                                                       CompositeView::G,
                                                       CompositeView::B,
                                                       CompositeView::Transmission,
                                                       CompositeView::Thickness};
            static_assert(int(View::Kind::Thickness) == 7 && int(View::Kind::Irradiance) == 8);
            mCompositePass.run(inputs, camera, lighting, mTables, render,
                               kViews[static_cast<int>(mView.kind)], mScreen);
        }
    }

    // 5 Output.
    {
        const PassScope pass(timer, PassId::Output);
        mOutputPass.run(
            render, mScreen,
            plan.uvView ? OutputPass::Source::Resolved : OutputPass::Source::CompositeSamples);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image8 Renderer::readOutput8() const {
    Image8 img;
    img.width = mScreen.width;
    img.height = mScreen.height;
    img.channels = 4;
    std::vector<uint8_t> gl(size_t(img.width) * img.height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    // glGetTextureImage returns an sRGB texture's stored (encoded) bytes.
    glGetTextureImage(mScreen.output.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      static_cast<GLsizei>(gl.size()), gl.data());
    img.pixels.resize(gl.size());
    const size_t row = size_t(img.width) * 4;
    for (int y = 0; y < img.height; ++y)
        std::copy_n(&gl[size_t(img.height - 1 - y) * row], row, &img.pixels[size_t(y) * row]);
    return img;
}

ImageF Renderer::readRadiance() const {
    ImageF img;
    img.width = mScreen.width;
    img.height = mScreen.height;
    img.channels = 4;
    const std::vector<float> gl = mScreen.hdr.readFloat(4);
    img.pixels.resize(gl.size());
    const size_t row = size_t(img.width) * 4;
    for (int y = 0; y < img.height; ++y)
        std::copy_n(&gl[size_t(img.height - 1 - y) * row], row, &img.pixels[size_t(y) * row]);
    return img;
}

}  // namespace dermis
