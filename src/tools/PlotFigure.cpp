#include "dermis/tools/PlotFigure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <span>

#include "PixelFont.h"
#include "XmlEscape.h"
#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"

namespace dermis::tools::plot {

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

namespace {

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

    Image8 image() const { return Image8{mW, mH, 3, mPixels}; }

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

std::string figureSvg(const Figure& f) {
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

Image8 figureImage(const Figure& f) {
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

void writeFigure(const std::filesystem::path& path, const Figure& f, const std::string& option) {
    const std::string ext = base::lowerExtension(path);
    if (ext == ".svg") {
        const std::string svg = figureSvg(f);
        base::writeFileAtomic(path,
                              std::span(reinterpret_cast<const uint8_t*>(svg.data()), svg.size()));
    } else if (ext == ".png") {
        io::writePng(path, figureImage(f));
    } else {
        throw Error("{}: {} must end in .png or .svg", path.string(), option);
    }
}

}  // namespace dermis::tools::plot
