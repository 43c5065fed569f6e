#include "dermis/tools/Gallery.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "PixelFont.h"
#include "XmlEscape.h"
#include "dermis/base/Error.h"

namespace dermis::tools::gallery {

namespace {

std::string set(const std::string& key, const std::string& value) {
    return key + "=" + value;
}

std::string mat(const RowContext& c, const std::string& key) {
    return "materials." + c.material + "." + key;
}

Panel panel(std::string letter, std::string label, std::vector<std::string> knob = {},
            std::string scene = {}) {
    Panel p;
    p.letter = std::move(letter);
    p.label = std::move(label);
    p.knob = std::move(knob);
    p.scene = std::move(scene);
    return p;
}

// The detail tiles of row 16 (three procedural pore tiles, heights weighted 1, 0.6, 0.4).
constexpr const char* kRow16Tiles =
    R"([{"scale":24,"weight":1},{"scale":53,"weight":0.6},{"scale":97,"weight":0.4}])";
constexpr const char* kTalkLobes =
    R"([{"roughness":0.05,"weight":0.1},{"roughness":0.1,"weight":0.2},)"
    R"({"roughness":0.2,"weight":0.3},{"roughness":0.3,"weight":0.5}])";

double luma(const uint8_t* p) {
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

std::vector<double> lumaOf(const Image8& image) {
    std::vector<double> out(size_t(image.width) * image.height);
    for (size_t i = 0; i < out.size(); ++i) {
        const uint8_t* p = &image.pixels[i * size_t(image.channels)];
        out[i] = image.channels >= 3 ? luma(p) : double(p[0]);
    }
    return out;
}

void checkSameSize(const Image8& a, const Image8& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw Error("gallery: panels of different sizes ({}x{}x{} and {}x{}x{})", a.width, a.height,
                    a.channels, b.width, b.height, b.channels);
}

uint8_t channel(const Image8& image, size_t pixel, int c) {
    return image.pixels[pixel * size_t(image.channels) + size_t(std::min(c, image.channels - 1))];
}

std::string htmlEscape(const std::string& s) {
    return xmlEscape(s);
}

}  // namespace

std::vector<std::string> baselineKnobs(const std::string& material, int sizePx) {
    const std::string m = "materials." + material + ".";
    return {
        m + "profile=gpu-gems-3",
        m + "mix=0.5",
        m + "specular.model=ksk",
        m + R"(specular.lobes=[{"roughness":0.3,"weight":1}])",
        "render.stretch_correction=true",
        "render.blurred_stretch=true",
        "render.energy_conservation=true",
        "render.gamma=true",
        "render.transmission=true",
        "render.seams=mask",
        "render.irradiance_size=1024",
        "render.view=final",
        "render.width=" + std::to_string(sizePx),
        "render.height=" + std::to_string(sizePx),
    };
}

std::vector<Row> rows(const RowContext& c) {
    std::vector<Row> r;
    auto add = [&](int n, std::string title, std::string source, std::string lookFor, Figure figure,
                   std::vector<Panel> panels) -> Row& {
        Row row;
        row.number = n;
        row.title = std::move(title);
        row.source = std::move(source);
        row.lookFor = std::move(lookFor);
        row.figure = figure;
        row.panels = std::move(panels);
        r.push_back(std::move(row));
        return r.back();
    };
    const Panel full = panel("B", "full pipeline (baseline)");

    add(1, "No subsurface scattering vs diffusion", "chapter Fig. 14-2; talk \"dry and hard\"",
        "A looks dry and hard: every shadow edge and pore is sharp. B is soft skin, with red "
        "bleeding at shadow edges.",
        Figure::Detail,
        {panel("A", "no diffusion: N.L x albedo", {set(mat(c, "profile"), "none")}), full});
    add(2, "Uniform vs stretch-corrected blur", "talk",
        "A blurs by one average stretch everywhere: too wide where the UVs are dense (candle-wax "
        "ears and nose), too narrow where they are sparse. B follows the surface.",
        Figure::Detail,
        {panel("A", "uniform stretch (scene average)", {"render.stretch_correction=false"}), full});
    add(3, "Raw vs blurred stretch per level", "chapter §14.5",
        "A spaces every level's taps by the raw stretch S0: faceting and high-frequency "
        "artefacts on the wide levels. B uses S_k blurred like level k.",
        Figure::Detail,
        {panel("A", "level k uses raw S0", {"render.blurred_stretch=false"}), full});
    {
        Row& row = add(
            4, "One Gaussian vs the sum of six", "talk; GPU Gems 3 notebook",
            "A's single blur is waxy and blobby: it cannot be both sharp near the light and wide "
            "in red. B, the six-term table, keeps a sharp core and a wide red tail.",
            Figure::Detail,
            {panel("A", "one Gaussian fitted to the six-term table",
                   {set(mat(c, "profile"), c.oneGaussianProfile)}),
             full});
        row.note =
            "A is the one-term least-squares fit (technique §2.6) to the GPU Gems 3 table, one "
            "variance shared by the three channels as every dermis profile is.";
    }
    {
        Row& row = add(5, "Two vs four Gaussians fitted to a dipole", "GPU Gems 3 notebook",
                       "r R(r) and log R(r) of the marble dipole (green) against the fit: two "
                       "Gaussians miss the peak and the tail (about 9.6 % error), four are "
                       "nearly indistinguishable (about 1.25 %).",
                       Figure::FitError, {});
        Panel a = panel("A", "2-term fit of marble");
        a.fitCount = 2;
        Panel b = panel("B", "4-term fit of marble");
        b.fitCount = 4;
        row.panels = {a, b};
        row.note =
            "Marble with eta = 1.5 (the notebook's example, preset marble-notebook), the "
            "variances driven by the green channel as in the notebook.";
    }
    {
        Row& row =
            add(6, "One-layer dipole vs three-layer skin", "talk, with Donner & Jensen 2005",
                "A, a one-layer dipole of measured skin, is waxier: too much mid-range light "
                "and too little sharp surface scattering. B is the three-layer table.",
                Figure::Difference,
                {panel("A", "dipole (Jensen 2001 skin1), 6 Gaussians",
                       {set(mat(c, "profile"), c.dipoleProfile)}),
                 full});
        row.note =
            "A is `dermis fit --preset skin1 --count 6`; each channel's weights are renormalised "
            "to 1 on loading (technique §4.3), so A differs from B in shape, not in colour.";
    }
    add(7, "Blinn-Phong vs Kelemen/Szirmay-Kalos specular", "talk",
        "A (Blinn-Phong, exponent matched to m = 0.3, no Fresnel) lacks the grazing-angle sheen "
        "at the silhouettes and is too strong facing the light.",
        Figure::Difference,
        {panel("A", "Blinn-Phong, no Fresnel", {set(mat(c, "specular.model"), "blinn-phong")}),
         full});
    {
        Row& row =
            add(8, "Constant vs painted specular parameters", "chapter Fig. 14-8",
                "B's painted map makes the lips, nose and forehead shinier and the "
                "cheeks duller; A has one rho_s everywhere.",
                Figure::Difference,
                {panel("A", "constant rho_s (the map's mean)",
                       {set(mat(c, "specular_map"), "\"\""), set(mat(c, "roughness_map"), "\"\""),
                        set(mat(c, "specular.rho_s"), fmt::format("{:.4g}", c.constantRhoS))}),
                 panel("B", "painted specular map (baseline)")});
        row.note =
            "The head scan has a painted rho_s map but no per-region roughness map (Weyrich et "
            "al. 2006's table is not among the assets), so B varies rho_s only; A keeps the "
            "map's mean so the overall level matches.";
        if (!c.hasPaintedSpecular)
            row.pending = "the scene's material has no specular_map or roughness_map to compare";
    }
    add(9, "One specular lobe vs the talk's four", "talk (Adrianne)",
        "B's four lobes (m = 0.05, 0.1, 0.2, 0.3) give a sharper core plus a broad sheen.",
        Figure::Difference,
        {panel("A", "one lobe m = 0.3 (baseline)"),
         panel("B", "four lobes", {set(mat(c, "specular.lobes"), kTalkLobes)})});
    add(10, "Pre-scatter vs post-scatter vs mixed albedo",
        "talk \"first / second / third guess\"; chapter §14.5.3",
        "A (pre-scatter) blurs away stubble and pores; B (post-scatter) has no colour bleeding, "
        "the detail floats on top; C balances both.",
        Figure::Detail,
        {panel("A", "mix = 1 (pre-scatter)", {set(mat(c, "mix"), "1")}),
         panel("B", "mix = 0 (post-scatter)", {set(mat(c, "mix"), "0")}),
         panel("C", "mix = 0.5 (baseline)")});
    add(11, "No gamma vs linear workflow", "talk",
        "A skips the sRGB decode of the maps and the encode of the output: falloffs are too "
        "harsh, the terminator too dark and the colours over-saturated.",
        Figure::Luminance,
        {panel("A", "no linearisation, no encoding", {"render.gamma=false"}), full});
    add(12, "Energy conservation off vs on", "talk; chapter §14.5.2",
        "Subtle: with rho_dt the diffuse light is slightly darker at grazing angles, i.e. at the "
        "silhouettes, where the specular takes more.",
        Figure::Silhouette,
        {panel("A", "diffuse uses N.L only", {"render.energy_conservation=false"}), full});
    {
        Row& row = add(13, "Three blurs + Blinn-Phong vs six blurs + KSK", "talk",
                       "Overall realism: A's three-term profile and Blinn-Phong look flatter and "
                       "plastic next to the full B.",
                       Figure::Detail,
                       {panel("A", "3 Gaussians refitted + Blinn-Phong",
                              {set(mat(c, "profile"), c.threeGaussianProfile),
                               set(mat(c, "specular.model"), "blinn-phong")}),
                        full});
        row.note = "A's three Gaussians are the least-squares refit of the six-term table.";
    }
    add(14, "Translucent shadow maps off vs on", "chapter §14.6",
        "B: red light through the back-lit ear and the nostril rims; the face is unchanged.",
        Figure::Transmitted,
        {panel("A", "global-scatter term removed", {"render.transmission=false"}, c.backlitScene),
         panel("B", "translucent shadow maps (baseline)", {}, c.backlitScene)});
    add(15, "Seam handling", "talk; chapter §14.5",
        "A (empty texels black, no mask) shows dark lines along the UV seams; B masks the taps "
        "and renormalises; C dilates the charts.",
        Figure::Seams,
        {panel("A", "no seam handling (black texels)", {"render.seams=none"}),
         panel("B", "tap mask (baseline)"), panel("C", "dilation", {"render.seams=dilate"})});
    {
        std::vector<std::string> tiles = {set(mat(c, "detail.tiles"), kRow16Tiles),
                                          set(mat(c, "detail.strength"), "1024")};
        if (c.perspective)
            tiles.push_back(set("camera.fov_y_deg", fmt::format("{:.4g}", c.fovYDeg / 3.0f)));
        std::vector<std::string> a = tiles, b = tiles;
        a.push_back(set(mat(c, "detail.combine"), "normals"));
        b.push_back(set(mat(c, "detail.combine"), "heights"));
        Row& row =
            add(16, "Averaged normals vs summed heights for detail bumps", "talk",
                "A averages each tile's normal, which flattens the bumps; B sums the heights "
                "and derives one normal, keeping their full relief.",
                Figure::Detail,
                {panel("A", "average of the tile normals", a),
                 panel("B", "heights summed, then one normal", b)});
        row.note =
            "Both panels add three procedural pore tiles (strength K = 1024) and zoom in 3x by "
            "field of view; the baseline has no detail bumps.";
    }
    {
        Row& row = add(17, "Bloom: brute force vs separable Gaussians", "chapter §14.7",
                       "Near-identical glow from the cheap two-Gaussian approximation.",
                       Figure::Difference, {});
        row.pending = "dermis has no bloom pass yet (technique §8.4)";
    }
    {
        Panel reference = panel("B", "dermis reference, profile mode, 64 spp");
        reference.referenceSpp = 64;
        Row& row = add(18, "Texture-space diffusion vs its Monte Carlo reference",
                       "docs/reference.md (not in technique §9)",
                       "How far the real-time approximation is from the light transport it "
                       "approximates: B path traces the same scene, with the profile as a "
                       "separable BSSRDF and ray-cast shadows. The difference is mostly B's "
                       "noise, the silhouettes and what the shadow and translucent shadow maps "
                       "miss.",
                       Figure::Flip, {panel("A", "baseline (dermis render)"), reference});
        row.note =
            "B is one 64-spp estimate: part of the difference is its noise (docs/reference.md "
            "measures the noise floor with a second estimate).";
    }
    {
        Panel reference = panel("B", "dermis reference, profile mode, 64 spp");
        reference.referenceSpp = 64;
        Row& row = add(19, "Render methods against the reference: texture-space vs pre-integrated",
                       "docs/methods.md (not in technique §9)",
                       "The same scene, profile, lights and maps through two diffusion methods: "
                       "A texture-space diffusion, C pre-integrated skin (Penner & Borshukov "
                       "2011: a LUT over N.L and curvature, per-channel blurred normals). C's "
                       "shadow edges are only as soft as the shadow filter, and its light does "
                       "not cross thin parts; A's seams and stretch are C's curvature.",
                       Figure::Flip,
                       {panel("A", "texture-space (dermis render)"), reference,
                        panel("C", "pre-integrated", {"render.method=pre-integrated"})});
        row.note =
            "Each method's LDR-FLIP is against the same 64-spp estimate B (its noise is "
            "part of both).";
    }
    return r;
}

std::vector<int> parseRowList(const std::string& text, const std::string& what) {
    std::set<int> out;
    size_t start = 0;
    auto number = [&](const std::string& s) {
        if (s.empty() || s.size() > 3 || !std::all_of(s.begin(), s.end(), ::isdigit))
            throw Error("{}: expected row numbers like 3,7,12-14, got '{}'", what, text);
        const int n = std::stoi(s);
        if (n < 1 || n > kRowCount)
            throw Error("{}: row {} does not exist (rows are 1 to {})", what, n, kRowCount);
        return n;
    };
    while (start <= text.size()) {
        const size_t comma = text.find(',', start);
        const std::string item =
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const size_t dash = item.find('-');
        if (dash == std::string::npos) {
            out.insert(number(item));
        } else {
            const int lo = number(item.substr(0, dash)), hi = number(item.substr(dash + 1));
            if (lo > hi) throw Error("{}: range '{}' runs backwards", what, item);
            for (int i = lo; i <= hi; ++i) out.insert(i);
        }
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return {out.begin(), out.end()};
}

// ---- measures ----------------------------------------------------------------------------

Difference difference(const Image8& a, const Image8& b) {
    checkSameSize(a, b);
    Difference d;
    const size_t n = size_t(a.width) * a.height;
    std::vector<int> largest(n);
    double sum = 0.0;
    size_t changed = 0;
    for (size_t i = 0; i < n; ++i) {
        int m = 0;
        for (int ch = 0; ch < 3; ++ch) {
            const int v = std::abs(int(channel(a, i, ch)) - int(channel(b, i, ch)));
            sum += v;
            m = std::max(m, v);
        }
        largest[i] = m;
        if (m > 2) ++changed;
        d.maxAbs = std::max(d.maxAbs, double(m));
    }
    d.meanAbs = n ? sum / (3.0 * double(n)) : 0.0;
    d.changedPercent = n ? 100.0 * double(changed) / double(n) : 0.0;
    // Gain: the largest power of two (1..64) that keeps the 99.5th percentile of the
    // changed pixels' difference within 255.
    std::vector<int> changedValues;
    for (int v : largest)
        if (v > 0) changedValues.push_back(v);
    if (!changedValues.empty()) {
        const size_t k = std::min(changedValues.size() - 1, size_t(0.995 * changedValues.size()));
        std::nth_element(changedValues.begin(), changedValues.begin() + long(k),
                         changedValues.end());
        const int p = std::max(1, changedValues[k]);
        while (d.scale < 64 && p * d.scale * 2 <= 255) d.scale *= 2;
    }
    return d;
}

Image8 differenceImage(const Image8& a, const Image8& b, int scale) {
    checkSameSize(a, b);
    Image8 out{a.width, a.height, 3, {}};
    const size_t n = size_t(a.width) * a.height;
    out.pixels.resize(n * 3);
    for (size_t i = 0; i < n; ++i)
        for (int ch = 0; ch < 3; ++ch)
            out.pixels[i * 3 + size_t(ch)] = uint8_t(
                std::min(255, std::abs(int(channel(a, i, ch)) - int(channel(b, i, ch))) * scale));
    return out;
}

std::vector<uint8_t> objectMask(const Image8& image) {
    const std::vector<double> l = lumaOf(image);
    std::vector<uint8_t> mask(l.size());
    for (size_t i = 0; i < l.size(); ++i) mask[i] = l[i] > 0.0 ? 1 : 0;
    return mask;
}

double detail(const Image8& image) {
    const std::vector<double> l = lumaOf(image);
    const std::vector<uint8_t> mask = objectMask(image);
    const int w = image.width, h = image.height;
    double sum = 0.0;
    size_t count = 0;
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            bool inside = true;
            for (int dy = -1; dy <= 1 && inside; ++dy)
                for (int dx = -1; dx <= 1 && inside; ++dx)
                    inside = mask[size_t(y + dy) * w + size_t(x + dx)] != 0;
            if (!inside) continue;
            const size_t i = size_t(y) * w + size_t(x);
            sum += std::abs(4.0 * l[i] - l[i - 1] - l[i + 1] - l[i - size_t(w)] - l[i + size_t(w)]);
            ++count;
        }
    return count ? sum / double(count) : 0.0;
}

double meanLuma(const Image8& image) {
    const std::vector<double> l = lumaOf(image);
    double sum = 0.0;
    for (double v : l) sum += v;
    return l.empty() ? 0.0 : sum / double(l.size());
}

Silhouette silhouette(const Image8& a, const Image8& b, int bandPx) {
    checkSameSize(a, b);
    const std::vector<double> la = lumaOf(a), lb = lumaOf(b);
    std::vector<uint8_t> mask = objectMask(a);
    const std::vector<uint8_t> maskB = objectMask(b);
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = mask[i] && maskB[i];
    const int w = a.width, h = a.height;
    // Chessboard distance to the background, by repeated erosion (bandPx is small).
    std::vector<int> distance(mask.size(), 0);
    std::vector<uint8_t> current = mask;
    for (int step = 1; step <= bandPx; ++step) {
        std::vector<uint8_t> next = current;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const size_t i = size_t(y) * w + size_t(x);
                if (!current[i]) continue;
                bool edge = x == 0 || y == 0 || x + 1 == w || y + 1 == h;
                for (int dy = -1; dy <= 1 && !edge; ++dy)
                    for (int dx = -1; dx <= 1 && !edge; ++dx)
                        edge = !current[size_t(y + dy) * w + size_t(x + dx)];
                if (edge) {
                    next[i] = 0;
                    distance[i] = step;
                }
            }
        current = std::move(next);
    }
    Silhouette s;
    double band = 0.0, interior = 0.0;
    size_t nBand = 0, nInterior = 0;
    for (size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        const double d = std::abs(la[i] - lb[i]);
        if (distance[i] > 0) {
            band += d;
            ++nBand;
        } else {
            interior += d;
            ++nInterior;
        }
    }
    s.bandMeanAbs = nBand ? band / double(nBand) : 0.0;
    s.interiorMeanAbs = nInterior ? interior / double(nInterior) : 0.0;
    return s;
}

Transmitted transmitted(const Image8& a, const Image8& b) {
    checkSameSize(a, b);
    const std::vector<double> la = lumaOf(a), lb = lumaOf(b);
    Transmitted t;
    size_t n = 0;
    for (size_t i = 0; i < la.size(); ++i) {
        if (lb[i] - la[i] <= 2.0) continue;
        t.red += double(channel(b, i, 0)) - channel(a, i, 0);
        t.green += double(channel(b, i, 1)) - channel(a, i, 1);
        t.blue += double(channel(b, i, 2)) - channel(a, i, 2);
        ++n;
    }
    if (n) t.red /= double(n), t.green /= double(n), t.blue /= double(n);
    t.percent = la.empty() ? 0.0 : 100.0 * double(n) / double(la.size());
    return t;
}

double darkerPercent(const Image8& a, const Image8& b) {
    checkSameSize(a, b);
    const std::vector<double> la = lumaOf(a), lb = lumaOf(b);
    const std::vector<uint8_t> mask = objectMask(b);
    size_t object = 0, darker = 0;
    for (size_t i = 0; i < la.size(); ++i) {
        if (!mask[i]) continue;
        ++object;
        if (la[i] < lb[i] - 4.0) ++darker;
    }
    return object ? 100.0 * double(darker) / double(object) : 0.0;
}

Image8 thumbnail(const Image8& image, int maxSide) {
    const int longer = std::max(image.width, image.height);
    const int factor = std::max(1, (longer + maxSide - 1) / maxSide);
    Image8 out{std::max(1, image.width / factor), std::max(1, image.height / factor), 3, {}};
    out.pixels.resize(size_t(out.width) * out.height * 3);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int ch = 0; ch < 3; ++ch) {
                int sum = 0, count = 0;
                for (int dy = 0; dy < factor; ++dy)
                    for (int dx = 0; dx < factor; ++dx) {
                        const int sx = x * factor + dx, sy = y * factor + dy;
                        if (sx >= image.width || sy >= image.height) continue;
                        sum += channel(image, size_t(sy) * image.width + size_t(sx), ch);
                        ++count;
                    }
                out.pixels[(size_t(y) * out.width + x) * 3 + size_t(ch)] =
                    uint8_t((sum + count / 2) / std::max(1, count));
            }
    return out;
}

// ---- page --------------------------------------------------------------------------------

std::string indexHtml(const PageInfo& info, const std::vector<RowResult>& results,
                      const std::vector<const Row*>& pending) {
    std::string h;
    h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    h += "<title>" + htmlEscape(info.title) + "</title>\n";
    h += R"(<style>
body { font: 15px/1.45 system-ui, sans-serif; margin: 2em auto; max-width: 1400px; padding: 0 1em; background: #fafafa; color: #222; }
h1 { margin-bottom: 0.2em; } h2 { margin: 1.6em 0 0.3em; border-top: 1px solid #ccc; padding-top: 0.8em; }
.meta { color: #555; } .look { margin: 0.3em 0; } .note { color: #555; font-style: italic; }
.panels { display: flex; flex-wrap: wrap; gap: 12px; align-items: flex-start; }
figure { margin: 0; background: #fff; border: 1px solid #ddd; padding: 6px; }
figure img { display: block; max-width: 320px; width: auto; height: auto; background: #000; }
nav ol { columns: 2; margin: 0.5em 0; } nav li { margin: 0.1em 0; }
figcaption { font-size: 13px; max-width: 320px; margin-top: 4px; }
table.figures { border-collapse: collapse; margin: 0.6em 0; } table.figures td { border: 1px solid #ddd; padding: 2px 8px; }
details { margin: 0.4em 0; } pre { white-space: pre-wrap; word-break: break-all; font-size: 12px; background: #f0f0f0; padding: 6px; }
.pending { color: #8a5a00; }
</style>
</head>
)";
    h += "<body>\n<h1>" + htmlEscape(info.title) + "</h1>\n";
    h += "<p class=\"meta\">The comparisons of d'Eon &amp; Luebke's GDC 2007 talk and GPU Gems 3 "
         "chapter 14 (technique §9), rendered by dermis. Every panel differs from one common "
         "baseline in the knob its row names, and nothing else. Click an image for full "
         "size.</p>\n";
    h += "<p class=\"meta\">Scene: <code>" + htmlEscape(info.scene) + "</code> &middot; panels " +
         std::to_string(info.sizePx) + "&times;" + std::to_string(info.sizePx) +
         " px &middot; renderer: " + htmlEscape(info.renderer) + "</p>\n";
    h += "<details><summary>Baseline (every panel starts from it)</summary><pre>" +
         htmlEscape(info.baseline) + "</pre>";
    if (!info.userSets.empty())
        h += "<p>Then the gallery's own <code>--set</code>:</p><pre>" + htmlEscape(info.userSets) +
             "</pre>";
    h += "</details>\n";
    h += fmt::format(
        "<p class=\"meta\">The baseline configuration was rendered {} times (once per row "
        "that shows it); the renders are {}.</p>\n",
        info.baselineRenders,
        info.baselineIdentical ? "byte-identical" : "<b>not identical</b> (a renderer bug)");
    h += "<nav><ol>\n";
    {
        std::vector<std::pair<int, std::string>> entries;
        for (const RowResult& r : results)
            entries.push_back(
                {r.row->number, fmt::format("<li value=\"{0}\"><a href=\"#row{0}\">{1}</a></li>\n",
                                            r.row->number, htmlEscape(r.row->title))});
        for (const Row* row : pending)
            entries.push_back(
                {row->number, fmt::format("<li value=\"{0}\"><a href=\"#pending\">{1}</a> "
                                          "(not rendered yet)</li>\n",
                                          row->number, htmlEscape(row->title))});
        std::sort(entries.begin(), entries.end());
        for (const auto& e : entries) h += e.second;
    }
    h += "</ol></nav>\n";
    h += "<p class=\"meta\">Made by <code>" + htmlEscape(info.command) + "</code>; " +
         "<code>gallery.json</code> holds the same records for scripts, and " +
         "<a href=\"sheet.png\">sheet.png</a> all rows on one sheet.</p>\n";

    for (const RowResult& r : results) {
        const Row& row = *r.row;
        h += fmt::format("<h2 id=\"row{}\">{}. {}</h2>\n", row.number, row.number,
                         htmlEscape(row.title));
        h += "<p class=\"meta\">Source: " + htmlEscape(row.source) + "</p>\n";
        h += "<p class=\"look\"><b>What to look for:</b> " + htmlEscape(row.lookFor) + "</p>\n";
        if (!row.note.empty()) h += "<p class=\"note\">" + htmlEscape(row.note) + "</p>\n";
        h += "<div class=\"panels\">\n";
        for (size_t i = 0; i < r.panels.size(); ++i) {
            const PanelResult& p = r.panels[i];
            const Panel& def = row.panels[i];
            h += fmt::format(
                "<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"row {1} panel {2}\" width=\"{3}\" "
                "height=\"{4}\"></a><figcaption><b>{2}</b>: {5}</figcaption></figure>\n",
                p.file, row.number, def.letter, p.image.width, p.image.height,
                htmlEscape(def.label));
        }
        if (!r.differenceFile.empty())
            h += fmt::format(
                "<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"row {1} difference\" "
                "width=\"{2}\" height=\"{3}\"></a><figcaption><b>|A &minus; B| &times; {4}</b> "
                "(8-bit sRGB levels, scaled by {4})</figcaption></figure>\n",
                r.differenceFile, row.number, r.differenceImage.width, r.differenceImage.height,
                r.differenceScale);
        h += "</div>\n";
        if (!r.figures.empty()) {
            h += "<table class=\"figures\">\n";
            for (const FigureValue& f : r.figures)
                h += "<tr><td>" + htmlEscape(f.name) + "</td><td>" + htmlEscape(f.value) +
                     "</td></tr>\n";
            h += "</table>\n";
        }
        h += "<details><summary>Commands that reproduce each panel</summary>\n";
        for (size_t i = 0; i < r.panels.size(); ++i)
            h += "<p>" + htmlEscape(row.panels[i].letter) + ":</p><pre>" +
                 htmlEscape(r.panels[i].command) + "</pre>\n";
        h += "</details>\n";
    }
    if (!pending.empty()) {
        h += "<h2 id=\"pending\">Not rendered yet</h2>\n<ul>\n";
        for (const Row* row : pending)
            h += fmt::format("<li class=\"pending\">{}. {}: {}</li>\n", row->number,
                             htmlEscape(row->title), htmlEscape(row->pending));
        h += "</ul>\n";
    }
    // For tests and curious readers: how many images loaded (headless browsers can read it).
    h += R"(<script>
window.addEventListener('load', function () {
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; ++i) if (imgs[i].complete && imgs[i].naturalWidth > 0) ++ok;
  document.body.setAttribute('data-images-loaded', ok + '/' + imgs.length);
});
</script>
</body>
</html>
)";
    return h;
}

namespace {
// The pixel font is ASCII: "§" becomes "sec. ", other non-ASCII bytes are dropped.
std::string asciiText(const std::string& s) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c < 0x80) {
            out += char(c);
        } else if (c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0xA7) {
            out += "sec. ";
            ++i;
        }
    }
    return out;
}
}  // namespace

Image8 contactSheet(const std::vector<RowResult>& results, const std::vector<const Row*>& pending,
                    int thumbSide) {
    constexpr int kMargin = 8, kLabelWidth = 230, kCaption = 12;
    const std::array<uint8_t, 3> ink{30, 30, 30}, grey{110, 110, 110}, amber{150, 95, 0};
    int columns = 1;
    for (const RowResult& r : results)
        columns = std::max(columns, int(r.panels.size()) + (r.differenceFile.empty() ? 0 : 1));
    const int rowHeight = thumbSide + kCaption + kMargin;
    const int width = kLabelWidth + columns * (thumbSide + kMargin) + kMargin;
    const int height = kMargin + int(results.size()) * rowHeight + int(pending.size()) * 12 +
                       (pending.empty() ? 0 : 16) + kMargin;
    Image8 sheet{width, height, 3, std::vector<uint8_t>(size_t(width) * height * 3, 245)};
    auto blit = [&](const Image8& img, int left, int top) {
        for (int y = 0; y < img.height && top + y < height; ++y)
            for (int x = 0; x < img.width && left + x < width; ++x)
                for (int ch = 0; ch < 3; ++ch)
                    sheet.pixels[(size_t(top + y) * width + size_t(left + x)) * 3 + size_t(ch)] =
                        img.pixels[(size_t(y) * img.width + x) * 3 + size_t(ch)];
    };
    // Wraps `text` to lines of at most `chars` characters at spaces.
    auto wrap = [](const std::string& text, size_t chars) {
        std::vector<std::string> lines;
        std::string line;
        size_t start = 0;
        while (start < text.size()) {
            size_t end = text.find(' ', start);
            if (end == std::string::npos) end = text.size();
            const std::string word = text.substr(start, end - start);
            if (!line.empty() && line.size() + 1 + word.size() > chars) {
                lines.push_back(line);
                line.clear();
            }
            line += (line.empty() ? "" : " ") + word;
            start = end + 1;
        }
        if (!line.empty()) lines.push_back(line);
        return lines;
    };
    int top = kMargin;
    for (const RowResult& r : results) {
        const Row& row = *r.row;
        int y = top;
        for (const std::string& line :
             wrap(asciiText(std::to_string(row.number) + ". " + row.title), 36)) {
            drawPixelText(sheet, kMargin, y, line, 1, ink);
            y += 10;
        }
        for (const FigureValue& f : r.figures) {
            if (y + 8 > top + thumbSide) break;
            for (const std::string& line : wrap(asciiText(f.name + ": " + f.value), 36)) {
                if (y + 8 > top + thumbSide) break;
                drawPixelText(sheet, kMargin, y, line, 1, grey);
                y += 10;
            }
        }
        int left = kLabelWidth;
        auto cell = [&](const Image8& image, const std::string& caption) {
            const Image8 t = thumbnail(image, thumbSide);
            blit(t, left + (thumbSide - t.width) / 2, top + (thumbSide - t.height) / 2);
            drawPixelText(sheet, left, top + thumbSide + 3,
                          caption.substr(0, size_t(thumbSide / 6)), 1, ink);
            left += thumbSide + kMargin;
        };
        for (size_t i = 0; i < r.panels.size(); ++i)
            cell(r.panels[i].image, asciiText(row.panels[i].letter + ": " + row.panels[i].label));
        if (!r.differenceFile.empty())
            cell(r.differenceImage, "|A-B| x" + std::to_string(r.differenceScale));
        top += rowHeight;
    }
    if (!pending.empty()) {
        drawPixelText(sheet, kMargin, top, "Not rendered yet:", 1, amber);
        top += 16;
        for (const Row* row : pending) {
            drawPixelText(
                sheet, kMargin, top,
                asciiText(std::to_string(row->number) + ". " + row->title + ": " + row->pending), 1,
                amber);
            top += 12;
        }
    }
    return sheet;
}

}  // namespace dermis::tools::gallery
