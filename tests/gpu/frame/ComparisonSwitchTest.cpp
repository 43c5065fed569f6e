// The two switches that exist only for the gallery's comparisons (docs/gallery.md):
// materials.NAME.detail.combine (row 16) and render.blurred_stretch (row 3). Each must
// change what its row says it changes, and nothing where it should not.
#include <cmath>

#include "gpu/GpuFixture.h"

namespace dermis::test {
namespace {
using ComparisonSwitch = GpuTest;

// Standard deviation of the luma (linear radiance) of an image.
double lumaDeviation(const ImageF& img) {
    double sum = 0.0, sum2 = 0.0;
    const size_t n = size_t(img.width) * img.height;
    for (size_t i = 0; i < n; ++i) {
        const float* p = &img.pixels[i * size_t(img.channels)];
        const double l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        sum += l;
        sum2 += l * l;
    }
    const double mean = sum / double(n);
    return std::sqrt(std::max(0.0, sum2 / double(n) - mean * mean));
}

ImageF renderRadiance(const nlohmann::json& doc, gl::ShaderLibrary& lib) {
    Renderer r(parseScene(doc, {}), lib);
    r.render();
    return r.readRadiance();
}

// Averaging per-tile normals flattens the bumps (the talk's counter-example), summing the
// heights keeps them: under a grazing light the shading varies less with "normals".
TEST_F(ComparisonSwitch, AveragedDetailNormalsFlattenTheBumpsSummedHeightsKeep) {
    nlohmann::json doc = flatPlaneScene(64, 128);
    doc["lights"][0]["to_light"] = {1.0, 0.0, 0.5};
    auto& detail = doc["materials"]["skin"]["detail"];
    detail["tiles"] = nlohmann::json::parse(
        R"([{"scale": 2, "weight": 1}, {"scale": 3, "weight": 1}, {"scale": 5, "weight": 1}])");
    detail["strength"] = 64;
    detail["combine"] = "heights";
    const double heights = lumaDeviation(renderRadiance(doc, library()));
    detail["combine"] = "normals";
    const double normals = lumaDeviation(renderRadiance(doc, library()));
    std::printf("[ measure ] detail shading deviation: heights %.5f, averaged normals %.5f\n",
                heights, normals);
    EXPECT_GT(heights, 0.01) << "the bumps must show";
    EXPECT_LT(normals, 0.8 * heights) << "averaged normals must flatten the bumps";
    // One tile: the average of one normal is that normal, so both agree.
    detail["tiles"] = nlohmann::json::parse(R"([{"scale": 3, "weight": 1}])");
    detail["combine"] = "heights";
    const ImageF one = renderRadiance(doc, library());
    detail["combine"] = "normals";
    const ImageF oneAveraged = renderRadiance(doc, library());
    double worst = 0.0;
    for (size_t i = 0; i < one.pixels.size(); ++i)
        worst = std::max(worst, double(std::abs(one.pixels[i] - oneAveraged.pixels[i])));
    EXPECT_LT(worst, 1e-4) << "with one tile the two ways must agree";
}

// On a plane the stretch is the same everywhere, so its blurred levels equal the raw one
// and the switch changes nothing; on a sphere (stretch varies with latitude) it does.
TEST_F(ComparisonSwitch, RawStretchPerLevelMattersOnlyWhereTheStretchVaries) {
    nlohmann::json doc = flatPlaneScene(48, 128);
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    doc["materials"]["skin"]["albedo"] = {0.8, 0.5, 0.4};
    doc["units_mm"] = 0.5;
    doc["lights"][0]["shadow"] = false;
    doc["render"]["blurred_stretch"] = true;
    const ImageF planeBlurred = renderRadiance(doc, library());
    doc["render"]["blurred_stretch"] = false;
    const ImageF planeRaw = renderRadiance(doc, library());
    double planeWorst = 0.0;
    for (size_t i = 0; i < planeRaw.pixels.size(); ++i)
        planeWorst =
            std::max(planeWorst, double(std::abs(planeRaw.pixels[i] - planeBlurred.pixels[i])));

    nlohmann::json sphere = doc;
    sphere["objects"][0]["mesh"] = "builtin:sphere";
    sphere["objects"][0]["transform"]["scale"] = 40;
    sphere["lights"][0]["to_light"] = {1.0, 0.3, 0.4};
    sphere["render"]["blurred_stretch"] = true;
    const ImageF sphereBlurred = renderRadiance(sphere, library());
    sphere["render"]["blurred_stretch"] = false;
    const ImageF sphereRaw = renderRadiance(sphere, library());
    double sphereSum = 0.0;
    for (size_t i = 0; i < sphereRaw.pixels.size(); ++i)
        sphereSum += std::abs(sphereRaw.pixels[i] - sphereBlurred.pixels[i]);
    std::printf(
        "[ measure ] raw vs blurred stretch: plane max |diff| %.2e, sphere sum |diff| %.4f\n",
        planeWorst, sphereSum);
    EXPECT_LT(planeWorst, 2e-3) << "uniform stretch: raw and blurred levels agree";
    EXPECT_GT(sphereSum, 1e-3) << "varying stretch: level k must use its own stretch";
}

}  // namespace
}  // namespace dermis::test
