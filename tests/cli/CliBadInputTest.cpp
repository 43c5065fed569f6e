// Bad inputs (README §Commands): every one gets a one-line message on stderr that names the
// file and the problem and a non-zero exit, never a crash, never a half-written output.
// Each check goes through expectBadInput (CliTestUtil.h), which also fails when the run
// leaves anything behind in the test's folder (the output, a temporary).
#include "CliTestUtil.h"

using namespace dermis::clitest;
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

// Usage errors are CLI11's (its own message and exit code, README §Commands leaves them to
// the parser): still non-zero, no crash, a message that names the option, no output.
void expectUsageError(const fs::path& dir, const std::string& what, const std::string& args,
                      const std::string& option, const fs::path& out) {
    SCOPED_TRACE("usage error: " + what + "\n  dermis " + args);
    const auto before = listTree(dir);
    const auto r = runDermis(args);
    const auto after = listTree(dir);
    const std::string trace =
        "\n  exit " + std::to_string(r.exitCode) + "\n  stderr: [" + r.err + "]";
    EXPECT_NE(r.exitCode, 0) << trace;
    EXPECT_LT(r.exitCode, 128) << "killed by a signal" << trace;
    EXPECT_NE(r.err.find(option), std::string::npos) << "the message must name " << option << trace;
    EXPECT_FALSE(fs::exists(out)) << trace;
    EXPECT_EQ(before, after) << "the run left files behind" << trace;
}

}  // namespace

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
    // "A scene without objects parses; dermis render refuses to render it."
    writeText(dir / "empty-scene.json", "{}");
    expectBadInput(dir, {"scene without objects",
                         render(dir / "empty-scene.json", out),
                         "empty-scene.json",
                         {"objects"},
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
    expectBadInput(dir, {"bench-plot: unknown image type",
                         "bench-plot " + q(dir / "badpoint.json") + " --out " + q(dir / "p.gif"),
                         "p.gif",
                         {".png or .svg"},
                         dir / "p.gif"});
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
