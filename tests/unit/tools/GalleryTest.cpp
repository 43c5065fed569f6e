// The gallery's rows and measures (app/Gallery.h): the rows parse as scene overrides, and
// every measure gives the value worked out by hand on small images.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "dermis/base/Error.h"
#include "dermis/scene/SceneLoader.h"
#include "dermis/tools/Gallery.h"

namespace dermis::tools::gallery {
namespace {

Image8 solid(int w, int h, uint8_t r, uint8_t g, uint8_t b, int channels = 3) {
    Image8 img{w, h, channels, {}};
    for (int i = 0; i < w * h; ++i) {
        img.pixels.push_back(r);
        if (channels > 1) img.pixels.push_back(g);
        if (channels > 2) img.pixels.push_back(b);
        if (channels > 3) img.pixels.push_back(255);
    }
    return img;
}

void setPixel(Image8& img, int x, int y, uint8_t r, uint8_t g, uint8_t b) {
    uint8_t* p = &img.pixels[(size_t(y) * img.width + x) * size_t(img.channels)];
    p[0] = r, p[1] = g, p[2] = b;
}

RowContext headContext() {
    RowContext c;
    c.material = "skin";
    c.backlitScene = "scenes/head-backlit.json";
    c.hasPaintedSpecular = true;
    c.constantRhoS = 0.3;
    c.oneGaussianProfile = R"({"gaussians":[{"variance_mm2":0.5,"weights":[1,1,1]}]})";
    c.threeGaussianProfile = c.oneGaussianProfile;
    c.dipoleProfile = c.oneGaussianProfile;
    return c;
}

TEST(GalleryRows, EveryRowOfSpecSection9InOrderWithItsPanels) {
    const std::vector<Row> all = rows(headContext());
    ASSERT_EQ(all.size(), 19u);
    for (size_t i = 0; i < all.size(); ++i) {
        const Row& r = all[i];
        EXPECT_EQ(r.number, int(i) + 1);
        EXPECT_FALSE(r.title.empty());
        EXPECT_FALSE(r.lookFor.empty()) << r.number;
        if (!r.pending.empty()) continue;
        ASSERT_GE(r.panels.size(), 2u) << r.number;
        ASSERT_LE(r.panels.size(), 3u) << r.number;
        EXPECT_EQ(r.panels[0].letter, "A");
        EXPECT_EQ(r.panels[1].letter, "B");
        // A row compares two different configurations.
        EXPECT_TRUE(r.panels[0].knob != r.panels[1].knob ||
                    r.panels[0].fitCount != r.panels[1].fitCount ||
                    r.panels[0].referenceSpp != r.panels[1].referenceSpp)
            << r.number;
    }
    EXPECT_FALSE(all[16].pending.empty()) << "bloom is not built";
    for (int n = 1; n <= 16; ++n) EXPECT_TRUE(all[size_t(n - 1)].pending.empty()) << n;
}

TEST(GalleryRows, RowSixteenZoomsOnlyAPerspectiveCamera) {
    RowContext c = headContext();
    auto zooms = [](const Row& row) {
        for (const auto& s : row.panels[0].knob)
            if (s.rfind("camera.fov_y_deg=", 0) == 0) return true;
        return false;
    };
    EXPECT_TRUE(zooms(rows(c)[15]));
    c.perspective = false;
    EXPECT_FALSE(zooms(rows(c)[15])) << "an orthographic camera has no field of view to narrow";
}

TEST(GalleryRows, RowEightIsPendingWithoutPaintedSpecularMaps) {
    RowContext c = headContext();
    c.hasPaintedSpecular = false;
    EXPECT_FALSE(rows(c)[7].pending.empty());
}

// Every panel's assignments (baseline + knob) are valid scene keys and values: parsed
// exactly as `dermis render --set` parses them.
TEST(GalleryRows, EveryPanelsAssignmentsParseAsASceneWould) {
    const nlohmann::json doc = nlohmann::json::parse(R"({
      "camera": {"projection": "perspective", "fov_y_deg": 30},
      "objects": [{"mesh": "builtin:plane", "material": "skin"}],
      "materials": {"skin": {}}
    })");
    for (const Row& r : rows(headContext())) {
        for (const Panel& p : r.panels) {
            if (p.fitCount > 0) continue;
            std::vector<std::string> sets = baselineKnobs("skin", 64);
            sets.insert(sets.end(), p.knob.begin(), p.knob.end());
            Scene s;
            ASSERT_NO_THROW(s = parseScene(doc, {}, sets)) << "row " << r.number << " " << p.letter;
            EXPECT_EQ(s.render.width, 64);
        }
    }
    // And the knobs do what the rows say.
    const std::vector<Row> all = rows(headContext());
    auto sceneOf = [&](int row, size_t panel) {
        std::vector<std::string> sets = baselineKnobs("skin", 64);
        const auto& knob = all[size_t(row - 1)].panels[panel].knob;
        sets.insert(sets.end(), knob.begin(), knob.end());
        return parseScene(doc, {}, sets);
    };
    EXPECT_EQ(sceneOf(1, 0).materials.at("skin").profile.kind, ProfileKind::None);
    EXPECT_FALSE(sceneOf(2, 0).render.stretchCorrection);
    EXPECT_FALSE(sceneOf(3, 0).render.blurredStretch);
    EXPECT_TRUE(sceneOf(3, 1).render.blurredStretch);
    EXPECT_EQ(sceneOf(9, 1).materials.at("skin").specular.lobes.size(), 4u);
    EXPECT_EQ(sceneOf(10, 0).materials.at("skin").mix, 1.0f);
    EXPECT_EQ(sceneOf(10, 1).materials.at("skin").mix, 0.0f);
    EXPECT_FALSE(sceneOf(11, 0).render.gamma);
    EXPECT_FALSE(sceneOf(12, 0).render.energyConservation);
    EXPECT_FALSE(sceneOf(14, 0).render.transmission);
    EXPECT_EQ(sceneOf(15, 0).render.seams, SeamMode::None);
    EXPECT_EQ(sceneOf(15, 2).render.seams, SeamMode::Dilate);
    EXPECT_EQ(sceneOf(16, 0).materials.at("skin").detail.combine, DetailCombine::Normals);
    EXPECT_EQ(sceneOf(16, 1).materials.at("skin").detail.combine, DetailCombine::Heights);
    EXPECT_EQ(sceneOf(16, 1).materials.at("skin").detail.tiles.size(), 3u);
    EXPECT_FLOAT_EQ(sceneOf(16, 1).camera.fovYDeg, 10.0f);
    EXPECT_FLOAT_EQ(sceneOf(8, 0).materials.at("skin").specular.rhoS, 0.3f);
    // Row 18: the baseline against its reference, the same configuration path traced.
    EXPECT_EQ(all[17].figure, Figure::Flip);
    EXPECT_EQ(all[17].panels[0].referenceSpp, 0);
    EXPECT_GT(all[17].panels[1].referenceSpp, 0);
    EXPECT_EQ(all[17].panels[0].knob, all[17].panels[1].knob);
    // Row 19: the methods against one reference of the baseline; C is pre-integrated.
    EXPECT_EQ(all[18].figure, Figure::Flip);
    ASSERT_EQ(all[18].panels.size(), 3u);
    EXPECT_GT(all[18].panels[1].referenceSpp, 0);
    EXPECT_EQ(sceneOf(19, 0).render.method, RenderMethod::TextureSpace);
    EXPECT_EQ(sceneOf(19, 2).render.method, RenderMethod::PreIntegrated);
}

TEST(GalleryRows, RowListsParseAndBadOnesAreRefused) {
    EXPECT_EQ(parseRowList("3", "--only"), (std::vector<int>{3}));
    EXPECT_EQ(parseRowList("14,3,12-13,3", "--only"), (std::vector<int>{3, 12, 13, 14}));
    EXPECT_EQ(parseRowList("1-19", "--only").size(), 19u);
    for (const char* bad : {"", "0", "20", "a", "3,", ",3", "5-2", "1-", "-4", "3 ,4", "1000"})
        EXPECT_THROW(parseRowList(bad, "--only"), Error) << "'" << bad << "'";
}

TEST(GalleryMeasures, DifferenceCountsLevelsAndChoosesAPowerOfTwoGain) {
    Image8 a = solid(10, 10, 100, 100, 100, 4), b = a;
    setPixel(b, 0, 0, 110, 100, 100);  // 10 levels in one channel of one pixel
    setPixel(b, 1, 0, 102, 102, 102);  // 2 levels: not "changed"
    const Difference d = difference(a, b);
    EXPECT_NEAR(d.meanAbs, (10.0 + 6.0) / 300.0, 1e-12);
    EXPECT_NEAR(d.changedPercent, 1.0, 1e-12);
    EXPECT_EQ(d.maxAbs, 10.0);
    EXPECT_EQ(d.scale, 16);  // 10 × 16 = 160 ≤ 255 < 10 × 32
    const Image8 img = differenceImage(a, b, d.scale);
    EXPECT_EQ(img.channels, 3);
    EXPECT_EQ(img.pixels[0], 160);
    EXPECT_EQ(img.pixels[3], 32);
    EXPECT_EQ(img.pixels[6], 0);
    EXPECT_EQ(difference(a, a).scale, 1);
    EXPECT_EQ(difference(a, a).meanAbs, 0.0);
    EXPECT_THROW(difference(a, solid(9, 10, 0, 0, 0, 4)), Error);
}

TEST(GalleryMeasures, DetailIsZeroOnFlatSkinAndFindsACheckerboard) {
    Image8 flat = solid(8, 8, 120, 80, 60);
    EXPECT_NEAR(detail(flat), 0.0, 1e-9);
    Image8 checker = solid(8, 8, 100, 100, 100);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            if ((x + y) % 2) setPixel(checker, x, y, 110, 110, 110);
    // Every interior pixel: |4c − 4 neighbours| = 40 levels of luma.
    EXPECT_NEAR(detail(checker), 40.0, 1e-9);
    // Pixels next to the black background are left out.
    Image8 edged = flat;
    setPixel(edged, 0, 3, 0, 0, 0);
    EXPECT_NEAR(detail(edged), 0.0, 1e-9);
}

TEST(GalleryMeasures, SilhouetteBandSeparatesTheRimFromTheInterior) {
    // A 20×20 object on black; B darker by 10 levels on the outer 2 pixels of the object.
    Image8 a = solid(24, 24, 0, 0, 0), b = a;
    for (int y = 2; y < 22; ++y)
        for (int x = 2; x < 22; ++x) {
            setPixel(a, x, y, 100, 100, 100);
            const bool rim = x < 4 || y < 4 || x >= 20 || y >= 20;
            setPixel(b, x, y, rim ? 90 : 100, rim ? 90 : 100, rim ? 90 : 100);
        }
    const Silhouette s = silhouette(a, b, 2);
    EXPECT_NEAR(s.bandMeanAbs, 10.0, 1e-9);
    EXPECT_NEAR(s.interiorMeanAbs, 0.0, 1e-9);
}

TEST(GalleryMeasures, TransmittedAndDarkerMeasureOnlyThePixelsThatChanged) {
    Image8 a = solid(10, 10, 50, 50, 50), b = a;
    setPixel(b, 5, 5, 90, 52, 50);  // red glow in one pixel
    const Transmitted t = transmitted(a, b);
    EXPECT_NEAR(t.percent, 1.0, 1e-12);
    EXPECT_NEAR(t.red, 40.0, 1e-12);
    EXPECT_NEAR(t.green, 2.0, 1e-12);
    EXPECT_NEAR(t.blue, 0.0, 1e-12);
    Image8 seam = a;
    setPixel(seam, 1, 1, 20, 20, 20);
    setPixel(seam, 2, 1, 47, 47, 47);  // 3 levels darker: not a seam pixel
    EXPECT_NEAR(darkerPercent(seam, a), 1.0, 1e-12);
}

TEST(GalleryMeasures, ThumbnailBoxFiltersToTheRequestedSide) {
    Image8 img = solid(8, 4, 0, 0, 0, 4);
    setPixel(img, 0, 0, 255, 255, 255);
    const Image8 t = thumbnail(img, 4);
    EXPECT_EQ(t.width, 4);
    EXPECT_EQ(t.height, 2);
    EXPECT_EQ(t.channels, 3);
    EXPECT_EQ(t.pixels[0], 64);  // (255 + 3 × 0) / 4, rounded
    EXPECT_EQ(thumbnail(img, 100).width, 8);
}

TEST(GalleryPage, ReferencesEveryImageAndListsPendingRows) {
    const std::vector<Row> all = rows(headContext());
    RowResult r;
    r.row = &all[0];
    // RGBA panels as the renderer reads them back, an RGB difference image.
    r.panels = {{"row01-a.png", "dermis render a", solid(4, 4, 1, 2, 3, 4)},
                {"row01-b.png", "dermis render b", solid(4, 4, 200, 100, 50, 4)}};
    r.differenceFile = "row01-diff.png";
    r.differenceImage = solid(4, 4, 0, 0, 0);
    r.differenceScale = 8;
    r.figures = {{"mean <x>", "1 & 2"}};
    PageInfo info;
    info.title = "dermis gallery";
    const std::string html = indexHtml(info, {r}, {&all[16]});
    for (const char* needle :
         {"src=\"row01-a.png\"", "src=\"row01-b.png\"", "src=\"row01-diff.png\"", "dermis render a",
          "&times; 8", "mean &lt;x&gt;", "1 &amp; 2", "id=\"pending\"", "bloom pass"})
        EXPECT_NE(html.find(needle), std::string::npos) << needle;
    const Image8 sheet = contactSheet({r}, {&all[16]}, 32);
    EXPECT_EQ(sheet.channels, 3);
    EXPECT_GT(sheet.width, 3 * 32);
    // Panel B's colour reaches the sheet (its 4×4 thumbnail sits centred in its cell).
    bool found = false;
    for (size_t i = 0; i + 2 < sheet.pixels.size(); i += 3)
        found |= sheet.pixels[i] == 200 && sheet.pixels[i + 1] == 100 && sheet.pixels[i + 2] == 50;
    EXPECT_TRUE(found);
}

}  // namespace
}  // namespace dermis::tools::gallery
