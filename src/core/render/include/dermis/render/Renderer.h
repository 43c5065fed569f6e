#pragma once
// The frame, top to bottom (docs/architecture.md). The renderer orders the passes and
// owns the targets between them; passes do not call each other.
//   set up (setScene)   assets uploaded; per diffusing object its level plan, UV targets,
//                       deforming meshes posed (DeformPass), and, once per layout:
//                       StretchPass → [SeamDilatePass] → BlurChainPass::runStretchChain
//                       (coverage, stretch levels)
//   plan (planFrame)    CPU only, before any pass: per object its LOD, whether its stretch
//                       chain and UV-space passes rerun, whether culling applies
//                       (FramePlan.h); the passes below read it
//   0 DeformPass        animated meshes only, when the scene time changed: skinned and
//     + stretch chain   morphed vertices for every later pass, then the stretch chain again
//                       (technique §1.2: a deforming mesh's stretch is recomputed each frame)
//   1 ShadowPass        light-space depth per shadowed light; with transmission,
//     TranslucencyPass  the translucent shadow map in the same draw (light-facing point's
//                       distance, uv, normal) and the nearest exits
//     LOD               per object the UV targets' resolution from its size on screen (the
//                       plan's), and a stretch chain a deforming mesh left stale there
//     VisibilityPass    (render.culling) the UV tiles this view reads, dilated by the blur
//                       chain's reach → a stencil the irradiance and blur draws test
//   2 IrradiancePass    mesh rasterised at its UVs → irradiance level 0 (alpha: thickness)
//     SeamDilatePass    (seams = "dilate") raw irradiance pushed past the chart borders
//   3 BlurChainPass     levels 1..k, separable, stretch-corrected; the diffusion Σ w ⊙ level
//   4 CompositePass     (diffusion + light through thin parts, fetched at the TSM's uv)
//                       × post-scatter albedo + specular on screen → HDR
//   5 OutputPass        exposure / tone curve → sRGB
// Everything that can fail with the scene (assets, views, GL limits, memory, a mesh
// that covers no texel) fails in the constructor or setScene, never in render().
// The renderer needs a current OpenGL 4.5 core context and never creates one.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "dermis/asset/Image.h"
#include "dermis/gl/ShaderLibrary.h"
#include "dermis/render/Deformation.h"
#include "dermis/render/FramePlan.h"
#include "dermis/render/PassTimer.h"
#include "dermis/render/passes/BlurChainPass.h"
#include "dermis/render/passes/CompositePass.h"
#include "dermis/render/passes/DeformPass.h"
#include "dermis/render/passes/IrradiancePass.h"
#include "dermis/render/passes/OutputPass.h"
#include "dermis/render/passes/SeamDilatePass.h"
#include "dermis/render/passes/ShadowPass.h"
#include "dermis/render/passes/StretchPass.h"
#include "dermis/render/passes/VisibilityPass.h"
#include "dermis/render/resources/GpuScene.h"
#include "dermis/render/resources/ShaderUniforms.h"
#include "dermis/render/resources/Targets.h"
#include "dermis/scene/ChangeSet.h"
#include "dermis/scene/SceneAssets.h"
#include "dermis/scene/SceneDesc.h"
#include "dermis/scene/View.h"

namespace dermis {

// GPU memory the UV-space targets of all objects together may take (render.irradiance_size
// × the diffusing objects × their levels); a scene beyond it is refused before allocation.
inline constexpr uint64_t kMaxUvTargetBytes = uint64_t(4) << 30;
// GPU memory the shadow maps may take (render.shadow_size² × the shadowed lights × 4 bytes,
// + 16 bytes for the translucent shadow maps with render.transmission).
inline constexpr uint64_t kMaxShadowTargetBytes = uint64_t(4) << 30;
// render.lod: the coarsest irradiance LOD (texels per side) and how many halvings at most.
inline constexpr int kMinLodTexels = 128;
inline constexpr int kMaxLodHalvings = 3;

class Renderer {
public:
    // Loads the scene's assets from files, uploads them and builds every program (shader
    // errors throw here, never mid-frame).
    Renderer(const Scene& scene, const gl::ShaderLibrary& library);
    // As above with assets the caller already holds (meshes, images in memory, keyed by
    // the names the scene uses); whatever they lack is loaded from files.
    Renderer(const Scene& scene, SceneAssets assets, const gl::ShaderLibrary& library);
    // Takes edited settings; re-uploads or reallocates only what the change needs. On an
    // error the previous scene stays in effect.
    void setScene(const Scene& scene);
    void setScene(const Scene& scene, SceneAssets extraAssets);
    const Scene& scene() const { return mScene; }
    const SceneAssets& assets() const { return mAssets; }
    const GpuScene& gpuScene() const { return mGpu; }

    // Renders one frame into the output target. With a timer, every pass that runs is
    // timed and recorded (PassTimer::ran()). The view-independent passes (shadow,
    // irradiance, blur chain) run only when something they read changed since the last
    // frame (a new scene, a setScene that is not view-only, invalidate()); a frame after a
    // view-only change (isViewOnlyChange) runs just composite and output.
    void render(PassTimer* timer = nullptr);
    // The next render() runs every pass (bench measures full frames; shader reloads).
    void invalidate() { mUvDirty = true; }
    // Whether the next render() will run the view-independent passes.
    bool uvPassesPending() const { return mUvDirty; }

    // Scene time in seconds (objects[].animation): the next render() deforms animated meshes
    // to it and recomputes their stretch chains, when it differs from the last frame's.
    void setTime(double seconds) { mTime = seconds; }
    double time() const { return mTime; }
    // Test-only: keep deforming meshes' stretch chains as they are (stale), to show what
    // the per-frame stretch corrects.
    void setStretchFrozen(bool frozen) { mStretchFrozen = frozen; }
    // Object i's resolved deformation (rig null for a rigid object).
    const ObjectDeformation& deformation(size_t object) const { return mDeform.at(object); }

    // The last frame: sRGB-encoded 8-bit (what PNG stores) and linear radiance before
    // exposure and tone mapping (what EXR stores). Row 0 = top.
    Image8 readOutput8() const;
    ImageF readRadiance() const;
    const gl::Texture& outputTexture() const { return mScreen.output; }
    const ScreenTargets& screen() const { return mScreen; }
    // UV-space targets of object i at the LOD of the last frame (null when its profile is
    // "none").
    const UvTargets* uvTargets(size_t object) const;
    // Object i's UV targets at every LOD: [0] at render.irradiance_size, then its halvings
    // down to kMinLodTexels (only [0] with render.lod off); empty for profile "none".
    std::vector<const UvTargets*> uvLods(size_t object) const;
    // The LOD render() would choose for object i under `camera` (index into uvLods).
    int chooseLod(size_t object, const CameraDesc& camera) const;
    // Statistics of the last frame for object i: the irradiance texels per side it used and
    // the fraction of its covered texels its levels hold (shaded by the last frame that ran
    // its UV passes; 1 without culling). Reads back once per such frame.
    struct CullStats {
        int lodSizeTexels = 0;
        double shadedFraction = 1.0;
    };
    CullStats cullStats(size_t object) const;
    // CPU milliseconds the last setScene spent on per-layout work (stretch chains).
    double layoutMs() const { return mLayoutMs; }
    // GPU bytes the UV-space targets of all objects take (counted against kMaxUvTargetBytes).
    uint64_t uvTargetBytes() const { return mUvTargetBytes; }

    // True when `a` and `b` differ at most in what only the composite and output passes
    // read: the keys the key table tags View or Screen (the camera,
    // render.width/height/view/exposure/tonemap/background; scene::changesBetween). Shadow
    // maps, irradiance and its blurs are view-independent (technique §1: the irradiance is
    // gathered in texture space), so such a change needs none of them again.
    static bool isViewOnlyChange(const Scene& a, const Scene& b);

private:
    // Brings the GPU state up to mScene, redoing what `changes` invalidates.
    void apply(const scene::ChangeSet& changes);
    void uploadScene();
    void allocateUvTargets();
    // render.method "pre-integrated": each material's LUTs and each mesh's curvature (the
    // curvature once per upload).
    void preparePreIntegrated();
    void checkView() const;
    void loadEnvironment();
    UvPlan planFor(const GpuObject& object, int sizeTexels) const;
    // Deformation (Deformation.h): resolve the scene's keys against the rigs, deform to
    // mTime (all rigged objects, or only the animated ones), recompute one stretch chain
    // (StretchChain::Layout: also its coverage, nearest-covered map and mean:
    // StretchPass::run, then the culling's tile reach and the blur chain's interior split).
    void resolveDeformations();
    // All: every rigged object at mTime (a new scene or time); AnimatedOnly: those whose
    // pose changes with time (the per-frame rerun).
    enum class Deform { All, AnimatedOnly };
    void deformObjects(Deform which);
    enum class StretchChain {
        Layout,    // once per layout: also the coverage, readbacks, cull reach, interior split
        PerFrame,  // a deforming mesh's chain: the masked kernel everywhere, no readback
    };
    void runStretchChain(size_t object, int lod, StretchChain kind);
    // What planFrame needs of object i (its UV target sets, bounds, animation).
    FrameObject frameObject(size_t object) const;
    CameraMatrices frameCamera() const;

    Scene mScene;
    SceneAssets mAssets;
    View mView;
    const gl::ShaderLibrary& mLibrary;
    LookupTables mTables;
    ShadowPass mShadowPass;
    StretchPass mStretchPass;
    IrradiancePass mIrradiancePass;
    SeamDilatePass mSeamDilatePass;
    BlurChainPass mBlurChain;
    CompositePass mCompositePass;
    OutputPass mOutputPass;
    DeformPass mDeformPass;
    VisibilityPass mVisibility;
    GpuScene mGpu;
    ShadowTargets mShadows;
    std::vector<ShadowView> mShadowViews;       // the last shadow pass's views, reused while clean
    bool mUvDirty = true;                       // the view-independent passes must run next frame
    std::array<glm::vec3, 9> mEnvironmentSh{};  // × environment_intensity; zeros: none
    struct ObjectUv {
        std::vector<std::unique_ptr<UvTargets>> lods;  // empty for profile "none"
        int active = 0;                                // the LOD of the last frame
        // cullStats' shaded fraction of the current LOD's levels; < 0: to be read back.
        mutable double shadedFraction = -1.0;
        UvTargets* current() const { return lods.empty() ? nullptr : lods[active].get(); }
    };
    std::vector<ObjectUv> mUv;  // per object
    // render.method "pre-integrated": per material with a profile.
    std::map<std::string, PreIntegratedTables> mPreIntegrated;
    ScreenTargets mScreen;
    double mLayoutMs = 0.0;
    uint64_t mUvTargetBytes = 0;
    std::vector<ObjectDeformation> mDeform;  // per object
    double mTime = 0.0;                      // scene time, s
    double mDeformedTime = 0.0;              // the time the animated meshes are deformed to
    bool mStretchFrozen = false;
};

}  // namespace dermis
