// dermis_bench_blur: one blur level (a U pass then a V pass) of the blur chain's kernel
// against a bare separable Gaussian, on a headless EGL context (bench/README.md
// §Blur microbenchmark). Per size (RGBA16F, square):
//   reference   bench/shaders/bench/reference_blur.frag: 7 taps at a fixed spacing, one
//               output; no stretch map, no coverage mask, no accumulation
//   chain       BlurChainPass::blurStep as the blur chain runs it: spacing from a stretch
//               map (RG16F), taps masked by the coverage (R8), and the V pass adding
//               weight ⊙ level to the diffusion (a second, blended RGBA16F draw buffer)
//   compute     the reference kernel as a compute shader, each row or column run read into
//               shared memory once (bench/shaders/bench/reference_blur.comp)
// Every variant taps at the same spacing (kSpacingTexels), so they touch the same texels.
// Times are the level's GL timer query (CPU time around glFinish where the driver's
// queries return 0), PassTimer's stall mode, as `dermis bench` times its passes.
// Counters: vs_reference = this variant's time / the reference's, both timed alternately
// in the same run (so load from other processes hits both alike); floor_GBps = the bytes
// the level must move at least (bench/README.md §Bandwidth floor) over its time.
// Before timing, each size checks that the three variants compute the same blur.
//
//   dermis_bench_blur [--sizes=1024,2048] [--iterations=N] [benchmark flags]
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/gl/Framebuffer.h"
#include "dermis/gl/Program.h"
#include "dermis/gl/ShaderLibrary.h"
#include "dermis/gl/Texture.h"
#include "dermis/physics/BlurKernel.h"
#include "dermis/platform/GlContext.h"
#include "dermis/render/PassTimer.h"
#include "dermis/render/passes/BlurChainPass.h"
#include "dermis/render/resources/Fullscreen.h"
#include "dermis/scene/Limits.h"

namespace dermis::gl {
// bench/shaders, embedded by bench/CMakeLists.txt (dermis_embed_shaders ... FUNCTION).
const std::vector<EmbeddedShader>& benchShaders();
}  // namespace dermis::gl

namespace dermis::bench {
namespace {

// Tap spacing of every variant, texels: the blur schedule's smallest (physics/BlurSchedule.h,
// minSpacingTexels), the spacing most of a chain's passes use at 1024² and above.
constexpr float kSpacingTexels = 1.5f;
// The chain variant's stretch map holds this everywhere; its Δσ is chosen so that
// Δσ · S · kSpacingCompensation = kSpacingTexels (blur/separable.frag's spacing).
constexpr float kStretchTexelsPerMm = 10.0f;
constexpr int kComputeGroup = 256;  // texels per work group (one run of a row or column)
constexpr int kComputeHalo = 6;     // texels each side of a run: ≥ 3 · kSpacingTexels + 1
static_assert(kComputeHalo >= 3 * kSpacingTexels + 1);
// Minimum bytes per texel one level moves (bench/README.md §Bandwidth floor): per pass, read
// the source and write the destination (RGBA16F, 8 + 8), the chain also reads its stretch
// (RG16F, 4); two passes.
constexpr double kFloorBytesBare = 2 * (8 + 8);
constexpr double kFloorBytesChain = 2 * (8 + 8 + 4);

struct Gl {
    std::unique_ptr<platform::GlContext> context = platform::createHeadlessContext();
    gl::ShaderLibrary library{{}, gl::benchShaders()};
};
std::unique_ptr<Gl> gGl;

std::vector<float> weights() {
    const auto w = physics::sevenTapWeights();
    return std::vector<float>(w.begin(), w.end());
}

// The textures and framebuffers of one level at one size. The source is a fixed pattern
// of values in [0, 1]; stretch and coverage are uniform (every texel inside the charts),
// so the chain's mask rejects nothing and its cost over the reference is pure overhead.
struct Targets {
    explicit Targets(int sizeTexels)
        : size(sizeTexels),
          source({GL_RGBA16F, size, size}, "bench source"),
          scratch({GL_RGBA16F, size, size}, "bench scratch"),
          destination({GL_RGBA16F, size, size}, "bench destination"),
          diffusion({GL_RGBA16F, size, size}, "bench diffusion"),
          stretch({GL_RG16F, size, size}, "bench stretch"),
          coverage({GL_R8, size, size}, "bench coverage"),
          scratchFb({{GL_COLOR_ATTACHMENT0, &scratch}}, "bench scratch"),
          destinationFb({{GL_COLOR_ATTACHMENT0, &destination}}, "bench destination"),
          destinationAndDiffusionFb(
              {{GL_COLOR_ATTACHMENT0, &destination}, {GL_COLOR_ATTACHMENT1, &diffusion}},
              "bench destination + diffusion") {
        const size_t n = size_t(size) * size;
        std::vector<float> texels(n * 4);
        uint32_t state = 12345u;
        for (size_t i = 0; i < n * 4; ++i) {
            state = state * 1664525u + 1013904223u;  // LCG: deterministic noise, no <random>
            texels[i] = float(state >> 8) / float(1u << 24);
        }
        source.upload(GL_RGBA, GL_FLOAT, texels.data());
        std::vector<float> s(n * 2, kStretchTexelsPerMm);
        stretch.upload(GL_RG, GL_FLOAT, s.data());
        std::vector<uint8_t> c(n, 255);
        coverage.upload(GL_RED, GL_UNSIGNED_BYTE, c.data());
        const float zero[4] = {0, 0, 0, 0};
        glClearTexImage(diffusion.id(), 0, GL_RGBA, GL_FLOAT, zero);
    }
    int size;
    gl::Texture source, scratch, destination, diffusion, stretch, coverage;
    gl::Framebuffer scratchFb, destinationFb, destinationAndDiffusionFb;
};

// (a) The bare separable kernel.
class ReferenceBlur {
public:
    ReferenceBlur()
        : mProgram(gGl->library, {.label = "bench reference blur",
                                  .vertex = "common/fullscreen.vert",
                                  .fragment = "bench/reference_blur.frag"}) {
        const auto w = weights();
        mProgram.setArray("uWeights", w.data(), int(w.size()));
    }
    void level(const Targets& t) const {
        glDisable(GL_BLEND);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        mProgram.use();
        const float step = kSpacingTexels / float(t.size);
        glBindTextureUnit(DERMIS_UNIT_SOURCE, t.source.id());
        mProgram.set("uStepUv", glm::vec2(step, 0.0f));
        t.scratchFb.bind();
        mTriangle.draw();
        glBindTextureUnit(DERMIS_UNIT_SOURCE, t.scratch.id());
        mProgram.set("uStepUv", glm::vec2(0.0f, step));
        t.destinationFb.bind();
        mTriangle.draw();
    }

private:
    gl::Program mProgram;
    FullscreenTriangle mTriangle;
};

// (b) The blur chain's kernel, through the pass's own entry point. The attribution
// variants drop one cost at a time: the coverage mask (7 more taps), then the stretch map
// (one fetch) and the diffusion's blended second buffer.
enum class ChainCosts { All, NoMask, Bare };
template <ChainCosts kCosts>
class ChainBlurOf {
public:
    ChainBlurOf() : mPass(gGl->library) {}
    void level(const Targets& t) {
        BlurChainPass::Step step;
        step.source = &t.source;
        step.stretch = kCosts == ChainCosts::Bare ? nullptr : &t.stretch;
        step.uniformStretchTexelsPerMm = glm::vec2(kStretchTexelsPerMm);
        step.coverage = &t.coverage;
        step.useMask = kCosts == ChainCosts::All;
        step.deltaSigmaMm = kSpacingTexels / (kStretchTexelsPerMm * physics::kSpacingCompensation);
        step.accumulateWeight = glm::vec3(0.25f);  // any non-zero weight: the blend runs anyway
        mPass.blurStep(step, t.scratchFb, t.scratch,
                       kCosts == ChainCosts::Bare ? t.destinationFb : t.destinationAndDiffusionFb);
    }

private:
    BlurChainPass mPass;
};
using ChainBlur = ChainBlurOf<ChainCosts::All>;

// (c) The bare kernel in a compute shader with shared memory.
class ComputeBlur {
public:
    ComputeBlur()
        : mProgram(gGl->library, {.label = "bench compute blur",
                                  .compute = "bench/reference_blur.comp",
                                  .defines = {fmt::format("BENCH_GROUP {}", kComputeGroup),
                                              fmt::format("BENCH_HALO {}", kComputeHalo)}}) {
        const auto w = weights();
        mProgram.setArray("uWeights", w.data(), int(w.size()));
        mProgram.set("uSpacingTexels", kSpacingTexels);
    }
    void level(const Targets& t) const {
        mProgram.use();
        const GLuint groups = GLuint((t.size + kComputeGroup - 1) / kComputeGroup);
        glBindTextureUnit(DERMIS_UNIT_SOURCE, t.source.id());
        glBindImageTexture(0, t.scratch.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        mProgram.set("uRows", 1);
        glDispatchCompute(groups, GLuint(t.size), 1);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
        glBindTextureUnit(DERMIS_UNIT_SOURCE, t.scratch.id());
        glBindImageTexture(0, t.destination.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        mProgram.set("uRows", 0);
        glDispatchCompute(groups, GLuint(t.size), 1);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
    }

private:
    gl::Program mProgram;
};

// Milliseconds of `level()` (PassTimer's stall mode: glFinish both sides, GL timer query,
// CPU time where the query returns 0).
template <typename F>
double timeLevel(PassTimer& timer, F&& level) {
    timer.newFrame();
    timer.begin(PassId::BlurChain);  // one level of it
    level();
    timer.end();
    return timer.frame().front().ms();
}

// Largest |a − b| over the destination after two variants ran (fp16 outputs: the
// variants round differently, bilinear weights included, so a small tolerance).
void checkSameBlur(int size) {
    Targets t(size);
    ReferenceBlur reference;
    ChainBlur chain;
    ComputeBlur compute;
    reference.level(t);
    const std::vector<float> want = t.destination.readFloat(4);
    auto compare = [&](const char* what) {
        const std::vector<float> got = t.destination.readFloat(4);
        double worst = 0.0;
        for (size_t i = 0; i < want.size(); ++i)
            worst = std::max(worst, double(std::abs(got[i] - want[i])));
        // 4e-3: a few fp16 steps at values ≤ 1 (2⁻¹¹ ≈ 4.9e-4 each) plus llvmpipe's 8-bit
        // bilinear weights at the half-texel taps.
        if (!(worst <= 4e-3))
            throw Error("blur level at {}²: the {} variant differs from the reference by {:.4g}",
                        size, what, worst);
    };
    chain.level(t);
    compare("chain");
    compute.level(t);
    compare("compute");
}

void setCommonCounters(benchmark::State& state, const PassTimer& timer, int size,
                       double floorBytesPerTexel, double totalMs) {
    const double levels = double(state.iterations());
    const double ms = levels > 0 ? totalMs / levels : 0.0;
    state.counters["ms_per_level"] = ms;
    state.counters["floor_GBps"] =
        ms > 0 ? floorBytesPerTexel * double(size) * double(size) / (ms * 1e-3) / 1e9 : 0.0;
    state.SetLabel(timer.gpuTimersWork() ? "GL timer queries" : "CPU time around glFinish");
}

void runReference(benchmark::State& state, int size) {
    Targets t(size);
    ReferenceBlur reference;
    PassTimer timer;
    timeLevel(timer, [&] { reference.level(t); });  // warm-up: shader compile, first touch
    double total = 0.0;
    for (auto _ : state) {
        const double ms = timeLevel(timer, [&] { reference.level(t); });
        total += ms;
        state.SetIterationTime(ms * 1e-3);
    }
    setCommonCounters(state, timer, size, kFloorBytesBare, total);
}

// A variant timed against the reference in the same loop, alternating.
template <typename Variant>
void runAgainstReference(benchmark::State& state, int size, double floorBytesPerTexel) {
    Targets t(size);
    ReferenceBlur reference;
    Variant variant;
    PassTimer timer;
    timeLevel(timer, [&] { variant.level(t); });
    timeLevel(timer, [&] { reference.level(t); });
    double total = 0.0, referenceTotal = 0.0;
    for (auto _ : state) {
        const double ms = timeLevel(timer, [&] { variant.level(t); });
        total += ms;
        state.SetIterationTime(ms * 1e-3);  // manual time: the reference's draws below not in it
        referenceTotal += timeLevel(timer, [&] { reference.level(t); });
    }
    setCommonCounters(state, timer, size, floorBytesPerTexel, total);
    state.counters["vs_reference"] = referenceTotal > 0 ? total / referenceTotal : 0.0;
}

std::vector<int> parseSizes(const std::string& text) {
    std::vector<int> sizes;
    size_t pos = 0;
    while (pos <= text.size()) {
        const size_t comma = std::min(text.find(',', pos), text.size());
        const std::string item = text.substr(pos, comma - pos);
        char* end = nullptr;
        const long v = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || v < 16 || v > 8192)
            throw Error("--sizes: '{}' is not a texture size in [16, 8192]", item);
        sizes.push_back(int(v));
        pos = comma + 1;
    }
    return sizes;
}

int run(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    std::vector<int> sizes{1024, 2048};
    long iterations = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind("--sizes=", 0) == 0) {
            sizes = parseSizes(arg.substr(8));
        } else if (arg.rfind("--iterations=", 0) == 0) {
            iterations = std::strtol(arg.c_str() + 13, nullptr, 10);
            if (iterations < 1)
                throw Error("--iterations: '{}' is not a count ≥ 1", arg.substr(13));
        } else {
            throw Error(
                "unknown argument '{}' (dermis_bench_blur [--sizes=1024,2048] "
                "[--iterations=N] [--benchmark_...])",
                arg);
        }
    }
    gGl = std::make_unique<Gl>();
    benchmark::AddCustomContext("renderer", gGl->context->rendererName());
    benchmark::AddCustomContext("spacing_texels", fmt::format("{}", kSpacingTexels));
    for (int size : sizes) {
        checkSameBlur(size);
        std::vector<benchmark::internal::Benchmark*> registered{
            benchmark::RegisterBenchmark(fmt::format("blur_level/reference/{}", size).c_str(),
                                         [size](benchmark::State& s) { runReference(s, size); }),
            benchmark::RegisterBenchmark(fmt::format("blur_level/chain/{}", size).c_str(),
                                         [size](benchmark::State& s) {
                                             runAgainstReference<ChainBlur>(s, size,
                                                                            kFloorBytesChain);
                                         }),
            benchmark::RegisterBenchmark(fmt::format("blur_level/chain_no_mask/{}", size).c_str(),
                                         [size](benchmark::State& s) {
                                             runAgainstReference<ChainBlurOf<ChainCosts::NoMask>>(
                                                 s, size, kFloorBytesChain);
                                         }),
            benchmark::RegisterBenchmark(fmt::format("blur_level/chain_bare/{}", size).c_str(),
                                         [size](benchmark::State& s) {
                                             runAgainstReference<ChainBlurOf<ChainCosts::Bare>>(
                                                 s, size, kFloorBytesBare);
                                         }),
            benchmark::RegisterBenchmark(
                fmt::format("blur_level/compute/{}", size).c_str(), [size](benchmark::State& s) {
                    runAgainstReference<ComputeBlur>(s, size, kFloorBytesBare);
                })};
        for (auto* b : registered) {
            b->UseManualTime()->Unit(benchmark::kMillisecond);
            if (iterations > 0) b->Iterations(iterations);
        }
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    gGl.reset();
    return 0;
}

}  // namespace
}  // namespace dermis::bench

int main(int argc, char** argv) {
    try {
        return dermis::bench::run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dermis_bench_blur: %s\n", e.what());
        return 1;
    }
}
