// The GL layer: move-only ownership, labels, and every embedded program builds.
#include <fstream>
#include <type_traits>

#include "dermis/base/Error.h"
#include "dermis/gl/Buffer.h"
#include "dermis/gl/Framebuffer.h"
#include "dermis/gl/Program.h"
#include "dermis/gl/Texture.h"
#include "gpu/GpuFixture.h"

using namespace dermis;
using dermis::test::GpuTest;
using GlLayer = GpuTest;

static_assert(!std::is_copy_constructible_v<gl::Texture> &&
              !std::is_copy_assignable_v<gl::Texture>);
static_assert(std::is_nothrow_move_constructible_v<gl::Texture> &&
              std::is_nothrow_move_assignable_v<gl::Buffer>);
static_assert(!std::is_copy_constructible_v<gl::Program>);

TEST_F(GlLayer, MoveTransfersOwnershipAndDestructionDeletes) {
    GLuint id = 0;
    {
        gl::Texture a({.internalFormat = GL_RGBA8, .width = 4, .height = 4}, "move test");
        id = a.id();
        ASSERT_NE(id, 0u);
        EXPECT_TRUE(glIsTexture(id));
        gl::Texture b = std::move(a);
        EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): the empty state is the contract
        EXPECT_EQ(b.id(), id);
        EXPECT_TRUE(glIsTexture(id));
        gl::Texture c;
        c = std::move(b);
        EXPECT_EQ(b.id(), 0u);  // NOLINT(bugprone-use-after-move)
        EXPECT_EQ(c.id(), id);
        EXPECT_EQ(c.width(), 4);
    }
    EXPECT_FALSE(glIsTexture(id));  // deleted exactly once, by the last owner

    gl::Buffer buffer(16, nullptr, GL_DYNAMIC_STORAGE_BIT, "buffer");
    const GLuint bufferId = buffer.id();
    gl::Buffer other(16, nullptr, GL_DYNAMIC_STORAGE_BIT, "other");
    const GLuint otherId = other.id();
    other = std::move(buffer);  // the old name of `other` is released on assignment
    EXPECT_FALSE(glIsBuffer(otherId));
    EXPECT_TRUE(glIsBuffer(bufferId));
    const GLuint released = other.release();
    EXPECT_EQ(other.id(), 0u);
    glDeleteBuffers(1, &released);
}

TEST_F(GlLayer, ObjectsCarryDebugLabels) {
    gl::Texture t({.internalFormat = GL_R8, .width = 2, .height = 2}, "irradiance 0");
    char label[64] = {};
    GLsizei length = 0;
    glGetObjectLabel(GL_TEXTURE, t.id(), sizeof label, &length, label);
    EXPECT_STREQ(label, "irradiance 0");
}

TEST_F(GlLayer, EveryEmbeddedProgramCompilesAndLinks) {
    // Each pass builds its programs in its constructor; a Renderer builds them all.
    auto doc = test::flatPlaneScene(8, 32);
    doc["lights"][0]["shadow"] = true;
    doc["materials"]["skin"]["profile"] = "gpu-gems-3";
    doc["render"]["seams"] = "dilate";
    EXPECT_NO_THROW({
        Renderer r(parseScene(doc, {}), library());
        r.render();
    });
    // And every file is reachable through the library (includes resolve).
    for (const auto& s : gl::embeddedShaders()) EXPECT_NO_THROW(library().expand(s.path)) << s.path;
}

TEST_F(GlLayer, ShaderErrorsNameTheFileAndLine) {
    gl::ShaderLibrary lib;  // embedded only
    const auto expanded = lib.expand("composite/composite.frag");
    EXPECT_NE(expanded.text.find("#line 100001"), std::string::npos);  // the first include: file 1
    const std::string log = "0:12(5): error: x\n0:300007(1): error: y\n0(200003) : error z";
    const std::string annotated = gl::ShaderLibrary::annotateLog(log, expanded.files);
    EXPECT_NE(annotated.find("composite/composite.frag:12(5)"), std::string::npos) << annotated;
    EXPECT_NE(annotated.find(expanded.files[3] + ":7(1)"), std::string::npos) << annotated;
    EXPECT_NE(annotated.find(expanded.files[2] + "(3) : error z"), std::string::npos) << annotated;
}

TEST_F(GlLayer, CompileErrorThrowsWithFileNameAndDriverLog) {
    const auto dir = test::scratchDir("BrokenShader");
    std::filesystem::create_directories(dir / "blur");
    std::ofstream(dir / "blur" / "separable.frag")
        << "out vec4 c;\nvoid main() {\n  c = vec4(undefinedThing);\n}\n";
    gl::ShaderLibrary lib(dir);
    try {
        gl::Program(lib, {.label = "broken",
                          .vertex = "common/fullscreen.vert",
                          .fragment = "blur/separable.frag"});
        FAIL() << "a broken shader built";
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("blur/separable.frag"), std::string::npos) << msg;
        EXPECT_NE(msg.find("undefinedThing"), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    }
}

TEST_F(GlLayer, CompileErrorInAnIncludeNamesTheIncludedFile) {
    const auto dir = test::scratchDir("BrokenInclude");
    std::filesystem::create_directories(dir / "common");
    {
        std::ofstream out(dir / "common" / "material.glsl");
        out << gl::ShaderLibrary().source("common/material.glsl")
            << "\nfloat brokenHere = undefinedSymbol;\n";
    }
    gl::ShaderLibrary lib(dir);
    try {
        gl::Program(lib, {.label = "broken",
                          .vertex = "irradiance/uv_space.vert",
                          .fragment = "irradiance/irradiance.frag"});
        FAIL() << "a broken include built";
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("common/material.glsl:"), std::string::npos) << msg;
        EXPECT_NE(msg.find("undefinedSymbol"), std::string::npos) << msg;
    }
}

TEST_F(GlLayer, FramebufferIsCheckedWhenBuiltAndRefusesFeedback) {
    gl::Texture colour({.internalFormat = GL_RGBA16F, .width = 8, .height = 8}, "colour");
    gl::Texture other({.internalFormat = GL_RGBA16F, .width = 8, .height = 8}, "other");
    gl::Framebuffer fb({{GL_COLOR_ATTACHMENT0, &colour}}, "test target");
    EXPECT_EQ(fb.width(), 8);
    EXPECT_NO_THROW(fb.checkNotSampling({&other}));
    EXPECT_THROW(fb.checkNotSampling({&other, &colour}), Error);
    // A depth texture as a colour attachment is incomplete: refused when built, by label.
    gl::Texture depth({.internalFormat = GL_DEPTH_COMPONENT32F, .width = 8, .height = 8}, "depth");
    try {
        gl::Framebuffer bad({{GL_COLOR_ATTACHMENT0, &depth}}, "bad target");
        FAIL() << "an incomplete framebuffer was built";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("bad target"), std::string::npos) << e.what();
    }
    glGetError();  // the incomplete attachment may leave an error behind
}

TEST_F(GlLayer, UnknownUniformNameIsAnErrorUnderStrictChecks) {
    ASSERT_TRUE(gl::strictUniformChecks())
        << "the GPU tests run with strict uniform checks (GpuFixture.h)";
    gl::Program p(
        library(),
        {.label = "output", .vertex = "common/fullscreen.vert", .fragment = "output/output.frag"});
    EXPECT_TRUE(p.declaredUniforms().contains("uExposureScale"));
    EXPECT_NO_THROW(p.set("uExposureScale", 1.0f));
    try {
        p.set("uExposureScael", 1.0f);
        FAIL() << "a misspelt uniform was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("uExposureScael"), std::string::npos) << e.what();
    }
}
