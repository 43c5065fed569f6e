#include "dermis/render/passes/StretchPass.h"

#include <algorithm>
#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/gl/Debug.h"

namespace dermis {

// ---- nearest covered texel (seam dilation) ----------------------------------------

std::vector<float> computeNearestCovered(const std::vector<float>& coverage, int size,
                                         double reachTexels) {
    const double inf = 1e20;
    const size_t n = static_cast<size_t>(size);
    // Pass 1, columns: for each texel the nearest covered row in its column.
    std::vector<int> nearestRow(n * n, -1);
    for (size_t x = 0; x < n; ++x) {
        int last = -1;
        for (size_t y = 0; y < n; ++y) {
            if (coverage[y * n + x] > 0.5f) last = static_cast<int>(y);
            nearestRow[y * n + x] = last;
        }
        last = -1;
        for (size_t yy = n; yy-- > 0;) {
            if (coverage[yy * n + x] > 0.5f) last = static_cast<int>(yy);
            int& r = nearestRow[yy * n + x];
            if (last >= 0 && (r < 0 || std::abs(last - int(yy)) < std::abs(r - int(yy)))) r = last;
        }
    }
    // Pass 2, rows: lower envelope of parabolas (x − x')² + g(x')² (Felzenszwalb &
    // Huttenlocher 2012); columns without a covered texel get a huge finite g² so the
    // envelope arithmetic stays finite.
    const double kNone = 1e12;
    std::vector<float> out(n * n * 4, 0.0f);
    std::vector<double> f(n), z(n + 1);
    std::vector<int> v(n);
    for (size_t y = 0; y < n; ++y) {
        for (size_t x = 0; x < n; ++x) {
            const int r = nearestRow[y * n + x];
            f[x] = r < 0 ? kNone : double(r - int(y)) * double(r - int(y));
        }
        int k = 0;
        v[0] = 0;
        z[0] = -inf;
        z[1] = inf;
        for (int q = 1; q < size; ++q) {
            auto intersect = [&](int p) {
                return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
            };
            double s = intersect(v[k]);
            while (s <= z[k]) {
                --k;
                s = intersect(v[k]);
            }
            ++k;
            v[k] = q;
            z[k] = s;
            z[k + 1] = inf;
        }
        k = 0;
        for (int x = 0; x < size; ++x) {
            while (z[k + 1] < x) ++k;
            const int sx = v[k];
            const double d2 = double(x - sx) * (x - sx) + f[sx];
            if (f[sx] >= kNone) continue;  // nothing covered anywhere near this row
            const int sy = nearestRow[y * n + sx];
            float* o = &out[(y * n + x) * 4];
            o[0] = (float(sx) + 0.5f) / float(size);
            o[1] = (float(sy) + 0.5f) / float(size);
            o[2] = d2 <= reachTexels * reachTexels ? 1.0f : 0.0f;
            o[3] = static_cast<float>(std::sqrt(d2));
        }
    }
    return out;
}

// ---- StretchPass ----------------------------------------------------------------

StretchPass::StretchPass(const gl::ShaderLibrary& library)
    : mStretch(library, {.label = "stretch",
                         .vertex = "irradiance/uv_space.vert",
                         .fragment = "stretch/stretch.frag"}) {}

StretchPass::LayoutReadback StretchPass::run(const GpuObject& object, double unitsMm, Seams seams,
                                             UvTargets& t, Redraw redraw) {
    gl::DebugGroup group("stretch");
    const bool dilated = seams == Seams::Dilated;
    const bool layout = redraw == Redraw::Layout;
    const int size = t.sizeTexels;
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
    mStretch.set("uUnitsMm", static_cast<float>(unitsMm));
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
    const double reachTexels = t.plan.dilationReachMm * covered[covered.size() * 95 / 100] + 2.0;
    const std::vector<float> nearest = computeNearestCovered(coverage, size, reachTexels);
    t.nearestCovered.upload(GL_RGBA, GL_FLOAT, nearest.data());
    return {std::move(coverage), std::move(s)};
}

}  // namespace dermis
