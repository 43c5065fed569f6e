// Bad and hostile inputs through the executable (README §Commands): each ends in one line
// on stderr that names the file and the problem and a non-zero exit (1 for a bad input),
// never a crash, never a half-written output; or, where the input is legal, it works.
// Each check goes through expectBadInput (CliTestUtil.h), which also fails when the run
// leaves anything behind in the test's folder (the output, a temporary). Hostile inputs
// are made here, small (a claim of 2^28 vertices is a 600-byte glTF whose accessor says
// so); every check runs in well under two seconds.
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

// Writes the plane scene (with `edit` applied) to DIR/NAME and returns its path.
template <typename Edit>
fs::path sceneFile(const fs::path& dir, const std::string& name, Edit edit) {
    auto doc = planeScene();
    edit(doc);
    writeScene(dir / name, doc);
    return dir / name;
}
fs::path sceneFile(const fs::path& dir, const std::string& name = "scene.json") {
    return sceneFile(dir, name, [](nlohmann::json&) {});
}

std::string render(const fs::path& scene, const fs::path& out, const std::string& extra = "") {
    return "render " + q(scene) + " --out " + q(out) + (extra.empty() ? "" : " " + extra);
}

// A triangle OBJ with the given lines for positions, UVs, normals and faces.
std::string objText(const std::string& v0, bool uvs, bool normals,
                    const std::string& vt0 = "vt 0 0", const std::string& vn0 = "vn 0 0 1") {
    std::string s = v0 + "\nv 1 0 0\nv 0 1 0\n";
    if (uvs) s += vt0 + "\nvt 1 0\nvt 0 1\n";
    if (normals) s += vn0 + "\n";
    if (uvs && normals)
        s += "f 1/1/1 2/2/1 3/3/1\n";
    else if (uvs)
        s += "f 1/1 2/2 3/3\n";
    else if (normals)
        s += "f 1//1 2//1 3//1\n";
    else
        s += "f 1 2 3\n";
    return s;
}

// Usage errors (CLI11 finds them): like every bad input, one line that names the option
// and exit status 1 (CLI11's own codes are 104–109, with a second line), no output.
void expectUsageError(const fs::path& dir, const std::string& what, const std::string& args,
                      const std::string& option, const fs::path& out) {
    SCOPED_TRACE("usage error: " + what + "\n  dermis " + args);
    const auto before = listTree(dir);
    const auto r = runDermis(args);
    const auto after = listTree(dir);
    const std::string trace =
        "\n  exit " + std::to_string(r.exitCode) + "\n  stderr: [" + r.err + "]";
    EXPECT_EQ(r.exitCode, 1) << trace;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line" << trace;
    EXPECT_NE(r.err.find(option), std::string::npos) << "the message must name " << option << trace;
    EXPECT_FALSE(fs::exists(out)) << trace;
    EXPECT_EQ(before, after) << "the run left files behind" << trace;
}

std::string renderQuiet(const fs::path& scene, const fs::path& out, const std::string& extra = "") {
    return "render " + q(scene) + " --out " + q(out) + " -q" + (extra.empty() ? "" : " " + extra);
}

std::string bake(const fs::path& mesh, const fs::path& out, const std::string& extra = "") {
    return "bake ao " + q(mesh) + " --size 8 --rays 4 -q --out " + q(out) +
           (extra.empty() ? "" : " " + extra);
}

// expectBadInput, plus the exit code of a bad input: 1 (not an internal error).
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

// ==== bad input ======================================================================

// ---- the scene file ---------------------------------------------------------------

TEST(CliBadScene, MissingSceneFile) {
    const fs::path dir = testDir();
    // docs/scene-format.md: "scenes/missing.json: cannot open scene file".
    expectBadInput(dir, {"render: scene file does not exist",
                         render(dir / "missing.json", dir / "out.png"),
                         "missing.json",
                         {"cannot open|not found|does not exist|no such file"},
                         dir / "out.png"});
    expectBadInput(
        dir, {"bench: scene file does not exist",
              "bench " + q(dir / "missing-bench.json") + " --frames 1 --json " + q(dir / "b.json"),
              "missing-bench.json",
              {"cannot open|not found|does not exist|no such file"},
              dir / "b.json"});
}

TEST(CliBadScene, NotJson) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    writeText(dir / "garbage.json", "this is not JSON at all {]\n\x01\xff\n");
    expectBadInput(
        dir,
        {"garbage", render(dir / "garbage.json", out), "garbage.json", {"not valid JSON"}, out});

    const std::string full = planeScene().dump(2);
    writeText(dir / "truncated.json", full.substr(0, full.size() / 2));
    expectBadInput(dir, {"truncated JSON",
                         render(dir / "truncated.json", out),
                         "truncated.json",
                         {"not valid JSON"},
                         out});

    writeText(dir / "empty.json", "");
    expectBadInput(dir,
                   {"empty file", render(dir / "empty.json", out), "empty.json", {"JSON"}, out});

    writeText(dir / "array.json", "[1, 2, 3]");
    expectBadInput(
        dir,
        {"top level is an array", render(dir / "array.json", out), "array.json", {"object"}, out});

    writeText(dir / "dupkey.json", R"({"units_mm": 1, "units_mm": 2})");
    expectBadInput(dir, {"duplicate key",
                         render(dir / "dupkey.json", out),
                         "dupkey.json",
                         {"units_mm", "duplicate"},
                         out});
}

TEST(CliBadScene, UnknownKeySuggestsTheClosestKey) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path typo = sceneFile(dir, "typo.json", [](nlohmann::json& d) {
        d["render"].erase("irradiance_size");
        d["render"]["irradiance_sise"] = 32;
    });
    expectBadInput(dir,
                   {"irradiance_sise in the file",
                    render(typo, out),
                    "typo.json",
                    {"render.irradiance_sise", "unknown key", "did you mean 'irradiance_size'"},
                    out});

    const fs::path scene = sceneFile(dir);
    expectBadInput(dir, {"unknown key from --set",
                         render(scene, out, "--set lihgts=1"),
                         "scene.json",
                         {"lihgts", "unknown key", "did you mean 'lights'", "--set"},
                         out});
    expectBadInput(dir, {"unknown material key from --set",
                         render(scene, out, "--set materials.skin.mixx=0.5"),
                         "scene.json",
                         {"materials.skin.mixx", "unknown key", "did you mean 'mix'"},
                         out});
}

TEST(CliBadScene, WrongType) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path big =
        sceneFile(dir, "big.json", [](nlohmann::json& d) { d["render"]["width"] = "big"; });
    expectBadInput(dir, {"\"width\": \"big\"",
                         render(big, out),
                         "big.json",
                         {"render.width", "expected an integer", "string"},
                         out});

    const fs::path scene = sceneFile(dir);
    expectBadInput(dir, {"string for a number via --set",
                         render(scene, out, "--set camera.fov_y_deg=wide"),
                         "scene.json",
                         {"camera.fov_y_deg", "expected a number"},
                         out});
    expectBadInput(dir, {"number for a colour via --set",
                         render(scene, out, "--set lights.0.color=2"),
                         "scene.json",
                         {"lights[0].color", "expected"},
                         out});
    expectBadInput(dir, {"number for a boolean via --set",
                         render(scene, out, "--set lights.0.shadow=3"),
                         "scene.json",
                         {"lights[0].shadow", "expected"},
                         out});
}

TEST(CliBadScene, OutOfRange) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path scene = sceneFile(dir);
    expectBadInput(dir, {"negative width",
                         render(scene, out, "--set render.width=-5"),
                         "scene.json",
                         {"render.width", "-5", "must be"},
                         out});
    expectBadInput(dir, {"mix 1.5",
                         render(scene, out, "--set materials.skin.mix=1.5"),
                         "scene.json",
                         {"materials.skin.mix", "1.5", "[0, 1]"},
                         out});
    expectBadInput(dir, {"irradiance_size beyond the parser's bound",
                         render(scene, out, "--set render.irradiance_size=100000"),
                         "scene.json",
                         {"render.irradiance_size", "100000", "must be"},
                         out});
    expectBadInput(dir, {"irradiance_size 0",
                         render(scene, out, "--set render.irradiance_size=0"),
                         "scene.json",
                         {"render.irradiance_size", "must be"},
                         out});
    expectBadInput(dir, {"negative shadow_size",
                         render(scene, out, "--set render.shadow_size=-1"),
                         "scene.json",
                         {"render.shadow_size", "must be"},
                         out});
    expectBadInput(dir, {"negative colour channel",
                         render(scene, out, "--set 'lights[0].color=[1,-0.5,1]'"),
                         "scene.json",
                         {"lights[0].color[1]", "-0.5", ">= 0"},
                         out});
    const fs::path neg =
        sceneFile(dir, "neg-height.json", [](nlohmann::json& d) { d["render"]["height"] = -16; });
    expectBadInput(dir, {"negative height in the file",
                         render(neg, out),
                         "neg-height.json",
                         {"render.height", "must be"},
                         out});
    // irradiance_size within the parser's bound [1, 16384] but above GL_MAX_TEXTURE_SIZE
    // is not tested: llvmpipe's limit is 16384, the same as the parser's, so no value
    // reaches the renderer's own check (Resources.cpp checkTextureSize), and a 16384²
    // target set is several GiB. Note that checkTextureSize's message names the key but
    // not the scene file.
}

TEST(CliBadScene, NonFiniteNumbers) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path scene = sceneFile(dir);
    expectBadInput(dir, {"mix=nan via --set",
                         render(scene, out, "--set materials.skin.mix=nan"),
                         "scene.json",
                         {"materials.skin.mix", "number|nan|finite"},
                         out});
    expectBadInput(dir, {"intensity=inf via --set",
                         render(scene, out, "--set lights.0.intensity=inf"),
                         "scene.json",
                         {"lights[0].intensity", "number|inf|finite"},
                         out});
    // JSON has no NaN/Inf literals; 1e999 overflows a double, 1e39 a float.
    writeText(dir / "overflow.json",
              R"({"lights": [{"intensity": 1e999}], "objects": [{"mesh": "builtin:plane"}]})");
    expectBadInput(dir, {"1e999 in the file",
                         render(dir / "overflow.json", out),
                         "overflow.json",
                         {"1e999|overflow|finite"},
                         out});
    const fs::path f32 = sceneFile(dir, "float-overflow.json",
                                   [](nlohmann::json& d) { d["lights"][0]["intensity"] = 1e39; });
    expectBadInput(dir, {"1e39 in the file",
                         render(f32, out),
                         "float-overflow.json",
                         {"lights[0].intensity", "32-bit float|finite"},
                         out});
}

TEST(CliBadScene, UndefinedMaterialAndNoObjects) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path scene = sceneFile(dir);
    expectBadInput(dir, {"undefined material",
                         render(scene, out, "--set objects.0.material=skn"),
                         "scene.json",
                         {"objects[0].material", "skn", "did you mean 'skin'"},
                         out});
    // docs/scene-format.md: "A scene without objects parses; render, bench, view and
    // gallery refuse to render it, with a message that says how to add an object."
    writeText(dir / "empty-scene.json", "{}");
    expectBadInput(dir, {"scene without objects",
                         render(dir / "empty-scene.json", out),
                         "empty-scene.json",
                         {"no objects", "--set objects.0.mesh="},
                         out});
}

// ---- meshes -------------------------------------------------------------------------

TEST(CliBadMesh, MissingMeshFile) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path scene = sceneFile(
        dir, "scene.json", [](nlohmann::json& d) { d["objects"][0]["mesh"] = "absent.glb"; });
    expectBadInput(dir, {"missing mesh in the file",
                         render(scene, out),
                         "absent.glb",
                         {"objects[0].mesh", "not found"},
                         out});
    expectBadInput(dir, {"missing mesh via --set",
                         render(sceneFile(dir, "plane.json"), out, "--set objects.0.mesh=gone.obj"),
                         "gone.obj",
                         {"objects[0].mesh", "not found"},
                         out});
}

TEST(CliBadMesh, CorruptAndTruncatedGlb) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path scene = sceneFile(dir);
    const char* const corrupt = "cannot parse|corrupt|truncated|invalid";

    std::vector<unsigned char> garbage;
    for (int i = 0; i < 2048; ++i)
        garbage.push_back(static_cast<unsigned char>((i * 73 + 11) & 0xff));
    writeBytes(dir / "garbage.glb", garbage);
    expectBadInput(dir, {"garbage bytes in a .glb",
                         render(scene, out, "--set objects.0.mesh=garbage.glb"),
                         "garbage.glb",
                         {corrupt},
                         out});

    // A GLB header that claims more bytes than the file has, then a cut-off JSON chunk.
    std::vector<unsigned char> header = {
        'g',  'l', 'T', 'F', 2,   0,   0,   0,  0xe8, 0x03, 0, 0,  // length 1000
        0xc8, 0,   0,   0,   'J', 'S', 'O', 'N'};                  // chunk 200, JSON
    for (char c : std::string(R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attri)"))
        header.push_back(static_cast<unsigned char>(c));
    writeBytes(dir / "handmade-truncated.glb", header);
    expectBadInput(dir, {"hand-made truncated .glb",
                         render(scene, out, "--set objects.0.mesh=handmade-truncated.glb"),
                         "handmade-truncated.glb",
                         {corrupt},
                         out});

    writeBytes(dir / "header-only.glb", {'g', 'l', 'T', 'F', 2, 0, 0, 0});
    expectBadInput(dir, {"8-byte .glb",
                         render(scene, out, "--set objects.0.mesh=header-only.glb"),
                         "header-only.glb",
                         {corrupt},
                         out});

    writeText(dir / "empty.glb", "");
    expectBadInput(dir, {"empty .glb",
                         render(scene, out, "--set objects.0.mesh=empty.glb"),
                         "empty.glb",
                         {"empty|cannot parse"},
                         out});

    if (const auto assets = dermis::test::findAssetDir("lee-perry-smith/LeePerrySmith.glb")) {
        const std::string real = readAll(*assets / "lee-perry-smith/LeePerrySmith.glb");
        ASSERT_GT(real.size(), 100u);
        writeText(dir / "head-100-bytes.glb", real.substr(0, 100));
        expectBadInput(dir, {"first 100 bytes of LeePerrySmith.glb",
                             render(scene, out, "--set objects.0.mesh=head-100-bytes.glb"),
                             "head-100-bytes.glb",
                             {corrupt},
                             out});
    }
}

TEST(CliBadMesh, ObjWithoutUvsOrNormals) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path scene = sceneFile(dir);
    writeText(dir / "no-uvs.obj", objText("v 0 0 0", false, true));
    expectBadInput(dir, {"OBJ without vt",
                         render(scene, out, "--set objects.0.mesh=no-uvs.obj"),
                         "no-uvs.obj",
                         {"UV|vt|texcoord"},
                         out});
    expectBadInput(dir, {"bench --animation with --camera-only",
                         "bench " + q(scene) + " --frames 1 --animation --camera-only --json " +
                             q(dir / "b.json"),
                         "",
                         {"--animation", "--camera-only"},
                         dir / "b.json"});
    writeText(dir / "no-normals.obj", objText("v 0 0 0", true, false));
    expectBadInput(dir, {"OBJ without vn",
                         render(scene, out, "--set objects.0.mesh=no-normals.obj"),
                         "no-normals.obj",
                         {"normal"},
                         out});
    writeText(dir / "bare.obj", objText("v 0 0 0", false, false));
    expectBadInput(dir, {"OBJ with neither",
                         render(scene, out, "--set objects.0.mesh=bare.obj"),
                         "bare.obj",
                         {"UV|normal"},
                         out});
    writeText(dir / "no-faces.obj", "v 0 0 0\nv 1 0 0\nvt 0 0\nvn 0 0 1\n");
    expectBadInput(dir, {"OBJ without faces",
                         render(scene, out, "--set objects.0.mesh=no-faces.obj"),
                         "no-faces.obj",
                         {"triangle|face"},
                         out});
    writeText(dir / "bad-index.obj",
              "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 9/1/1\n");
    expectBadInput(dir, {"OBJ face index out of range",
                         render(scene, out, "--set objects.0.mesh=bad-index.obj"),
                         "bad-index.obj",
                         {"index|range|invalid|cannot parse"},
                         out});
}

TEST(CliBadMesh, ObjWithNonFiniteValues) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path scene = sceneFile(dir);
    struct Case {
        const char* file;
        std::string text;
        const char* words;
    };
    const Case cases[] = {
        {"nan-position.obj", objText("v nan 0 0", true, true), "nan|inf|finite"},
        {"inf-position.obj", objText("v inf 0 0", true, true), "nan|inf|finite"},
        {"overflow-position.obj", objText("v 1e999 0 0", true, true), "nan|inf|finite"},
        {"nan-uv.obj", objText("v 0 0 0", true, true, "vt nan 0"), "nan|inf|finite"},
        {"nan-normal.obj", objText("v 0 0 0", true, true, "vt 0 0", "vn nan 0 1"),
         "nan|inf|finite"},
    };
    for (const auto& c : cases) {
        writeText(dir / c.file, c.text);
        expectBadInput(dir, {std::string("OBJ: ") + c.file,
                             render(scene, out, std::string("--set objects.0.mesh=") + c.file),
                             c.file,
                             {c.words},
                             out});
    }
}

// ---- images -------------------------------------------------------------------------

TEST(CliBadImage, MissingCorruptTruncatedAlbedo) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path scene = sceneFile(dir);

    expectBadInput(dir, {"missing albedo",
                         render(scene, out, "--set materials.skin.albedo=no-such.png"),
                         "no-such.png",
                         {"materials.skin.albedo", "not found"},
                         out});

    std::vector<unsigned char> garbage;
    for (int i = 0; i < 600; ++i)
        garbage.push_back(static_cast<unsigned char>((i * 151 + 7) & 0xff));
    writeBytes(dir / "garbage.png", garbage);
    expectBadInput(dir, {"garbage albedo",
                         render(scene, out, "--set materials.skin.albedo=garbage.png"),
                         "garbage.png",
                         {"cannot decode|corrupt|not a png"},
                         out});

    // A PNG with a valid signature and a cut-off body: render a real one first.
    {
        const fs::path real = dir / "real.png";
        const auto r = runDermis(render(scene, real, "--width 16 --height 16 -q"));
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const std::string bytes = readAll(real);
        ASSERT_GT(bytes.size(), 40u);
        writeText(dir / "truncated.png", bytes.substr(0, bytes.size() / 2));
        fs::remove(real);
    }
    expectBadInput(dir, {"truncated albedo",
                         render(scene, out, "--set materials.skin.albedo=truncated.png"),
                         "truncated.png",
                         {"truncated|corrupt|cannot decode"},
                         out});

    writeText(dir / "empty.png", "");
    expectBadInput(dir, {"empty albedo",
                         render(scene, out, "--set materials.skin.albedo=empty.png"),
                         "empty.png",
                         {"empty|cannot decode"},
                         out});

    std::vector<unsigned char> sigOnly = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    writeBytes(dir / "signature-only.png", sigOnly);
    expectBadInput(dir, {"PNG signature only",
                         render(scene, out, "--set materials.skin.normal_map=signature-only.png"),
                         "signature-only.png",
                         {"truncated|corrupt|cannot decode"},
                         out});
}

// ---- --view -------------------------------------------------------------------------

TEST(CliBadView, UnknownView) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path scene = sceneFile(dir);
    expectBadInput(dir, {"--view bogus",
                         render(scene, out, "--view bogus"),
                         "scene.json",
                         {"render.view", "bogus", "final"},
                         out});
    expectBadInput(dir, {"--view blur:99",
                         render(scene, out, "--view blur:99"),
                         "scene.json",
                         {"render.view", "blur:99"},
                         out});
    expectBadInput(dir, {"--view blur:0",
                         render(scene, out, "--view blur:0"),
                         "scene.json",
                         {"render.view", "blur:0"},
                         out});
}

TEST(CliBadView, ViewThisSceneDoesNotHave) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path scene = sceneFile(dir);
    // At 32² over a 100 mm plane the profile resolves levels 0..1 only.
    expectBadInput(dir, {"--view blur:5 beyond this profile's levels",
                         render(scene, out, "--view blur:5"),
                         "scene.json",
                         {"blur:5", "does not exist|level"},
                         out});
    expectBadInput(dir, {"--view irradiance with profile none",
                         render(scene, out, "--view irradiance --set materials.skin.profile=none"),
                         "scene.json",
                         {"irradiance", "none"},
                         out});
}

// ---- the output ---------------------------------------------------------------------

TEST(CliBadOutput, ExtensionFolderAndTarget) {
    const fs::path dir = testDir();
    const fs::path scene = sceneFile(dir);
    expectBadInput(
        dir,
        {"--out x.jpg", render(scene, dir / "x.jpg"), "x.jpg", {".png", ".exr"}, dir / "x.jpg"});
    expectBadInput(dir, {"--out without extension",
                         render(scene, dir / "noext"),
                         "noext",
                         {".png"},
                         dir / "noext"});
    expectBadInput(dir, {"--out in a folder that does not exist",
                         render(scene, dir / "nowhere" / "x.png"),
                         "nowhere",
                         {"does not exist|not found|no such"},
                         dir / "nowhere" / "x.png"});
    // The target is a folder: the write fails after rendering; nothing may be left in it
    // or beside it (the writer's temporary lives in the destination folder).
    fs::create_directories(dir / "taken.png");
    expectBadInput(dir, {"--out names a folder",
                         render(scene, dir / "taken.png"),
                         "taken.png",
                         {"cannot write|folder|directory"},
                         {}});
    EXPECT_TRUE(fs::is_directory(dir / "taken.png"));
}

TEST(CliBadOutput, FailedRenderKeepsAnExistingOutput) {
    const fs::path dir = testDir();
    const fs::path out = dir / "keep.png";
    writeText(out, "previous contents");
    writeText(dir / "no-uvs.obj", objText("v 0 0 0", false, true));
    const fs::path scene = sceneFile(dir);
    const auto before = listTree(dir);
    const auto r = runDermis(render(scene, out, "--set objects.0.mesh=no-uvs.obj"));
    EXPECT_NE(r.exitCode, 0) << r.err;
    EXPECT_EQ(lineCount(r.err), 1u) << r.err;
    EXPECT_EQ(readAll(out), "previous contents")
        << "a failed render must not touch an existing output";
    EXPECT_EQ(listTree(dir), before) << "the failed run left files behind";
}

// ---- usage errors (CLI11) -----------------------------------------------------------

TEST(CliUsage, BadOptionValues) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    const fs::path scene = sceneFile(dir);
    expectUsageError(dir, "--width 0", render(scene, out, "--width 0"), "--width", out);
    expectUsageError(dir, "--height -3", render(scene, out, "--height -3"), "--height", out);
    expectUsageError(dir, "--width abc", render(scene, out, "--width abc"), "--width", out);
    expectUsageError(dir, "no --out", "render " + q(scene), "--out", out);
    expectUsageError(dir, "unknown option", render(scene, out, "--bogus-option"), "--bogus-option",
                     out);
    expectUsageError(dir, "bench --frames 0",
                     "bench " + q(scene) + " --frames 0 --json " + q(dir / "b.json"), "--frames",
                     dir / "b.json");
    expectUsageError(dir, "no subcommand", "", "", out);
    // CLI11 said "A subcommand is required" for a misspelt one.
    expectUsageError(dir, "unknown command", "rendr " + q(scene), "unknown command 'rendr'", out);
    expectUsageError(dir, "--fps nan", render(scene, dir / "f%d.png", "--frames 2 --fps nan"),
                     "--fps", dir / "f0.png");
    expectUsageError(dir, "--time nan", render(scene, out, "--time nan"), "--time", out);
    expectUsageError(dir, "--time 1e999", render(scene, out, "--time 1e999"), "--time", out);
    expectUsageError(dir, "bake ao --size 0",
                     "bake ao " + q(dir / "m.obj") + " --size 0 --out " + q(dir / "ao.png"),
                     "--size", dir / "ao.png");
}

// ---- bench --------------------------------------------------------------------------

TEST(CliBadBench, BenchPlotBadInputsWriteNoImage) {
    const fs::path dir = testDir();
    writeText(dir / "notjson.json", "{\"panels\": [");
    expectBadInput(dir, {"bench-plot: not JSON",
                         "bench-plot " + q(dir / "notjson.json") + " --out " + q(dir / "p.png"),
                         "notjson.json",
                         {"JSON"},
                         dir / "p.png"});
    // A number no double holds used to be an internal error (exit 2) naming no file.
    writeText(dir / "huge.json", R"({"panels": [{"series": [{"points": [[1, 1e999]]}]}]})");
    expectBadInput(dir, {"bench-plot: 1e999",
                         "bench-plot " + q(dir / "huge.json") + " --out " + q(dir / "p.png"),
                         "huge.json",
                         {"JSON"},
                         dir / "p.png"});
    fs::create_directories(dir / "folder.json");
    expectBadInput(dir, {"bench-plot: a folder as the description",
                         "bench-plot " + q(dir / "folder.json") + " --out " + q(dir / "p.png"),
                         "folder.json",
                         {"folder"},
                         dir / "p.png"});
    expectBadInput(dir, {"bench-plot: a missing description",
                         "bench-plot " + q(dir / "missing.json") + " --out " + q(dir / "p.png"),
                         "missing.json",
                         {"not found"},
                         dir / "p.png"});
    writeText(dir / "nopanels.json", R"({"title": "t"})");
    expectBadInput(dir, {"bench-plot: no panels",
                         "bench-plot " + q(dir / "nopanels.json") + " --out " + q(dir / "p.png"),
                         "nopanels.json",
                         {"panels"},
                         dir / "p.png"});
    writeText(dir / "badpoint.json", R"({"panels": [{"series": [{"points": [[1]]}]}]})");
    expectBadInput(dir, {"bench-plot: a point without y",
                         "bench-plot " + q(dir / "badpoint.json") + " --out " + q(dir / "p.png"),
                         "badpoint.json",
                         {"panels[0].series[0].points", "[x, y]"},
                         dir / "p.png"});
    // ±1.7e308 used to overflow the axis's span and draw an empty panel, exit 0.
    writeText(dir / "wide.json",
              R"({"panels": [{"series": [{"points": [[0, -1.7e308], [1, 1.7e308]]}]}]})");
    expectBadInput(dir, {"bench-plot: a range no linear axis spans",
                         "bench-plot " + q(dir / "wide.json") + " --out " + q(dir / "p.png"),
                         "wide.json",
                         {"panels[0].series[0].points", "1e300"},
                         dir / "p.png"});
    expectBadInput(dir, {"bench-plot: unknown image type",
                         "bench-plot " + q(dir / "badpoint.json") + " --out " + q(dir / "p.gif"),
                         "p.gif",
                         {".png or .svg"},
                         dir / "p.gif"});
}

// Points a log axis cannot show (<= 0) used to vanish without a word.
TEST(CliBadBench, BenchPlotSaysWhichPointsALogAxisLeavesOut) {
    const fs::path dir = testDir();
    writeText(dir / "log.json", R"({"panels": [{"log_y": true, "series": [
        {"name": "ms", "points": [[1, 2], [2, 0], [3, -1], [4, 8]]}]}]})");
    const auto r =
        dermis::test::runDermis("bench-plot " + q(dir / "log.json") + " --out " + q(dir / "p.png"));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "p.png"));
    EXPECT_NE(r.err.find("panels[0].series[0] ('ms'): 2 points with a value <= 0 left out of "
                         "the log axis"),
              std::string::npos)
        << r.err;
}

TEST(CliBadBench, BadInputsWriteNoJson) {
    const fs::path dir = testDir();
    const fs::path scene = sceneFile(dir);
    expectBadInput(dir,
                   {"bench --json into a missing folder",
                    "bench " + q(scene) + " --frames 1 --json " + q(dir / "nowhere" / "b.json"),
                    "nowhere",
                    {"does not exist|not found|no such"},
                    dir / "nowhere" / "b.json"});
    expectBadInput(dir, {"bench with a bad --set",
                         "bench " + q(scene) + " --frames 1 --json " + q(dir / "b.json") +
                             " --set materials.skin.mix=2",
                         "scene.json",
                         {"materials.skin.mix", "[0, 1]"},
                         dir / "b.json"});
    writeText(dir / "no-normals.obj", objText("v 0 0 0", true, false));
    expectBadInput(dir, {"bench with a mesh without normals",
                         "bench " + q(scene) + " --frames 1 --json " + q(dir / "b.json") +
                             " --set objects.0.mesh=no-normals.obj",
                         "no-normals.obj",
                         {"normal"},
                         dir / "b.json"});
}

// ==== hostile input ==================================================================

// ---- nesting ----------------------------------------------------------------------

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
                        renderQuiet(dir / "deep-scene.json", out),
                        "deep-scene.json",
                        {"nested more than 256 levels"},
                        out});
    writeScene(dir / "scene.json", planeScene());
    expectRefused(
        dir, {"--set value nested 60,000 deep",
              renderQuiet(dir / "scene.json", out, "--set " + q("camera.eye=" + nested(60000))),
              "--set",
              {"camera.eye", "nested more than 256 levels"},
              out});
}

// ---- std::bad_alloc that named no file ------------------------------------------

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
    // found (tests/hostile/MeshReaderTest.cpp: the loader refuses it as well).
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
                        renderQuiet(dir / "huge.json", out),
                        "huge.json",
                        {"too large", "256 MiB"},
                        out});
    fs::remove(dir / "huge.json");
}

// ---- what a glTF may ask for --------------------------------------------------------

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

// ---- OBJ ------------------------------------------------------------------------------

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

// ---- profiles that cannot be renormalised --------------------------------------------

TEST(CliHostile, ProfileChannelWithOnlyZeroWeights) {
    const fs::path dir = testDir();
    const fs::path out = dir / "out.png";
    auto doc = planeScene();
    doc["materials"]["skin"]["profile"] =
        nlohmann::json::parse(R"({"gaussians":[{"variance_mm2":0.1,"weights":[1,0,1]}]})");
    writeScene(dir / "zero.json", doc);
    expectRefused(dir, {"green weights all 0",
                        renderQuiet(dir / "zero.json", out),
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

// ---- quantized POSITION ----------------------------------------------------------------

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

// ---- output files -----------------------------------------------------------------------

TEST(CliHostile, LongOutputNameIsLegal) {
    const fs::path dir = testDir();
    writeScene(dir / "scene.json", planeScene());
    const fs::path out = dir / (std::string(240, 'o') + ".png");  // 244 bytes
    const auto r = runDermis(renderQuiet(dir / "scene.json", out));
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

// ---- messages that named nothing or the wrong thing ------------------------------------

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
                                       renderQuiet(dir / "scene.json", out, "--set units_mm=1e999"),
                                       "--set",
                                       {"units_mm", "out of range"},
                                       out});
    EXPECT_EQ(r.err.find("got string"), std::string::npos) << r.err;
}
