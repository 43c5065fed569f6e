#include "app/FitPlot.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <span>

#include "app/OutputFile.h"
#include "app/PixelFont.h"
#include "app/XmlEscape.h"
#include "core/physics/Error.h"

namespace dermis::app {

namespace {

// ---- a plot as a list of primitives, rendered to SVG or pixels alike ---------------

struct Rgb {
    uint8_t r, g, b;
};
constexpr Rgb kChannelColours[3] = {{205, 35, 35}, {25, 145, 45}, {35, 70, 210}};
constexpr Rgb kInk{30, 30, 30}, kGrid{225, 225, 225}, kAxis{90, 90, 90};
// The fit's dashes: the channel's colour, darker, so it reads on top of the target.
constexpr Rgb darker(Rgb c) {
    return {uint8_t(c.r * 11 / 20), uint8_t(c.g * 11 / 20), uint8_t(c.b * 11 / 20)};
}

struct Polyline {
    std::vector<glm::dvec2> points;  // pixels, y down
    Rgb colour;
    double widthPx;
    bool dashed;
};

struct Label {
    std::string text;  // ASCII
    double x, y;       // pixels; y is the vertical centre of the text
    int anchor;        // 0 left, 1 centre, 2 right
    int scale;         // 1 = 7 px tall glyphs
    Rgb colour;
};

struct Figure {
    int width = 1100, height = 470;
    std::vector<Polyline> lines;
    std::vector<Label> labels;
};

struct Panel {
    double x0, y0, x1, y1;          // pixel rectangle
    double xMin, xMax, yMin, yMax;  // data range
    double px(double x) const { return x0 + (x - xMin) / (xMax - xMin) * (x1 - x0); }
    double py(double y) const { return y1 - (y - yMin) / (yMax - yMin) * (y1 - y0); }
};

// A 1-2-5 step giving about `count` intervals over `span`.
double niceStep(double span, int count) {
    const double raw = span / count;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * magnitude >= raw) return m * magnitude;
    return 10.0 * magnitude;
}

std::string tickText(double v) {
    if (std::abs(v) < 1e-12) return "0";
    return fmt::format("{:g}", v);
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

// Dash pattern in pixels along the polyline: 7 on, 5 off.
std::vector<std::vector<glm::dvec2>> dashes(const std::vector<glm::dvec2>& pts) {
    constexpr double kOn = 7.0, kOff = 5.0;
    std::vector<std::vector<glm::dvec2>> out;
    std::vector<glm::dvec2> cur{pts.front()};
    bool on = true;
    double pos = 0.0;  // position within the current on+off period
    for (size_t i = 1; i < pts.size(); ++i) {
        const glm::dvec2 a = pts[i - 1], b = pts[i];
        const double len = glm::length(glm::dvec2(b - a));
        double t = 0.0;
        while (t < len) {
            const double boundary = on ? kOn : kOn + kOff;
            const double step = std::min(boundary - pos, len - t);
            t += step;
            pos += step;
            const glm::dvec2 p = a + (b - a) * (t / len);
            if (on) cur.push_back(p);
            if (pos >= boundary - 1e-9) {
                if (on) {
                    if (cur.size() > 1) out.push_back(cur);
                    cur.clear();
                    on = false;
                } else {
                    on = true;
                    pos = 0.0;
                    cur = {p};
                }
            }
        }
    }
    if (on && cur.size() > 1) out.push_back(cur);
    return out;
}

// ---- SVG -------------------------------------------------------------------------

std::string colourText(Rgb c) {
    return fmt::format("rgb({},{},{})", c.r, c.g, c.b);
}

// ---- pixels ----------------------------------------------------------------------

class Canvas {
public:
    Canvas(int w, int h)
        : mW(w), mH(h), mPixels(size_t(w) * h * 3, 255), mCoverage(size_t(w) * h) {}

    // Antialiased polyline: per pixel, coverage from the distance to the nearest segment
    // (max over segments, so joints are not blended twice), then one composite.
    void polyline(const std::vector<glm::dvec2>& pts, double widthPx, Rgb c) {
        if (pts.size() < 2) return;
        const double half = 0.5 * widthPx;
        int bx0 = mW, by0 = mH, bx1 = -1, by1 = -1;
        for (size_t i = 1; i < pts.size(); ++i) {
            const glm::dvec2 a = pts[i - 1], b = pts[i];
            const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - half - 1)));
            const int x1 = std::min(mW - 1, int(std::ceil(std::max(a.x, b.x) + half + 1)));
            const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - half - 1)));
            const int y1 = std::min(mH - 1, int(std::ceil(std::max(a.y, b.y) + half + 1)));
            const glm::dvec2 ab = b - a;
            const double len2 = glm::dot(ab, ab);
            for (int y = y0; y <= y1; ++y) {
                for (int x = x0; x <= x1; ++x) {
                    const glm::dvec2 p{x + 0.5, y + 0.5};
                    const double t =
                        len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
                    const double d = glm::length(glm::dvec2(p - (a + t * ab)));
                    const float cover = float(std::clamp(half + 0.5 - d, 0.0, 1.0));
                    float& slot = mCoverage[size_t(y) * mW + x];
                    slot = std::max(slot, cover);
                }
            }
            bx0 = std::min(bx0, x0), by0 = std::min(by0, y0), bx1 = std::max(bx1, x1),
            by1 = std::max(by1, y1);
        }
        for (int y = by0; y <= by1; ++y)
            for (int x = bx0; x <= bx1; ++x) {
                float& slot = mCoverage[size_t(y) * mW + x];
                if (slot > 0.0f) blend(x, y, c, slot);
                slot = 0.0f;
            }
    }

    void text(const Label& l) {
        const int s = l.scale, advance = 6 * s;
        const double width = double(l.text.size()) * advance - s;
        double x = l.anchor == 0 ? l.x : l.anchor == 1 ? l.x - 0.5 * width : l.x - width;
        const int top = int(std::lround(l.y - 3.5 * s));
        for (char ch : l.text) {
            const auto& rows = pixelGlyph(ch);
            const int left = int(std::lround(x));
            for (int gy = 0; gy < 7; ++gy)
                for (int gx = 0; gx < 5; ++gx)
                    if (rows[gy][gx] == '#')
                        for (int dy = 0; dy < s; ++dy)
                            for (int dx = 0; dx < s; ++dx)
                                blend(left + gx * s + dx, top + gy * s + dy, l.colour, 1.0f);
            x += advance;
        }
    }

    io::Image8 image() const { return io::Image8{mW, mH, 3, mPixels}; }

private:
    void blend(int x, int y, Rgb c, float a) {
        if (x < 0 || y < 0 || x >= mW || y >= mH) return;
        uint8_t* p = &mPixels[(size_t(y) * mW + x) * 3];
        const uint8_t rgb[3] = {c.r, c.g, c.b};
        for (int i = 0; i < 3; ++i) p[i] = uint8_t(std::lround(p[i] + (rgb[i] - p[i]) * a));
    }

    int mW, mH;
    std::vector<uint8_t> mPixels;
    std::vector<float> mCoverage;
};

}  // namespace

std::string fitPlotSvg(const FitPlotData& data) {
    const Figure f = buildFigure(data);
    std::string s = fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
        "{1}\">\n"
        "<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n",
        f.width, f.height);
    for (const Polyline& l : f.lines) {
        s += fmt::format(
            "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2f}\"{} points=\"",
            colourText(l.colour), l.widthPx, l.dashed ? " stroke-dasharray=\"7 5\"" : "");
        for (const auto& p : l.points) s += fmt::format("{:.2f},{:.2f} ", p.x, p.y);
        s += "\"/>\n";
    }
    for (const Label& t : f.labels) {
        s += fmt::format(
            "<text x=\"{:.1f}\" y=\"{:.1f}\" font-family=\"sans-serif\" font-size=\"{}\" "
            "fill=\"{}\" text-anchor=\"{}\" dominant-baseline=\"middle\">{}</text>\n",
            t.x, t.y, 10 * t.scale - 6, colourText(t.colour),
            t.anchor == 0   ? "start"
            : t.anchor == 1 ? "middle"
                            : "end",
            xmlEscape(t.text));
    }
    s += "</svg>\n";
    return s;
}

io::Image8 fitPlotImage(const FitPlotData& data) {
    const Figure f = buildFigure(data);
    Canvas canvas(f.width, f.height);
    for (const Polyline& l : f.lines) {
        if (l.dashed)
            for (const auto& piece : dashes(l.points)) canvas.polyline(piece, l.widthPx, l.colour);
        else
            canvas.polyline(l.points, l.widthPx, l.colour);
    }
    for (const Label& t : f.labels) canvas.text(t);
    return canvas.image();
}

void writeFitPlot(const std::filesystem::path& path, const FitPlotData& data) {
    const std::string ext = lowerExtension(path);
    if (ext == ".svg") {
        const std::string svg = fitPlotSvg(data);
        io::writeFileAtomic(path,
                            std::span(reinterpret_cast<const uint8_t*>(svg.data()), svg.size()));
    } else if (ext == ".png") {
        io::writePng(path, fitPlotImage(data));
    } else {
        throw Error("{}: --plot must end in .png or .svg", path.string());
    }
}

}  // namespace dermis::app
