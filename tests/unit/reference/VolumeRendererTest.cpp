// `dermis reference --mode volume` through the renderer, on spheres whose answer is known:
// a lossless medium in uniform light is invisible (exactly, index matched; on average behind
// a dielectric boundary), a large index-matched sphere reflects Chandrasekhar's diffuse
// reflectance, a normalised medium shows its albedo; an open mesh is refused by name; the
// image does not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "dermis/asset/ProceduralMesh.h"
#include "dermis/reference/Chandrasekhar.h"
#include "dermis/reference/ReferenceRenderer.h"
#include "support/TestSupport.h"
#include "unit/reference/ImageMean.h"

using namespace dermis;
using namespace dermis::reference;

namespace {

// A sphere of radius 1 scene unit = radiusMm, seen head-on by an orthographic camera over
// its central 30 % (every pixel on the sphere), lit by uniform ambient light only.
Scene sphereScene(double radiusMm, int pixels, double ambient) {
    Scene s;
    s.unitsMm = float(radiusMm);
    s.camera.projection = Projection::Orthographic;
    s.camera.eye = {0.0f, 0.0f, 5.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.orthoHeight = 0.6f;
    s.lights.clear();
    s.ambient = glm::vec3(float(ambient));
    s.render.width = s.render.height = pixels;
    return s;
}

ReferenceObject sphere(const ReferenceMaterial* material) {
    const Mesh mesh = asset::makeSphere(1.0f, 48, 24);
    ReferenceObject o;
    o.name = "sphere";
    for (const Vertex& v : mesh.vertices) {
        o.positionsWorld.push_back(v.posObject);
        o.normalsWorld.push_back(v.normalObject);
        o.tangentsWorld.push_back(v.tangentObject);
        o.uvs.push_back(v.uv);
    }
    o.indices = mesh.indices;
    o.material = material;
    return o;
}

// Albedo 1 (pre and post 1), no specular: the diffuse light is the walk's alone.
ReferenceMaterial mediumMaterial(const MediumDesc& medium) {
    ReferenceMaterial m;
    m.desc.albedo = glm::vec3(1.0f);
    m.desc.specular.model = SpecularModel::None;
    m.desc.medium = medium;
    return m;
}

MediumDesc ownMedium(double sigmaAPerMm, double sigmaSPerMm, double ior) {
    MediumDesc d;
    d.sigmaAPerMm = glm::vec3(float(sigmaAPerMm));
    d.sigmaSPerMm = glm::vec3(float(sigmaSPerMm));
    d.ior = float(ior);
    return d;
}

ReferenceOptions volumeOptions(int spp, ReferenceOptions::MediumAlbedo albedo) {
    ReferenceOptions o;
    o.mode = ReferenceOptions::Mode::Volume;
    o.mediumAlbedo = albedo;
    o.samplesPerPixel = spp;
    return o;
}

constexpr auto kAbsolute = ReferenceOptions::MediumAlbedo::Absolute;
constexpr auto kNormalised = ReferenceOptions::MediumAlbedo::Normalised;

}  // namespace

// Index matched and lossless, every walk leaves and scores the uniform irradiance with
// weight 1: each pixel reads the ambient light exactly.
TEST(VolumeRenderer, LosslessIndexMatchedSphereIsInvisibleInUniformLight) {
    const Scene scene = sphereScene(20.0, 6, 0.5);
    const ReferenceMaterial m = mediumMaterial(ownMedium(0.0, 0.5, 1.0));
    const ReferenceObject o = sphere(&m);
    const ImageF image = *renderReference(scene, std::span(&o, 1), volumeOptions(4, kAbsolute));
    for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
        for (int c = 0; c < 3; ++c) ASSERT_FLOAT_EQ(image.pixels[i * 4 + c], 0.5f) << i;
}

// Behind a boundary of ior 1.4 the walks reflect internally and start with weights
// (1 − F)/c; what enters still all leaves, so the mean is the ambient light.
TEST(VolumeRenderer, LosslessSphereBehindADielectricIsInvisibleOnAverage) {
    const Scene scene = sphereScene(20.0, 16, 0.5);
    const ReferenceMaterial m = mediumMaterial(ownMedium(0.0, 0.5, 1.4));
    const ReferenceObject o = sphere(&m);
    const ImageF image = *renderReference(scene, std::span(&o, 1), volumeOptions(128, kAbsolute));
    const glm::dvec3 got = test::meanRgb(image);
    std::printf("lossless, ior 1.4: mean %.5f %.5f %.5f (ambient 0.5)\n", got.r, got.g, got.b);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], 0.5, 0.005) << c;
}

// A sphere 200 mean free paths in radius is a half-space to the walks: under uniform light
// it reflects the diffuse reflectance 2∫(1 − H(μ)√(1 − α))μ dμ of Chandrasekhar's solution.
TEST(VolumeRenderer, LargeIndexMatchedSphereReflectsChandrasekharsDiffuseReflectance) {
    constexpr double kAlbedo = 0.9;
    const Scene scene = sphereScene(100.0, 16, 1.0);
    const ReferenceMaterial m = mediumMaterial(ownMedium(0.2, 1.8, 1.0));  // σt 2/mm
    const ReferenceObject o = sphere(&m);
    const ImageF image = *renderReference(scene, std::span(&o, 1), volumeOptions(256, kAbsolute));
    const HFunction h(kAlbedo);
    std::vector<double> x, w;
    gaussLegendre01(64, x, w);
    double exact = 0.0;
    for (size_t j = 0; j < x.size(); ++j)
        exact += w[j] * 2.0 * halfSpaceReflectance(h, x[j]) * x[j];
    const glm::dvec3 got = test::meanRgb(image);
    const double all = (got.r + got.g + got.b) / 3.0;
    std::printf("albedo 0.9 sphere: %.5f, Chandrasekhar %.5f (%+.2f %%)\n", all, exact,
                100.0 * (all / exact - 1.0));
    EXPECT_NEAR(all / exact, 1.0, 0.01);
}

// Normalised: a flat, uniformly lit surface shows the material's albedo whatever the
// medium (the albedo is the colour, the medium how light spreads), as in dermis render.
TEST(VolumeRenderer, NormalisedMediumShowsTheAlbedoOnALargeSphere) {
    const Scene scene = sphereScene(300.0, 12, 1.0);
    MediumDesc skin1;
    skin1.preset = "skin1";
    ReferenceMaterial m = mediumMaterial(skin1);
    m.desc.albedo = {0.8f, 0.6f, 0.5f};
    const ReferenceObject o = sphere(&m);
    const ImageF normalised =
        *renderReference(scene, std::span(&o, 1), volumeOptions(2000, kNormalised));
    const glm::dvec3 got = test::meanRgb(normalised);
    std::printf("skin1, normalised: %.4f %.4f %.4f (albedo 0.8 0.6 0.5)\n", got.r, got.g, got.b);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c] / m.desc.albedo[c], 1.0, 0.025) << c;
    // Absolute keeps skin1's own reflectance under the albedo: redder and darker.
    const glm::dvec3 absolute =
        test::meanRgb(*renderReference(scene, std::span(&o, 1), volumeOptions(8, kAbsolute)));
    for (int c = 0; c < 3; ++c) EXPECT_LT(absolute[c], 0.8 * got[c]) << c;
    EXPECT_GT(absolute.r / absolute.b, 2.0 * got.r / got.b);
}

TEST(VolumeRenderer, RefusesAnOpenMeshByName) {
    const Scene scene = sphereScene(20.0, 4, 1.0);
    const ReferenceMaterial m = mediumMaterial(ownMedium(0.1, 1.0, 1.4));
    ReferenceObject o = sphere(&m);
    o.name = "holed.glb";
    o.indices.resize(o.indices.size() - 3);  // one triangle fewer: a hole
    const std::string message = test::thrownMessage(
        [&] { renderReference(scene, std::span(&o, 1), volumeOptions(1, kAbsolute)); });
    EXPECT_EQ(message.rfind("holed.glb: the mesh is not closed (", 0), 0u) << message;
    // Profile mode does not walk, so it takes the open mesh.
    ReferenceOptions profile = volumeOptions(1, kAbsolute);
    profile.mode = ReferenceOptions::Mode::Profile;
    EXPECT_TRUE(renderReference(scene, std::span(&o, 1), profile).has_value());
}

TEST(VolumeRenderer, SameImageWhateverTheThreadCount) {
    Scene scene = sphereScene(20.0, 10, 1.0);
    scene.render.height = 7;
    const ReferenceMaterial m = mediumMaterial(ownMedium(0.05, 1.0, 1.4));
    const ReferenceObject o = sphere(&m);
    ReferenceOptions options = volumeOptions(3, kNormalised);
    options.tileSize = 4;
    options.threads = 1;
    const ImageF one = *renderReference(scene, std::span(&o, 1), options);
    options.threads = 3;
    const ImageF three = *renderReference(scene, std::span(&o, 1), options);
    EXPECT_EQ(one.pixels, three.pixels);
}
