// Hostile inputs through the executable (README §Commands): each ends in one line on stderr
// that names the file and the problem, exit code 1, nothing written; or, where the input
// is legal, it works. Inputs are made here, small (a claim of 2^28 vertices is a
// 600-byte glTF whose accessor says so); every check runs in well under two seconds.
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>

#include "CliTestUtil.h"

using namespace dermis::clitest;
using dermis::test::CommandResult;
using dermis::test::runDermis;

namespace {

std::string render(const fs::path& scene, const fs::path& out, const std::string& extra = "") {
    return "render " + q(scene) + " --out " + q(out) + " -q" + (extra.empty() ? "" : " " + extra);
}

std::string bake(const fs::path& mesh, const fs::path& out, const std::string& extra = "") {
    return "bake ao " + q(mesh) + " --size 8 --rays 4 -q --out " + q(out) +
           (extra.empty() ? "" : " " + extra);
}

// expectBadInput, plus the exit code the brief fixes: 1 (a bad input, not an internal error).
CommandResult expectRefused(const fs::path& dir, const BadInput& b) {
    const CommandResult r = expectBadInput(dir, b);
    EXPECT_EQ(r.exitCode, 1) << b.what << ": " << r.err;
    return r;
}

// Whether this build (and so the dermis it starts) runs under AddressSanitizer
// (DERMIS_SANITIZE=ON, scripts/test-sanitize).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;  // GCC
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;  // clang
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

std::string nested(size_t depth) {
    return std::string(depth, '[') + std::string(depth, ']');
}

const char* const kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n";

// One triangle, its data in a data URI; `positionCount` is what the POSITION accessor
// claims; `top` adds top-level members (each ending in ','); `bufferUri` replaces the
// data URI.
std::string triangleGltf(const std::string& positionCount = "3", const std::string& top = "",
                         const std::string& bufferUri = "", int positionType = 5126) {
    // 36 bytes of positions, 36 of normals, 24 of UVs, all zero but the ones that matter.
    static const char* kData =
        "data:application/octet-stream;base64,"
        "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/"
        "AAAAAAAAAAAAAIA/AAAAAAAAgD8AAIA/AACAPwAAAAAAAAAA";
    return fmt::format(
        R"({{{}"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],)"
        R"("meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2}}}}]}}],)"
        R"("accessors":[{{"bufferView":0,"componentType":{},"count":{},"type":"VEC3"}},)"
        R"({{"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"}},)"
        R"({{"bufferView":2,"componentType":5126,"count":3,"type":"VEC2"}}],)"
        R"("bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":36}},{{"buffer":0,"byteOffset":36,"byteLength":36}},)"
        R"({{"buffer":0,"byteOffset":72,"byteLength":24}}],"buffers":[{{"byteLength":96,"uri":"{}"}}]}})",
        top, positionType, positionCount, bufferUri.empty() ? kData : bufferUri);
}

}  // namespace

// ---- 1. nesting ----------------------------------------------------------------------

TEST(CliHostile, DeepNestingFailsFast) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png", json = dir / "fit.json";
    // Was SIGSEGV (stack overflow copying the JSON).
    writeText(dir / "deep-params.json", "{\"sigma_a\": " + nested(100000) + "}");
    expectRefused(dir, {"params nested 100,000 deep",
                        "fit --params " + q(dir / "deep-params.json") + " --json " + q(json),
                        "deep-params.json",
                        {"nested more than 256 levels"},
                        json});
    // Was 25 s, gigabytes and "internal error: std::bad_alloc".
    writeText(dir / "deep-scene.json", "{\"camera\": " + nested(100000) + "}");
    expectRefused(dir, {"scene nested 100,000 deep",
                        render(dir / "deep-scene.json", out),
                        "deep-scene.json",
                        {"nested more than 256 levels"},
                        out});
    writeScene(dir / "scene.json", planeScene());
    expectRefused(dir,
                  {"--set value nested 60,000 deep",
                   render(dir / "scene.json", out, "--set " + q("camera.eye=" + nested(60000))),
                   "--set",
                   {"camera.eye", "nested more than 256 levels"},
                   out});
}

// ---- 2. std::bad_alloc that named no file ------------------------------------------

TEST(CliHostile, GltfBufferUriNamingAFolder) {
    const fs::path dir = testDir();
    const fs::path out = dir / "ao.png";
    fs::create_directory(dir / "sub");
    writeText(dir / "folder.gltf", triangleGltf("3", "", "sub"));
    expectRefused(dir, {"buffer uri names a folder",
                        bake(dir / "folder.gltf", out),
                        "folder.gltf",
                        {"sub: is a folder"},
                        out});
}

TEST(CliHostile, GltfAccessorClaimingTwoToThe28Vertices) {
    const fs::path dir = testDir();
    const fs::path out = dir / "ao.png";
    writeText(dir / "claim.gltf", triangleGltf("268435456"));
    ASSERT_LT(fs::file_size(dir / "claim.gltf"), 1000u);
    const BadInput refused{"POSITION claims 2^28 vertices",
                           bake(dir / "claim.gltf", out),
                           "claim.gltf",
                           {"accessor 0 (POSITION) reads bytes", "truncated"},
                           out};
    if (kAddressSanitizer) {
        // ASan reserves terabytes of address space for its shadow memory at start-up, so
        // under a 1 GiB RLIMIT_AS the dermis it starts dies before main ("Failed to mmap").
        // The refusal is checked here; the limit and the time in the normal build.
        expectRefused(dir, refused);
        GTEST_SKIP() << "the 1 GiB RLIMIT_AS part cannot run under AddressSanitizer (its "
                        "shadow memory needs terabytes of address space); it runs in the "
                        "normal build";
    }
    // The check must come before the allocation (3 GiB of zeros before, then the error
    // after ~10 s): under a 1 GiB address-space limit the old order was std::bad_alloc.
    rlimit old{};
    ASSERT_EQ(::getrlimit(RLIMIT_AS, &old), 0);
    rlimit limited = old;
    limited.rlim_cur = std::min<rlim_t>(old.rlim_max, rlim_t(1) << 30);
    ASSERT_EQ(::setrlimit(RLIMIT_AS, &limited), 0);
    const auto start = std::chrono::steady_clock::now();
    expectRefused(dir, refused);
    ::setrlimit(RLIMIT_AS, &old);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
}

TEST(CliHostile, DevicesAreNotRead) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png", json = dir / "fit.json";
    expectRefused(dir, {"render /dev/zero",
                        "render /dev/zero --out " + q(out),
                        "/dev/zero",
                        {"not a regular file"},
                        out});
    expectRefused(dir, {"fit --params /dev/zero",
                        "fit --params /dev/zero --json " + q(json),
                        "/dev/zero",
                        {"not a regular file"},
                        json});
    // The asset search takes regular files only, so a mesh linked to /dev/zero is not
    // found (tests/unit/io/HostileInputTest.cpp: the loader refuses it as well).
    fs::create_symlink("/dev/zero", dir / "zero.obj");
    expectRefused(dir, {"mesh linked to /dev/zero",
                        bake(dir / "zero.obj", dir / "ao.png"),
                        "zero.obj",
                        {"not found|not a regular file"},
                        dir / "ao.png"});
    fs::remove(dir / "zero.obj");
    // Over the size limit (a sparse file: no blocks on disk).
    writeText(dir / "huge.json", "{}");
    fs::resize_file(dir / "huge.json", (uint64_t(256) << 20) + 1);
    expectRefused(dir, {"scene over 256 MiB",
                        render(dir / "huge.json", out),
                        "huge.json",
                        {"too large", "256 MiB"},
                        out});
    fs::remove(dir / "huge.json");
}

// ---- 3. what a glTF may ask for --------------------------------------------------------

TEST(CliHostile, GltfRequiredExtensionAndEscapingUris) {
    const fs::path dir = testDir();
    const fs::path out = dir / "ao.png";
    writeText(
        dir / "ext.gltf",
        triangleGltf("3",
                     R"("extensionsUsed":["EXT_unknown"],"extensionsRequired":["EXT_unknown"],)"));
    expectRefused(dir, {"unsupported required extension",
                        bake(dir / "ext.gltf", out),
                        "ext.gltf",
                        {"requires extension 'EXT_unknown'", "does not support"},
                        out});
    fs::create_directory(dir / "m");
    writeText(dir / "m" / "escape.gltf", triangleGltf("3", "", "../../etc/passwd"));
    expectRefused(dir, {"buffer uri ../../etc/passwd",
                        bake(dir / "m" / "escape.gltf", out),
                        "escape.gltf",
                        {"'../../etc/passwd' leaves the glTF file's folder"},
                        out});
    writeText(dir / "m" / "abs.gltf", triangleGltf("3", "", "/etc/passwd"));
    expectRefused(dir, {"buffer uri /etc/passwd",
                        bake(dir / "m" / "abs.gltf", out),
                        "abs.gltf",
                        {"absolute path"},
                        out});
}

// ---- 4. OBJ ------------------------------------------------------------------------------

TEST(CliHostile, ObjNumbersIndicesAndNames) {
    const fs::path dir = testDir();
    const fs::path out = dir / "ao.png";
    writeText(dir / "nan.obj",
              std::string(kTriangleObj) + "  v nan nan nan\nf 1/1/1 2/2/1 4/3/1\n");
    expectRefused(
        dir,
        {"indented v nan nan nan", bake(dir / "nan.obj", out), "nan.obj", {"line 8", "nan"}, out});
    writeText(dir / "index.obj",
              std::string(kTriangleObj) + "f 1/1/1 2/2/1 99999999999999999999/3/1\n");
    expectRefused(dir, {"face index 99999999999999999999",
                        bake(dir / "index.obj", out),
                        "index.obj",
                        {"line 8", "face index", "out of range"},
                        out});
    writeText(dir / "digits.obj", "v 1" + std::string(1000000, '0') + " 0 0\n" + kTriangleObj +
                                      "f 2/1/1 3/2/1 4/3/1\n");
    const auto r = expectRefused(dir, {"a 10^6-digit number",
                                       bake(dir / "digits.obj", out),
                                       "digits.obj",
                                       {"line 1", "..."},
                                       out});
    EXPECT_LT(r.err.size(), 300u);
    writeText(dir / "two\nlines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
    expectRefused(dir, {"mesh name with a newline",
                        bake(dir / "two\nlines.obj", out),
                        "two\\nlines.obj",
                        {"texcoord_0"},
                        out});
}

// ---- 5. profiles that cannot be renormalised --------------------------------------------

TEST(CliHostile, ProfileChannelWithOnlyZeroWeights) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    auto doc = planeScene();
    doc["materials"]["skin"]["profile"] =
        nlohmann::json::parse(R"({"gaussians":[{"variance_mm2":0.1,"weights":[1,0,1]}]})");
    writeScene(dir / "zero.json", doc);
    expectRefused(dir, {"green weights all 0",
                        render(dir / "zero.json", out),
                        "zero.json",
                        {"materials.skin.profile.gaussians", "every green weight is 0"},
                        out});
    // dermis fit does not write such a profile: green's profile underflows to 0 on every
    // fit sample, so its weights come out all 0 (exit 0 and a profile before).
    const fs::path json = dir / "fit.json";
    expectRefused(
        dir, {"fit with an all-zero channel",
              "fit --model dipole --sigma-a 0.1,1e6,0.1 --sigma-s 1 --count 2 -q --json " + q(json),
              "fit",
              {"green weights are all 0"},
              json});
}

// ---- 6. quantized POSITION ----------------------------------------------------------------

TEST(CliHostile, QuantizedPositionWithoutTheExtension) {
    const fs::path dir = testDir();
    const fs::path out = dir / "ao.png";
    writeText(dir / "ushort.gltf", triangleGltf("3", "", "", 5123));
    const auto r = expectRefused(dir, {"UNSIGNED_SHORT POSITION",
                                       bake(dir / "ushort.gltf", out),
                                       "ushort.gltf",
                                       {"POSITION must be FLOAT unless", "KHR_mesh_quantization"},
                                       out});
    EXPECT_EQ(r.err.find("TEXCOORD"), std::string::npos) << r.err;
}

// ---- 7. output files -----------------------------------------------------------------------

TEST(CliHostile, LongOutputNameIsLegal) {
    const fs::path dir = testDir();
    writeScene(dir / "scene.json", planeScene());
    const fs::path out = dir / (std::string(240, 'o') + ".png");  // 244 bytes
    const auto r = runDermis(render(dir / "scene.json", out));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_regular_file(out));
    EXPECT_EQ(listTree(dir).size(), 2u) << "only scene.json and the output";
}

TEST(CliHostile, OutputThroughSymlinks) {
    const fs::path dir = testDir();
    // To /dev/full: ENOSPC, exit 1, the link still a link.
    fs::create_symlink("/dev/full", dir / "full.json");
    const auto before = listTree(dir);
    auto r = runDermis("fit --preset marble --count 2 -q --json " + q(dir / "full.json"));
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(lineCount(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("full.json: cannot write (No space left on device)"), std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::is_symlink(dir / "full.json"));
    EXPECT_EQ(listTree(dir), before);
    // To a regular file: the file replaced, the link kept.
    writeText(dir / "target.json", "old");
    fs::create_symlink("target.json", dir / "link.json");
    r = runDermis("fit --preset marble --count 2 -q --json " + q(dir / "link.json"));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
    EXPECT_NE(readAll(dir / "target.json").find("gaussians"), std::string::npos);
}

// ---- 8. messages that named nothing or the wrong thing ------------------------------------

TEST(CliHostile, FitParamsErrorsStartWithTheFile) {
    const fs::path dir = testDir();
    const fs::path json = dir / "fit.json";
    writeText(dir / "neg.json", R"({"model": "dipole", "sigma_a": -0.1, "sigma_s_prime": 1})");
    auto r = expectRefused(dir, {"negative sigma_a in params",
                                 "fit --params " + q(dir / "neg.json") + " --json " + q(json),
                                 "neg.json",
                                 {"sigma_a"},
                                 json});
    EXPECT_EQ(r.err.rfind("dermis: " + (dir / "neg.json").string() + ": ", 0), 0u) << r.err;
    writeText(dir / "nosigma.json", R"({"model": "dipole", "sigma_s_prime": 1})");
    r = expectRefused(dir, {"params without sigma_a",
                            "fit --params " + q(dir / "nosigma.json") + " --json " + q(json),
                            "nosigma.json",
                            {"sigma_a is required"},
                            json});
    EXPECT_EQ(r.err.rfind("dermis: " + (dir / "nosigma.json").string() + ": ", 0), 0u) << r.err;
    writeText(dir / "pairs.json",
              R"({"model": "multipole", "sigma_a": 0.1, "sigma_s_prime": 1, "thickness_mm": 5,
                                      "dipole_pairs": 10000000000})");
    r = expectRefused(dir, {"dipole_pairs out of int",
                            "fit --params " + q(dir / "pairs.json") + " --json " + q(json),
                            "pairs.json",
                            {"dipole_pairs", "10000000000"},
                            json});
    EXPECT_EQ(r.err.rfind("dermis: " + (dir / "pairs.json").string() + ": ", 0), 0u) << r.err;
}

TEST(CliHostile, BakeSeedMustBeInRange) {
    const fs::path dir = testDir();
    const fs::path out = dir / "ao.png";
    writeText(dir / "tri.obj", std::string(kTriangleObj) + "f 1/1/1 2/2/1 3/3/1\n");
    expectRefused(
        dir,
        {"--seed -1", bake(dir / "tri.obj", out, "--seed -1"), "--seed", {"'-1'", "integer"}, out});
    expectRefused(dir, {"--seed 2^64",
                        bake(dir / "tri.obj", out, "--seed 18446744073709551616"),
                        "--seed",
                        {"out of range"},
                        out});
    const auto r = runDermis(bake(dir / "tri.obj", out, "--seed 18446744073709551615"));
    EXPECT_EQ(r.exitCode, 0) << r.err;
}

TEST(CliHostile, SetNumberThatOverflowsIsOutOfRange) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    writeScene(dir / "scene.json", planeScene());
    const auto r = expectRefused(dir, {"--set units_mm=1e999",
                                       render(dir / "scene.json", out, "--set units_mm=1e999"),
                                       "--set",
                                       {"units_mm", "out of range"},
                                       out});
    EXPECT_EQ(r.err.find("got string"), std::string::npos) << r.err;
}
