#include "dermis/render/layout/NearestCovered.h"

#include <cmath>
#include <cstdlib>

namespace dermis {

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

}  // namespace dermis
