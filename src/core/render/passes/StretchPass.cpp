#include "dermis/render/passes/StretchPass.h"

#include <algorithm>
#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/render/layout/NearestCovered.h"

namespace dermis {

StretchPass::StretchPass(const gl::ShaderLibrary& library)
    : mStretch(library, {.label = "stretch",
                         .vertex = "irradiance/uv_space.vert",
                         .fragment = "stretch/stretch.frag"}) {}

StretchPass::LayoutReadback StretchPass::run(const Inputs& in, UvLayout& t) {
    const GpuObject& object = in.object;
    const bool dilated = in.seams == Seams::Dilated;
    const bool layout = in.redraw == Redraw::Layout;
    const int size = t.coverage.width();
    const gl::Texture& stretch0 = dilated ? t.stretchScratch : t.stretch[0];
    t.stretchAndCoverageFb.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);  // UV-space winding is arbitrary (technique §4.1)
    glDisable(GL_BLEND);
    const float zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(t.stretchAndCoverageFb.id(), GL_COLOR, 0, zero);
    glClearNamedFramebufferfv(t.stretchAndCoverageFb.id(), GL_COLOR, 1, zero);
    mStretch.use();
    mStretch.set("uModel", object.model);
    mStretch.set("uNormalMatrix", object.normalMatrix);
    mStretch.set("uUnitsMm", static_cast<float>(in.unitsMm));
    object.mesh.draw();
    if (!layout) return {};

    // Mean stretch over the charts: the single scale of the uniform (uncorrected) blur.
    std::vector<float> coverage = t.coverage.readFloat(1);
    std::vector<float> s = stretch0.readFloat(2);
    glm::dvec2 sum(0.0);
    size_t count = 0, coveredTexels = 0;
    std::vector<float> covered;
    for (size_t i = 0; i < coverage.size(); ++i) {
        coveredTexels += coverage[i] > 0.5f;
        if (coverage[i] > 0.5f && s[2 * i] > 0.0f && s[2 * i + 1] > 0.0f) {
            sum += glm::dvec2(s[2 * i], s[2 * i + 1]);
            covered.push_back(0.5f * (s[2 * i] + s[2 * i + 1]));
            ++count;
        }
    }
    // UVs that cover texels but a surface with no finite area there: the positions, not
    // the UVs, are at fault (a pose or morph collapsed the mesh or blew it past float range).
    if (count == 0 && coveredTexels > 0)
        throw Error(
            "{}: the mesh covers {} texels of its {}² UV space but has no finite surface area "
            "there (its positions collapsed or out of float range, e.g. by a skin, morph or "
            "pose), so its stretch cannot be measured",
            object.mesh.name, coveredTexels, size);
    if (count == 0)
        throw Error(
            "{}: the mesh covers no texel of its {}² UV space (UVs outside [0,1] or degenerate)",
            object.mesh.name, size);
    t.meanStretchTexelsPerMm = glm::vec2(sum / double(count));

    // Nearest-covered map for the dilation, reach = the widest kernel in texels at the
    // 95th-percentile stretch (most of the texture is reached; outliers don't flood it).
    std::nth_element(covered.begin(), covered.begin() + covered.size() * 95 / 100, covered.end());
    const double reachTexels = in.plan.dilationReachMm * covered[covered.size() * 95 / 100] + 2.0;
    const std::vector<float> nearest = computeNearestCovered(coverage, size, reachTexels);
    t.nearestCovered.upload(GL_RGBA, GL_FLOAT, nearest.data());
    return {std::move(coverage), std::move(s)};
}

}  // namespace dermis
