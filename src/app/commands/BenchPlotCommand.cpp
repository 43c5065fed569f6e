// dermis bench-plot: line plots of benchmark results (bench/run's scaling figure), drawn
// with the fit plot's primitives (PlotFigure.h) so the PNG needs nothing beyond io::writePng.
// The input is a small JSON document that the script writes from its results:
//   {"title": "...", "panels": [{"title": "...", "x_label": "...", "y_label": "...",
//     "log_x": true, "log_y": true, "x_ticks": [[262144, "512^2"], ...] (optional),
//     "series": [{"name": "blur chain", "points": [[x, y], ...], "dashed": false}]}]}
// Points with a non-positive coordinate on a log axis are left out.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "Commands.h"
#include "OutputFile.h"
#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/base/MessageText.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/tools/PlotFigure.h"

namespace dermis::app {

namespace {

using tools::plot::Figure;
using tools::plot::Panel;
using tools::plot::Rgb;

constexpr Rgb kInk{30, 30, 30}, kGrid{225, 225, 225}, kAxis{90, 90, 90};
constexpr Rgb kSeriesColours[] = {{205, 35, 35},  {35, 70, 210},  {25, 145, 45}, {230, 140, 20},
                                  {140, 50, 170}, {20, 160, 170}, {120, 90, 40}, {90, 90, 90}};
// One panel's cell, pixels: plot area, then the legend to its right.
constexpr int kPlotW = 380, kPlotH = 300, kLeft = 90, kTop = 56, kLegendW = 190;
constexpr int kCellW = kLeft + kPlotW + 24 + kLegendW, kCellH = kTop + kPlotH + 64;
constexpr int kColumns = 2, kTitleH = 36;
// The largest |value| a linear axis takes (its span and margins stay finite doubles).
constexpr double kMaxLinearValue = 1e300;

struct Series {
    std::string name;
    std::vector<glm::dvec2> points;
    bool dashed = false;
};

struct PanelSpec {
    std::string title, xLabel, yLabel;
    bool logX = false, logY = false;
    std::vector<std::pair<double, std::string>> xTicks;
    std::vector<Series> series;
};

// Reads `key` of `j` as T, or `fallback` when absent; one-line error naming the key otherwise.
template <typename T>
T field(const nlohmann::json& j, const char* key, const std::string& where, T fallback) {
    if (!j.contains(key)) return fallback;
    try {
        return j.at(key).get<T>();
    } catch (const nlohmann::json::exception&) {
        throw Error("{}.{}: wrong type", where, key);
    }
}

std::vector<PanelSpec> parsePanels(const nlohmann::json& doc, const std::string& source) {
    if (!doc.is_object() || !doc.contains("panels") || !doc["panels"].is_array())
        throw Error("{}: expected an object with a \"panels\" array", source);
    std::vector<PanelSpec> panels;
    for (size_t i = 0; i < doc["panels"].size(); ++i) {
        const auto& p = doc["panels"][i];
        const std::string where = fmt::format("{}: panels[{}]", source, i);
        if (!p.is_object()) throw Error("{}: expected an object", where);
        PanelSpec s;
        s.title = field<std::string>(p, "title", where, "");
        s.xLabel = field<std::string>(p, "x_label", where, "");
        s.yLabel = field<std::string>(p, "y_label", where, "");
        s.logX = field<bool>(p, "log_x", where, false);
        s.logY = field<bool>(p, "log_y", where, false);
        for (const auto& t : field<nlohmann::json>(p, "x_ticks", where, nlohmann::json::array())) {
            if (!t.is_array() || t.size() != 2 || !t[0].is_number() || !t[1].is_string())
                throw Error("{}.x_ticks: each tick is [value, \"label\"]", where);
            s.xTicks.emplace_back(t[0].get<double>(), t[1].get<std::string>());
        }
        const auto series = field<nlohmann::json>(p, "series", where, nlohmann::json::array());
        for (size_t k = 0; k < series.size(); ++k) {
            const std::string w = fmt::format("{}.series[{}]", where, k);
            Series out;
            size_t dropped = 0;
            out.name = field<std::string>(series[k], "name", w, "");
            out.dashed = field<bool>(series[k], "dashed", w, false);
            for (const auto& pt : field<nlohmann::json>(series[k], "points", w, {})) {
                if (!pt.is_array() || pt.size() != 2 || !pt[0].is_number() || !pt[1].is_number())
                    throw Error("{}.points: each point is [x, y]", w);
                const glm::dvec2 v{pt[0].get<double>(), pt[1].get<double>()};
                // A linear axis scales its span with margins: past ±1e300 that overflows a
                // double and the panel came out empty.
                if ((!s.logX && std::abs(v.x) > kMaxLinearValue) ||
                    (!s.logY && std::abs(v.y) > kMaxLinearValue))
                    throw Error(
                        "{}.points: [{}, {}] is beyond ±1e300, too large for a linear axis "
                        "(log_x / log_y plot it)",
                        w, v.x, v.y);
                if ((s.logX && !(v.x > 0)) || (s.logY && !(v.y > 0))) {
                    ++dropped;
                    continue;
                }
                out.points.push_back(v);
            }
            // Said, not silently dropped.
            if (dropped > 0)
                std::fprintf(stderr,
                             "dermis bench-plot: warning: %s ('%s'): %zu point%s with a value <= 0 "
                             "left out of the log axis\n",
                             w.c_str(), base::oneLineText(out.name, 80).c_str(), dropped,
                             dropped == 1 ? "" : "s");
            std::sort(out.points.begin(), out.points.end(),
                      [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x; });
            s.series.push_back(std::move(out));
        }
        panels.push_back(std::move(s));
    }
    if (panels.empty()) throw Error("{}: \"panels\" is empty", source);
    return panels;
}

// Ticks of a log axis in data units: 1, 2, 5 × 10^k inside [lo, hi] (decades only when
// those would be more than 8).
std::vector<double> logTicks(double lo, double hi) {
    std::vector<double> ticks;
    for (const std::vector<double>& mantissas :
         {std::vector<double>{1, 2, 5}, std::vector<double>{1}}) {
        ticks.clear();
        for (int e = int(std::floor(std::log10(lo))); e <= int(std::ceil(std::log10(hi))); ++e)
            for (double m : mantissas) {
                const double v = m * std::pow(10.0, e);
                if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
            }
        if (ticks.size() <= 8) break;
    }
    return ticks;
}

std::string shortNumber(double v) {
    const double a = std::abs(v);
    if (a >= 1e6) return fmt::format("{:g}M", v / 1e6);
    if (a >= 1e4) return fmt::format("{:g}k", v / 1e3);
    return tools::plot::tickText(v);
}

void addPanel(Figure& f, const PanelSpec& s, int cellX, int cellY) {
    double xMin = INFINITY, xMax = -INFINITY, yMin = INFINITY, yMax = -INFINITY;
    for (const auto& ser : s.series)
        for (const auto& p : ser.points) {
            xMin = std::min(xMin, p.x), xMax = std::max(xMax, p.x);
            yMin = std::min(yMin, p.y), yMax = std::max(yMax, p.y);
        }
    if (!(xMax >= xMin)) xMin = 1, xMax = 10, yMin = 1, yMax = 10;  // no data: an empty frame
    auto toX = [&](double x) { return s.logX ? std::log10(x) : x; };
    auto toY = [&](double y) { return s.logY ? std::log10(y) : y; };
    double x0 = toX(xMin), x1 = toX(xMax), y0 = toY(yMin), y1 = toY(yMax);
    // A margin of 6 % around the data (and a span where it is one point).
    auto pad = [](double& lo, double& hi, bool log) {
        if (hi - lo < 1e-12)
            lo -= log ? 0.5 : std::max(1.0, std::abs(lo) * 0.5),
                hi += log ? 0.5 : std::max(1.0, std::abs(hi) * 0.5);
        const double m = 0.06 * (hi - lo);
        lo -= m, hi += m;
    };
    pad(x0, x1, s.logX);
    pad(y0, y1, s.logY);
    if (!s.logY && yMin >= 0 && y0 < 0) y0 = 0;
    const Panel p{double(cellX + kLeft),
                  double(cellY + kTop),
                  double(cellX + kLeft + kPlotW),
                  double(cellY + kTop + kPlotH),
                  x0,
                  x1,
                  y0,
                  y1};
    // Grid and tick labels.
    std::vector<std::pair<double, std::string>> xt = s.xTicks;
    if (xt.empty()) {
        if (s.logX) {
            for (double v : logTicks(std::pow(10.0, x0), std::pow(10.0, x1)))
                xt.emplace_back(v, shortNumber(v));
        } else {
            const double step = tools::plot::niceStep(x1 - x0, 5);
            for (double v = std::ceil(x0 / step) * step; v <= x1 + 1e-9 * step; v += step)
                xt.emplace_back(v, shortNumber(v));
        }
    }
    for (const auto& [v, text] : xt) {
        const double px = p.px(toX(v));
        if (px < p.x0 - 0.5 || px > p.x1 + 0.5) continue;
        f.lines.push_back({{{px, p.y0}, {px, p.y1}}, kGrid, 1.0, false});
        f.labels.push_back({text, px, p.y1 + 14, 1, 2, kInk});
    }
    std::vector<double> yt;
    if (s.logY) {
        yt = logTicks(std::pow(10.0, y0), std::pow(10.0, y1));
    } else {
        const double step = tools::plot::niceStep(y1 - y0, 5);
        for (double v = std::ceil(y0 / step) * step; v <= y1 + 1e-9 * step; v += step)
            yt.push_back(v);
    }
    for (double v : yt) {
        const double py = p.py(toY(v));
        f.lines.push_back({{{p.x0, py}, {p.x1, py}}, kGrid, 1.0, false});
        f.labels.push_back({shortNumber(v), p.x0 - 8, py, 2, 2, kInk});
    }
    f.lines.push_back({{{p.x0, p.y0}, {p.x1, p.y0}, {p.x1, p.y1}, {p.x0, p.y1}, {p.x0, p.y0}},
                       kAxis,
                       1.0,
                       false});
    f.labels.push_back({s.title, double(cellX + kLeft), double(cellY + 16), 0, 2, kInk});
    f.labels.push_back({s.yLabel, double(cellX + kLeft), double(cellY + 38), 0, 2, kAxis});
    f.labels.push_back({s.xLabel, 0.5 * (p.x0 + p.x1), p.y1 + 38, 1, 2, kAxis});
    // Series, each with a dot per point, and the legend.
    double legendY = p.y0 + 10;
    for (size_t k = 0; k < s.series.size(); ++k) {
        const Series& ser = s.series[k];
        const Rgb c = kSeriesColours[k % std::size(kSeriesColours)];
        tools::plot::Polyline line{{}, c, 2.5, ser.dashed};
        for (const auto& v : ser.points) {
            const glm::dvec2 px{p.px(toX(v.x)), p.py(toY(v.y))};
            line.points.push_back(px);
            f.lines.push_back({{px, px}, c, 7.0, false});
        }
        if (line.points.size() > 1) f.lines.push_back(line);
        const double lx = p.x1 + 24;
        f.lines.push_back({{{lx, legendY}, {lx + 22, legendY}}, c, 2.5, ser.dashed});
        f.labels.push_back({ser.name, lx + 30, legendY, 0, 2, kInk});
        legendY += 22;
    }
}

Figure benchPlotFigure(const nlohmann::json& doc, const std::string& source) {
    const std::vector<PanelSpec> panels = parsePanels(doc, source);
    const int columns = std::min<int>(kColumns, int(panels.size()));
    const int rows = (int(panels.size()) + columns - 1) / columns;
    Figure f;
    f.width = columns * kCellW + 20;
    f.height = kTitleH + rows * kCellH;
    f.labels.push_back(
        {field<std::string>(doc, "title", source, ""), f.width / 2.0, 18, 1, 2, kInk});
    for (size_t i = 0; i < panels.size(); ++i)
        addPanel(f, panels[i], 10 + int(i % columns) * kCellW, kTitleH + int(i / columns) * kCellH);
    return f;
}

struct BenchPlotOptions {
    std::string spec;
    std::string out;
};

int runBenchPlot(const BenchPlotOptions& o) {
    const std::string ext = base::lowerExtension(o.out);
    if (ext != ".png" && ext != ".svg") throw Error("{}: --out must end in .png or .svg", o.out);
    checkOutputFolder(o.out, "--out ");
    // A regular file of document size: a FIFO or /dev/zero is refused, not read forever.
    const std::vector<uint8_t> text = base::readFileBytes(o.spec, base::kMaxDocumentFileBytes);
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
        throw Error("{}: not valid JSON ({})", o.spec, e.what());
    }
    tools::plot::writeFigure(o.out, benchPlotFigure(doc, o.spec), "--out");
    return 0;
}

}  // namespace

void registerBenchPlotCommand(CLI::App& root, CommandAction& action) {
    auto opts = std::make_shared<BenchPlotOptions>();
    CLI::App* cmd = root.add_subcommand(
        "bench-plot",
        "Draw line plots of benchmark results (bench/run writes the description) as PNG or SVG.\n"
        "SPEC: {\"title\", \"panels\": [{\"title\", \"x_label\", \"y_label\", \"log_x\", "
        "\"log_y\",\n\"x_ticks\": [[x, \"label\"]], \"series\": [{\"name\", \"points\": [[x, "
        "y]], \"dashed\"}]}]}");
    cmd->add_option("spec", opts->spec, "Plot description (JSON)")->required();
    cmd->add_option("--out", opts->out, "Image to write: .png or .svg")->required();
    cmd->callback([&action, opts] { action = [opts] { return runBenchPlot(*opts); }; });
}

}  // namespace dermis::app
