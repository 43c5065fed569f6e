// planFrame and chooseLod: what a frame runs, decided on the CPU before any pass (no GL).
#include <gtest/gtest.h>

#include <cmath>

#include "dermis/render/FramePlan.h"

using namespace dermis;

namespace {

// A unit-sized object at the origin with three LODs (256, 128, 64 texels), whose UV
// density puts 256 texels across one scene unit at LOD 0.
FrameObject diffusing() {
    FrameObject o;
    o.lodSizes = {256, 128, 64};
    o.lodStretchStale = {false, false, false};
    o.boundsMinWorld = glm::vec3(-0.5f);
    o.boundsMaxWorld = glm::vec3(0.5f);
    o.uvTexelsPerUnit = 1.0;
    return o;
}

struct Inputs {
    CameraDesc camera;
    RenderDesc render;
    FrameState state;
    Inputs() {
        camera.projection = Projection::Orthographic;
        camera.orthoHeight = 1.0f;
        render.height = 256;
        render.lodTexelsPerPixel = 1.0;
        render.culling = true;
        state.camera = &camera;
        state.render = &render;
    }
};

}  // namespace

TEST(ChooseLod, CoarsestSetThatStillResolvesThePixel) {
    Inputs s;
    // One scene unit over 256 pixels: LOD 0's 256 texels, one per pixel.
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 0);
    s.camera.orthoHeight = 2.0f;  // 128 pixels across the object
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 1);
    s.camera.orthoHeight = 8.0f;  // 32 pixels: the coarsest set there is
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 2);
    s.render.lodTexelsPerPixel = 4.0;  // 128 texels wanted across 32 pixels
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 1);
}

TEST(ChooseLod, InsideTheBoundingSphereFullResolution) {
    Inputs s;
    s.camera.projection = Projection::Perspective;
    s.camera.eye = glm::vec3(0.1f, 0.0f, 0.0f);
    s.camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 0);
    s.camera.eye = glm::vec3(0.0f, 0.0f, 1000.0f);
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 2);
}

TEST(PlanFrame, CleanFrameRunsNoUvWork) {
    Inputs s;
    const FramePlan p = planFrame({diffusing()}, s.state);
    EXPECT_FALSE(p.deform);
    EXPECT_FALSE(p.uvDirty);
    EXPECT_TRUE(p.cull);
    ASSERT_EQ(p.objects.size(), 1u);
    EXPECT_EQ(p.objects[0].lod, 0);
    EXPECT_FALSE(p.objects[0].runUv);
    EXPECT_TRUE(p.objects[0].cull);
}

TEST(PlanFrame, ANewLodRerunsThatObjectOnly) {
    Inputs s;
    s.camera.orthoHeight = 2.0f;  // LOD 1
    FrameObject far = diffusing();
    FrameObject same = diffusing();
    same.activeLod = 1;
    const FramePlan p = planFrame({far, same}, s.state);
    EXPECT_EQ(p.objects[0].lod, 1);
    EXPECT_TRUE(p.objects[0].runUv);
    EXPECT_EQ(p.objects[1].lod, 1);
    EXPECT_FALSE(p.objects[1].runUv);
}

TEST(PlanFrame, DirtyFrameRerunsEveryObject) {
    Inputs s;
    s.state.uvDirty = true;
    const FramePlan p = planFrame({diffusing(), diffusing()}, s.state);
    EXPECT_TRUE(p.uvDirty);
    EXPECT_TRUE(p.objects[0].runUv);
    EXPECT_TRUE(p.objects[1].runUv);
}

TEST(PlanFrame, UvViewsUseFullResolutionWithoutCulling) {
    Inputs s;
    s.camera.orthoHeight = 8.0f;
    s.state.uvView = true;
    const FramePlan p = planFrame({diffusing()}, s.state);
    EXPECT_EQ(p.objects[0].lod, 0);
    EXPECT_FALSE(p.cull);
    EXPECT_FALSE(p.objects[0].cull);
}

TEST(PlanFrame, NoCullingWithoutADiffusingObject) {
    Inputs s;
    FrameObject dry;  // profile "none": no UV target sets
    const FramePlan p = planFrame({dry}, s.state);
    EXPECT_FALSE(p.cull);
    EXPECT_EQ(p.objects[0].lod, 0);
    s.render.culling = false;
    EXPECT_FALSE(planFrame({diffusing()}, s.state).cull);
}

TEST(PlanFrame, AnimatedMeshesDeformAndRestretchWhenTheTimeChanged) {
    Inputs s;
    FrameObject animated = diffusing();
    animated.animated = true;
    animated.lodStretchStale = {true, true, true};
    FrameObject rigid = diffusing();
    rigid.lodStretchStale = {true, false, false};  // left stale by an earlier frame
    FramePlan p = planFrame({animated, rigid}, s.state);
    EXPECT_FALSE(p.deform);  // same time: nothing moves
    EXPECT_TRUE(p.objects[0].staleStretch);

    s.state.timeChanged = true;
    p = planFrame({animated, rigid}, s.state);
    EXPECT_TRUE(p.deform);
    EXPECT_TRUE(p.deformStretch);
    EXPECT_TRUE(p.uvDirty);  // the surface moved
    EXPECT_TRUE(p.objects[0].deformStretch);
    EXPECT_FALSE(p.objects[0].staleStretch);  // redone with the deform pass
    EXPECT_FALSE(p.objects[1].deformStretch);
    EXPECT_TRUE(p.objects[1].staleStretch);

    s.state.stretchFrozen = true;
    p = planFrame({animated, rigid}, s.state);
    EXPECT_TRUE(p.deform);
    EXPECT_FALSE(p.deformStretch);
    EXPECT_FALSE(p.objects[0].deformStretch);
}

TEST(ChooseLod, AtTheEndsOfTheKeysRanges) {
    Inputs s;  // one scene unit over 256 pixels, LODs of 256, 128 and 64 texels
    // render.lod_texels_per_pixel in [0.25, 16]: a quarter texel per pixel wants 64 texels
    // (the coarsest set); 16 per pixel wants 4096, more than any set: the full resolution.
    s.render.lodTexelsPerPixel = 0.25;
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 2);
    s.render.lodTexelsPerPixel = 16.0;
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 0);
    // render.height in [1, 16384]: one pixel wants one texel; 16384 want 16384.
    s.render.lodTexelsPerPixel = 1.0;
    s.render.height = 1;
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 2);
    s.render.height = 16384;
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 0);
    // camera.fov_y_deg in (0, 180), seen from 10 units: nearly 180° puts the object in a
    // pixel; a hundredth of a degree spreads it over every pixel.
    s.render.height = 256;
    s.camera.projection = Projection::Perspective;
    s.camera.eye = glm::vec3(0.0f, 0.0f, 10.0f);
    s.camera.fovYDeg = 179.99f;
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 2);
    s.camera.fovYDeg = 0.01f;
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 0);
}

TEST(ChooseLod, DegenerateInputsGiveTheFullResolution) {
    Inputs s;
    s.camera.orthoHeight = 8.0f;  // would be LOD 2
    FrameObject one = diffusing();
    one.lodSizes = {256};  // render.lod false: one set
    one.lodStretchStale = {false};
    EXPECT_EQ(chooseLod(one, s.camera, s.render), 0);
    FrameObject noUvs = diffusing();
    noUvs.uvTexelsPerUnit = 0.0;  // every triangle degenerate in UV: no density to go by
    EXPECT_EQ(chooseLod(noUvs, s.camera, s.render), 0);
    // The eye on the bounding sphere (distance = radius), and a point-sized object seen
    // from its own centre.
    s.camera.projection = Projection::Perspective;
    s.camera.eye = glm::vec3(0.0f, 0.0f, 0.5f * std::sqrt(3.0f));
    EXPECT_EQ(chooseLod(diffusing(), s.camera, s.render), 0);
    FrameObject point = diffusing();
    point.boundsMinWorld = point.boundsMaxWorld = glm::vec3(0.0f);
    s.camera.eye = glm::vec3(0.0f);
    s.camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
    EXPECT_EQ(chooseLod(point, s.camera, s.render), 0);
}

TEST(PlanFrame, NoObjectsPlansNothing) {
    Inputs s;
    s.state.uvDirty = true;
    s.state.timeChanged = true;
    const FramePlan p = planFrame({}, s.state);
    EXPECT_TRUE(p.objects.empty());
    EXPECT_FALSE(p.deform);
    EXPECT_FALSE(p.cull);
    EXPECT_TRUE(p.uvDirty);
}
