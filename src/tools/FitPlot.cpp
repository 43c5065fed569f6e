#include "dermis/tools/FitPlot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dermis/base/Error.h"
#include "dermis/tools/PlotFigure.h"

namespace dermis::tools {

namespace {

// ---- the figure (PlotFigure.h primitives) ------------------------------------------

using plot::Figure;
using plot::Label;
using plot::niceStep;
using plot::Panel;
using plot::Polyline;
using plot::Rgb;
using plot::tickText;

constexpr Rgb kChannelColours[3] = {{205, 35, 35}, {25, 145, 45}, {35, 70, 210}};
constexpr Rgb kInk{30, 30, 30}, kGrid{225, 225, 225}, kAxis{90, 90, 90};
// The fit's dashes: the channel's colour, darker, so it reads on top of the target.
constexpr Rgb darker(Rgb c) {
    return {uint8_t(c.r * 11 / 20), uint8_t(c.g * 11 / 20), uint8_t(c.b * 11 / 20)};
}

void addAxes(Figure& f, const Panel& p, const std::string& yTitle, bool logY) {
    const double xStep = niceStep(p.xMax - p.xMin, 5);
    for (double x = std::ceil(p.xMin / xStep) * xStep; x <= p.xMax + 1e-9 * xStep; x += xStep) {
        f.lines.push_back({{{p.px(x), p.y0}, {p.px(x), p.y1}}, kGrid, 1.0, false});
        f.labels.push_back({tickText(x), p.px(x), p.y1 + 14, 1, 2, kInk});
    }
    const double yStep = logY ? std::max(1.0, std::round(niceStep(p.yMax - p.yMin, 6)))
                              : niceStep(p.yMax - p.yMin, 5);
    for (double y = std::ceil(p.yMin / yStep) * yStep; y <= p.yMax + 1e-9 * yStep; y += yStep) {
        f.lines.push_back({{{p.x0, p.py(y)}, {p.x1, p.py(y)}}, kGrid, 1.0, false});
        f.labels.push_back(
            {logY ? fmt::format("1e{:g}", y) : tickText(y), p.x0 - 8, p.py(y), 2, 2, kInk});
    }
    f.lines.push_back({{{p.x0, p.y0}, {p.x1, p.y0}, {p.x1, p.y1}, {p.x0, p.y1}, {p.x0, p.y0}},
                       kAxis,
                       1.0,
                       false});
    f.labels.push_back({yTitle, p.x0, p.y0 - 20, 0, 2, kInk});
    f.labels.push_back({"r (mm)", 0.5 * (p.x0 + p.x1), p.y1 + 36, 1, 2, kInk});
}

// The data as polylines, broken where a value leaves the panel's y range (the log
// panel's floor) so nothing is drawn along the edge.
void addCurve(Figure& f, const Panel& p, const std::vector<double>& x, const std::vector<double>& y,
              Rgb colour, double width, bool dashed) {
    Polyline current{{}, colour, width, dashed};
    for (size_t i = 0; i < x.size(); ++i) {
        const bool inside = std::isfinite(y[i]) && y[i] >= p.yMin && y[i] <= p.yMax;
        if (inside) current.points.push_back({p.px(x[i]), p.py(y[i])});
        if ((!inside || i + 1 == x.size()) && current.points.size() > 1) f.lines.push_back(current);
        if (!inside) current.points.clear();
    }
}

Figure buildFigure(const FitPlotData& d) {
    DERMIS_ASSERT(d.radiiMm.size() >= 2 && d.target.size() == d.radiiMm.size() &&
                  d.fit.size() == d.radiiMm.size());
    Figure f;
    f.labels.push_back({d.title, f.width / 2.0, 14, 1, 2, kInk});
    const double rMax = d.radiiMm.back();

    // Left: r R(r), 1/mm.
    double hi = 0.0, lo = 0.0;
    for (size_t i = 0; i < d.radiiMm.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            for (double v : {d.radiiMm[i] * d.target[i][c], d.radiiMm[i] * d.fit[i][c]}) {
                if (!std::isfinite(v)) continue;
                hi = std::max(hi, v);
                lo = std::min(lo, v);
            }
        }
    if (!(hi > lo)) hi = lo + 1.0;
    const Panel left{80, 66, 520, 390, 0.0, rMax, lo, hi * 1.05};
    addAxes(f, left, "r R(r)  (1/mm)", false);

    // Right: log10 R(r), 1/mm^2, down to 1e-8 of the peak.
    double peak = 0.0;
    for (const auto& v : d.target) peak = std::max({peak, v.x, v.y, v.z});
    if (!(peak > 0.0)) peak = 1.0;
    const double top = std::ceil(std::log10(peak) + 0.05);
    const Panel right{640, 66, 1080, 390, 0.0, rMax, top - 8.0, top};
    addAxes(f, right, "log10 R(r)  (1/mm^2)", true);

    for (int c = 0; c < 3; ++c) {
        std::vector<double> rt, rf, lt, lf;
        for (size_t i = 0; i < d.radiiMm.size(); ++i) {
            rt.push_back(d.radiiMm[i] * d.target[i][c]);
            rf.push_back(d.radiiMm[i] * d.fit[i][c]);
            lt.push_back(d.target[i][c] > 0.0 ? std::log10(d.target[i][c]) : -INFINITY);
            lf.push_back(d.fit[i][c] > 0.0 ? std::log10(d.fit[i][c]) : -INFINITY);
        }
        addCurve(f, left, d.radiiMm, rt, kChannelColours[c], 3.0, false);
        addCurve(f, left, d.radiiMm, rf, darker(kChannelColours[c]), 1.4, true);
        addCurve(f, right, d.radiiMm, lt, kChannelColours[c], 3.0, false);
        addCurve(f, right, d.radiiMm, lf, darker(kChannelColours[c]), 1.4, true);
    }
    const double y = 452;
    double x = 140;
    for (int c = 0; c < 3; ++c) {
        f.lines.push_back({{{x, y}, {x + 30, y}}, kChannelColours[c], 3.0, false});
        f.labels.push_back({c == 0 ? "red" : c == 1 ? "green" : "blue", x + 38, y, 0, 2, kInk});
        x += 120;
    }
    f.labels.push_back({"target: solid", x + 10, y, 0, 2, kInk});
    f.lines.push_back({{{x + 190, y}, {x + 230, y}}, kInk, 1.4, true});
    f.labels.push_back({"sum of Gaussians", x + 238, y, 0, 2, kInk});
    return f;
}

}  // namespace

std::string fitPlotSvg(const FitPlotData& data) {
    return plot::figureSvg(buildFigure(data));
}

Image8 fitPlotImage(const FitPlotData& data) {
    return plot::figureImage(buildFigure(data));
}

void writeFitPlot(const std::filesystem::path& path, const FitPlotData& data) {
    plot::writeFigure(path, buildFigure(data), "--plot");
}

}  // namespace dermis::tools
