// `dermis compare`: the JSON it prints for images made here (identical, a known shift, an
// HDR pair), the heat map it writes, its mask, and its refusals (docs/compare.md).
#include <limits>
#include <nlohmann/json.hpp>

#include "CliTestUtil.h"
#include "dermis/base/FileIo.h"
#include "dermis/io/image/ImageFile.h"

using namespace dermis::clitest;
using dermis::test::runDermis;

namespace {

// A 32×24 grey ramp, each channel v + offset (0..255).
void writeRamp(const fs::path& p, int offset, int width = 32) {
    dermis::Image8 im{width, 24, 3, std::vector<uint8_t>(size_t(width) * 24 * 3)};
    for (size_t i = 0; i < size_t(width) * 24; ++i)
        for (int c = 0; c < 3; ++c)
            im.pixels[i * 3 + size_t(c)] =
                uint8_t(std::clamp(int(40 + 6 * (i % size_t(width))) + offset, 0, 255));
    dermis::io::writePng(p, im);
}

nlohmann::json compareJson(const std::string& args) {
    const auto r = runDermis("compare " + args + " --json");
    EXPECT_EQ(r.exitCode, 0) << trace(r);
    return nlohmann::json::parse(r.out);
}

}  // namespace

TEST(CliCompare, IdenticalPngsGiveZeroErrorAndNoPsnr) {
    const fs::path dir = testDir();
    writeRamp(dir / "a.png", 0);
    const nlohmann::json j = compareJson(q(dir / "a.png") + " " + q(dir / "a.png"));
    EXPECT_EQ(j["flip"].get<double>(), 0.0);
    EXPECT_EQ(j["rel_mse"].get<double>(), 0.0);
    EXPECT_EQ(j["ssim"].get<double>(), 1.0);
    EXPECT_TRUE(j["psnr"].is_null());
    EXPECT_EQ(j["width"], 32);
    EXPECT_EQ(j["hdr"], false);
}

TEST(CliCompare, AShiftOfTenCodesReadsAsSuch) {
    const fs::path dir = testDir();
    writeRamp(dir / "a.png", 0);
    writeRamp(dir / "b.png", 10);
    const nlohmann::json j = compareJson(q(dir / "a.png") + " " + q(dir / "b.png"));
    // Every value 10/255 higher (none clips): MSE exactly (10/255)², PSNR 28.13 dB.
    EXPECT_NEAR(j["mse"].get<double>(), (10.0 / 255) * (10.0 / 255), 1e-8);  // float values
    EXPECT_NEAR(j["psnr"].get<double>(), 20 * std::log10(25.5), 1e-6);
    EXPECT_GT(j["flip"].get<double>(), 0.01);
    EXPECT_LT(j["flip"].get<double>(), 0.3);
    EXPECT_LT(j["ssim"].get<double>(), 1.0);
    // The plain text says the same.
    const auto r = runDermis("compare " + q(dir / "a.png") + " " + q(dir / "b.png"));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    EXPECT_NE(r.out.find("LDR-FLIP"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("28.13 dB"), std::string::npos) << r.out;
}

TEST(CliCompare, HeatMapAndMask) {
    const fs::path dir = testDir();
    writeRamp(dir / "a.png", 0);
    writeRamp(dir / "b.png", 30);
    const auto r = runDermis("compare " + q(dir / "a.png") + " " + q(dir / "b.png") +
                             " --heatmap " + q(dir / "heat.png"));
    ASSERT_EQ(r.exitCode, 0) << trace(r);
    const dermis::Image8 heat = dermis::io::loadImage8(dir / "heat.png");
    EXPECT_EQ(heat.width, 32);
    EXPECT_EQ(heat.height, 24);
    // A visible difference everywhere: no pixel of the map is black (error 0).
    size_t black = 0;
    for (size_t i = 0; i < heat.pixels.size(); i += size_t(heat.channels))
        black += heat.pixels[i] == 0 && heat.pixels[i + 1] == 0 && heat.pixels[i + 2] == 0;
    EXPECT_EQ(black, 0u);
    // A mask of the left half: only its pixels count.
    dermis::Image8 mask{32, 24, 1, std::vector<uint8_t>(32 * 24, 0)};
    for (size_t i = 0; i < mask.pixels.size(); ++i) mask.pixels[i] = (i % 32) < 16 ? 255 : 0;
    dermis::io::writePng(dir / "mask.png", mask);
    const nlohmann::json all = compareJson(q(dir / "a.png") + " " + q(dir / "b.png"));
    const nlohmann::json left =
        compareJson(q(dir / "a.png") + " " + q(dir / "b.png") + " --mask " + q(dir / "mask.png"));
    EXPECT_NE(all["flip"].get<double>(), left["flip"].get<double>());
    EXPECT_NEAR(left["mse"].get<double>(), (30.0 / 255) * (30.0 / 255), 1e-7);  // float values
}

TEST(CliCompare, ExrPairsUseHdrFlip) {
    const fs::path dir = testDir();
    dermis::ImageF a{24, 16, 3, std::vector<float>(24 * 16 * 3, 0.2f)};
    for (size_t i = 0; i < 24; ++i) a.pixels[i * 3] = 40.0f;  // a bright first row
    dermis::ImageF b = a;
    b.pixels[0] = 20.0f;
    dermis::io::writeExr(dir / "a.exr", a);
    dermis::io::writeExr(dir / "b.exr", b);
    const nlohmann::json j = compareJson(q(dir / "a.exr") + " " + q(dir / "b.exr"));
    EXPECT_EQ(j["hdr"], true);
    EXPECT_GE(j["exposures"].get<int>(), 2);
    EXPECT_GT(j["flip"].get<double>(), 0.0);
    EXPECT_LT(j["start_exposure"].get<double>(), j["stop_exposure"].get<double>());
}

TEST(CliCompare, RefusesInOneLine) {
    const fs::path dir = testDir();
    writeRamp(dir / "a.png", 0);
    writeRamp(dir / "wide.png", 0, 40);
    dermis::io::writeExr(dir / "a.exr", dermis::ImageF{32, 24, 3, std::vector<float>(32 * 24 * 3)});
    writeText(dir / "notes.txt", "x");
    expectBadInput(dir, {"sizes",
                         "compare " + q(dir / "a.png") + " " + q(dir / "wide.png"),
                         "wide.png",
                         {"32x24", "40x24", "one size"},
                         {}});
    expectBadInput(dir, {"formats",
                         "compare " + q(dir / "a.png") + " " + q(dir / "a.exr"),
                         "a.exr",
                         {"two pngs or two exrs"},
                         {}});
    expectBadInput(dir, {"extension",
                         "compare " + q(dir / "notes.txt") + " " + q(dir / "a.png"),
                         "notes.txt",
                         {".png", ".exr"},
                         {}});
    expectBadInput(dir, {"missing",
                         "compare " + q(dir / "a.png") + " " + q(dir / "none.png"),
                         "none.png",
                         {"not found|no such|cannot"},
                         {}});
    // Hostile inputs: a mask of another size, a mask that selects nothing, a truncated PNG,
    // an EXR holding a NaN, a one-channel EXR.
    dermis::io::writePng(dir / "small-mask.png",
                         dermis::Image8{16, 24, 1, std::vector<uint8_t>(16 * 24, 255)});
    dermis::io::writePng(dir / "black-mask.png",
                         dermis::Image8{32, 24, 1, std::vector<uint8_t>(32 * 24, 0)});
    expectBadInput(dir, {"mask size",
                         "compare " + q(dir / "a.png") + " " + q(dir / "a.png") + " --mask " +
                             q(dir / "small-mask.png"),
                         "small-mask.png",
                         {"16x24", "32x24"},
                         {}});
    expectBadInput(dir, {"empty mask",
                         "compare " + q(dir / "a.png") + " " + q(dir / "a.png") + " --mask " +
                             q(dir / "black-mask.png"),
                         "black-mask.png",
                         {"no pixel"},
                         {}});
    {
        const std::vector<uint8_t> png = dermis::base::readFileBytes(dir / "a.png");
        writeText(dir / "cut.png", std::string(png.begin(), png.begin() + long(png.size() / 2)));
    }
    expectBadInput(dir, {"truncated png",
                         "compare " + q(dir / "a.png") + " " + q(dir / "cut.png"),
                         "cut.png",
                         {},
                         {}});
    {
        std::vector<float> px(32 * 24 * 3, 0.5f);
        px[100] = std::numeric_limits<float>::quiet_NaN();
        dermis::io::writeExr(dir / "nan.exr", dermis::ImageF{32, 24, 3, px});
        dermis::io::writeExr(dir / "grey.exr",
                             dermis::ImageF{32, 24, 1, std::vector<float>(32 * 24, 0.5f)});
    }
    expectBadInput(dir, {"nan exr",
                         "compare " + q(dir / "a.exr") + " " + q(dir / "nan.exr"),
                         "nan.exr",
                         {"nan|non-finite|not finite"},
                         {}});
    expectBadInput(dir, {"one-channel exr",
                         "compare " + q(dir / "grey.exr") + " " + q(dir / "a.exr"),
                         "grey.exr",
                         {"1 channel", "RGB"},
                         {}});
    expectBadInput(dir, {"heat map format",
                         "compare " + q(dir / "a.png") + " " + q(dir / "a.png") + " --heatmap " +
                             q(dir / "heat.jpg"),
                         "heat.jpg",
                         {".png"},
                         dir / "heat.jpg"});
}
