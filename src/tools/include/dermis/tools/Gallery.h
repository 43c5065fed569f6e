#pragma once
// `dermis gallery`: the talk's and the chapter's comparisons (technique §9),
// each rendered as panels A, B (and C) that differ from one common baseline in one knob
// only, with the difference image and a measured figure per row. This header holds what
// is not GL: the rows as data, the image measures, the page and the contact sheet.
// GalleryCommand.cpp renders the panels (docs/gallery.md).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dermis/asset/Image.h"

namespace dermis::tools::gallery {

// The measured figure a row reports besides the difference of A and B.
enum class Figure {
    Difference,   // the difference alone
    Detail,       // mean |Laplacian| of the luma per panel: lower is softer
    Luminance,    // mean luma per panel
    Silhouette,   // mean |A − B| at the silhouette against the interior (energy conservation)
    Transmitted,  // mean B − A per channel where B is brighter (light through thin parts)
    Seams,        // share of the object darker in A than in B (dark seam lines)
    FitError,     // relative RMS error of each panel's fit (fit plots)
    Flip,         // LDR-FLIP of A (and C) against B (rows 18, 19: renders against the reference)
};

struct Panel {
    std::string letter;  // "A", "B", "C"
    std::string label;   // what this panel is, e.g. "no diffusion"
    // The scene file as the recorded command names it; empty: the gallery's scene.
    std::string scene;
    // --set assignments applied after the baseline and the user's --set: the one knob.
    std::vector<std::string> knob;
    // > 0: this panel is the `dermis fit` plot of that many Gaussians, not a render.
    int fitCount = 0;
    // > 0: this panel is `dermis reference` of the same configuration at this many samples
    // per pixel (docs/reference.md), shown through the renderer's exposure and tone curve.
    int referenceSpp = 0;
};

struct Row {
    int number = 0;  // technique §9 row
    std::string title;
    std::string source;   // where the comparison comes from
    std::string lookFor;  // what the reader should see
    std::string note;     // how this configuration departs from technique §9, if it does
    std::vector<Panel> panels;
    Figure figure = Figure::Difference;
    std::string pending;  // non-empty: why the row cannot render yet
};

// What the rows depend on in the scene being compared.
struct RowContext {
    std::string material;      // the first object's material (the knobs' target)
    std::string backlitScene;  // scene file for row 14 (the back-lit ear), as recorded
    bool perspective = true;   // the camera; row 16 zooms by field of view
    float fovYDeg = 30.0f;
    // Row 8: the scene's painted specular maps, and ρs × the specular map's mean (the
    // constant panel keeps the average level so only the spatial variation differs).
    bool hasPaintedSpecular = false;
    double constantRhoS = 0.18;
    // Rows 4, 6, 13: fitted profiles, as JSON text for --set (app/ProfileJson.h).
    std::string oneGaussianProfile, dipoleProfile, threeGaussianProfile;
};

inline constexpr int kRowCount = 19;

// The technique §9 common baseline as --set assignments (6 Gaussians, stretch correction with
// blurred stretch, KSK m = 0.3, mix 0.5, energy conservation, gamma, TSM, seam mask,
// 1024² textures), plus the panel size.
std::vector<std::string> baselineKnobs(const std::string& material, int sizePx);

// Every row of technique §9, in order, renderable or with its pending reason, then row 18:
// the baseline against its Monte Carlo reference (not in technique §9).
std::vector<Row> rows(const RowContext& context);

// Parses "--only 3,7,12-14" into row numbers (sorted, unique); throws dermis::Error naming
// `what` for anything else or a number outside 1..kRowCount.
std::vector<int> parseRowList(const std::string& text, const std::string& what);

// ---- measures on 8-bit sRGB images (what the page shows) -----------------------------

struct Difference {
    double meanAbs = 0.0;         // mean |A − B| over pixels and channels, 8-bit levels
    double changedPercent = 0.0;  // pixels whose largest channel difference exceeds 2 levels
    double maxAbs = 0.0;          // largest channel difference
    int scale = 1;                // the difference image's gain (power of two, 1..64)
};
// Throws dermis::Error when the sizes differ.
Difference difference(const Image8& a, const Image8& b);
// |A − B| × scale per channel, RGB.
Image8 differenceImage(const Image8& a, const Image8& b, int scale);

// Object mask: pixels whose luma exceeds 0 in the image (the head's background is black).
std::vector<uint8_t> objectMask(const Image8& image);
// Mean |4-neighbour Laplacian of the luma| over pixels whose 3×3 neighbourhood is object,
// 8-bit levels.
double detail(const Image8& image);
double meanLuma(const Image8& image);
struct Silhouette {
    double bandMeanAbs = 0.0;      // mean |luma A − luma B| within `bandPx` of the background
    double interiorMeanAbs = 0.0;  // the same farther inside
};
Silhouette silhouette(const Image8& a, const Image8& b, int bandPx);
// Mean of B − A per channel over the pixels where B's luma exceeds A's by more than 2.
struct Transmitted {
    double red = 0.0, green = 0.0, blue = 0.0;
    double percent = 0.0;  // of the image
};
Transmitted transmitted(const Image8& a, const Image8& b);
// Percent of object pixels whose luma is lower in `a` than in `b` by more than 4 levels.
double darkerPercent(const Image8& a, const Image8& b);

// Box-filtered thumbnail no larger than maxSide on its longer side: any channel count in
// (RGBA panels, RGB difference images), RGB out.
Image8 thumbnail(const Image8& image, int maxSide);

// ---- output --------------------------------------------------------------------------

struct PanelResult {
    std::string file;     // within the gallery folder
    std::string command;  // the exact command that renders it alone (or the fit command)
    Image8 image;
};
struct FigureValue {
    std::string name, value;
};
struct RowResult {
    const Row* row = nullptr;
    std::vector<PanelResult> panels;
    std::string differenceFile;  // empty without one
    int differenceScale = 1;
    Image8 differenceImage;
    std::vector<FigureValue> figures;
};
struct PageInfo {
    std::string title;     // "dermis gallery"
    std::string scene;     // as recorded
    std::string renderer;  // GL_RENDERER
    std::string baseline;  // the baseline --set lines, one string
    std::string userSets;  // the user's --set lines, or empty
    int sizePx = 0;
    int baselineRenders = 0;  // how often the baseline configuration was rendered
    bool baselineIdentical = true;
    std::string command;  // the gallery command that made the page
};

std::string indexHtml(const PageInfo& info, const std::vector<RowResult>& results,
                      const std::vector<const Row*>& pending);
Image8 contactSheet(const std::vector<RowResult>& results, const std::vector<const Row*>& pending,
                    int thumbSide);

}  // namespace dermis::tools::gallery
