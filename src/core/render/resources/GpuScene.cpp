#include "dermis/render/resources/GpuScene.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "dermis/base/Error.h"
#include "dermis/gl/Debug.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/physics/DetailBumps.h"
#include "dermis/physics/Srgb.h"

namespace dermis {

void GpuMesh::draw() const {
    glBindVertexArray(vertexArray.id());
    glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
}

void GpuMesh::attachCurvature(const std::vector<float>& perVertex) {
    if (perVertex.empty()) return;
    curvature =
        gl::Buffer(perVertex.size() * sizeof(float), perVertex.data(), 0, name + " curvature");
    const GLuint vao = vertexArray.id();
    glVertexArrayVertexBuffer(vao, 1, curvature.id(), 0, sizeof(float));
    glEnableVertexArrayAttrib(vao, 4);
    glVertexArrayAttribFormat(vao, 4, 1, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, 4, 1);
}

glm::mat4 modelMatrix(const TransformDesc& t) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), t.translate);
    m = glm::rotate(m, glm::radians(t.rotateDeg.z), {0, 0, 1});
    m = glm::rotate(m, glm::radians(t.rotateDeg.y), {0, 1, 0});
    m = glm::rotate(m, glm::radians(t.rotateDeg.x), {1, 0, 0});
    return glm::scale(m, t.scale);
}

namespace {

// The deformation inputs of a rigged mesh (layouts as shaders/deform/deform.comp reads them).
void uploadDeform(const Mesh& mesh, GpuMesh& g) {
    static_assert(sizeof(Vertex) == 12 * sizeof(float));
    const Rig& rig = *mesh.rig;
    GpuDeform& d = g.deform;
    d.rig = mesh.rig;
    d.rest = std::make_shared<const Mesh>(mesh);
    d.vertexCount = static_cast<GLsizei>(mesh.vertices.size());
    d.morphCount = static_cast<int>(rig.morphs.size());
    const size_t n = mesh.vertices.size();
    d.restVertices = gl::Buffer(n * sizeof(Vertex), mesh.vertices.data(), 0, mesh.name + " rest");
    std::vector<glm::vec4> skin(2 * n);
    for (size_t i = 0; i < n; ++i) {
        std::memcpy(&skin[2 * i], &rig.joints[i], sizeof(glm::uvec4));
        skin[2 * i + 1] = rig.weights[i];
    }
    d.skin = gl::Buffer(skin.size() * sizeof(glm::vec4), skin.data(), 0, mesh.name + " skin");
    std::vector<glm::vec4> deltas(std::max<size_t>(1, rig.morphs.size() * n * 3), glm::vec4(0.0f));
    for (size_t m = 0; m < rig.morphs.size(); ++m) {
        const MorphTarget& t = rig.morphs[m];
        for (size_t i = 0; i < n; ++i) {
            const size_t k = (m * n + i) * 3;
            if (!t.position.empty()) deltas[k] = glm::vec4(t.position[i], 0.0f);
            if (!t.normal.empty()) deltas[k + 1] = glm::vec4(t.normal[i], 0.0f);
            if (!t.tangent.empty()) deltas[k + 2] = glm::vec4(t.tangent[i], 0.0f);
        }
    }
    d.morphDeltas = gl::Buffer(deltas.size() * sizeof(glm::vec4), deltas.data(), 0,
                               mesh.name + " morph deltas");
    d.jointMatrices = gl::Buffer(std::max<size_t>(1, rig.palette.size()) * sizeof(glm::mat4),
                                 nullptr, GL_DYNAMIC_STORAGE_BIT, mesh.name + " joint matrices");
    d.morphWeights = gl::Buffer(std::max<size_t>(1, rig.morphs.size()) * sizeof(float), nullptr,
                                GL_DYNAMIC_STORAGE_BIT, mesh.name + " morph weights");
}

GpuMesh uploadMesh(const Mesh& mesh) {
    GpuMesh g;
    g.name = mesh.name;
    g.vertices = gl::Buffer(mesh.vertices.size() * sizeof(Vertex), mesh.vertices.data(), 0,
                            mesh.name + " vertices");
    if (mesh.rig) uploadDeform(mesh, g);
    g.indices = gl::Buffer(mesh.indices.size() * sizeof(uint32_t), mesh.indices.data(), 0,
                           mesh.name + " indices");
    g.indexCount = static_cast<GLsizei>(mesh.indices.size());
    g.vertexArray = gl::VertexArray(mesh.name);
    const GLuint vao = g.vertexArray.id();
    glVertexArrayVertexBuffer(vao, 0, g.vertices.id(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(vao, g.indices.id());
    auto attrib = [vao](GLuint index, GLint size, size_t offset) {
        glEnableVertexArrayAttrib(vao, index);
        glVertexArrayAttribFormat(vao, index, size, GL_FLOAT, GL_FALSE,
                                  static_cast<GLuint>(offset));
        glVertexArrayAttribBinding(vao, index, 0);
    };
    attrib(0, 3, offsetof(Vertex, posObject));
    attrib(1, 3, offsetof(Vertex, normalObject));
    attrib(2, 2, offsetof(Vertex, uv));
    attrib(3, 4, offsetof(Vertex, tangentObject));
    return g;
}

gl::Texture solidTexture(GLenum format, const uint8_t rgba[4], const std::string& label) {
    gl::Texture t({.internalFormat = format}, label);
    t.upload(GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    t.setWrap(GL_REPEAT);
    return t;
}

// Colour maps with one or two channels are grey (+ alpha): expanded to RGBA so the
// texture's green and blue are the grey too.
Image8 greyToRgba(const Image8& img) {
    Image8 out{img.width, img.height, 4, std::vector<uint8_t>(size_t(img.width) * img.height * 4)};
    for (size_t i = 0; i < size_t(img.width) * img.height; ++i) {
        const uint8_t g = img.pixels[i * img.channels];
        out.pixels[i * 4 + 0] = out.pixels[i * 4 + 1] = out.pixels[i * 4 + 2] = g;
        out.pixels[i * 4 + 3] = img.channels == 2 ? img.pixels[i * 2 + 1] : 255;
    }
    return out;
}

// Grey maps stored as colour: luma as stb_image computes it for 1-channel loads.
Image8 colourToLuma(const Image8& img) {
    Image8 out{img.width, img.height, 1, std::vector<uint8_t>(size_t(img.width) * img.height)};
    for (size_t i = 0; i < out.pixels.size(); ++i) {
        const uint8_t* p = &img.pixels[i * img.channels];
        out.pixels[i] = static_cast<uint8_t>((p[0] * 77 + p[1] * 150 + p[2] * 29) >> 8);
    }
    return out;
}

gl::Texture imageTexture(const Image8& img, GLenum format, const std::string& label) {
    if (img.channels < 1 || img.channels > 4 || img.width < 1 || img.height < 1 ||
        img.pixels.size() != size_t(img.width) * img.height * img.channels)
        throw Error("{}: image of {}x{}x{} with {} bytes is not a valid 8-bit image", label,
                    img.width, img.height, img.channels, img.pixels.size());
    const bool colour = format == GL_SRGB8_ALPHA8 || format == GL_RGBA8;
    if (colour && img.channels < 3) return imageTexture(greyToRgba(img), format, label);
    if (!colour && img.channels >= 3) return imageTexture(colourToLuma(img), format, label);
    gl::Texture t({.internalFormat = format,
                   .width = img.width,
                   .height = img.height,
                   .levels = gl::fullMipLevels(img.width, img.height)},
                  label);
    static constexpr GLenum kFormats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    t.upload(kFormats[img.channels - 1], GL_UNSIGNED_BYTE, img.pixels.data());
    t.generateMipmaps();
    t.setWrap(GL_REPEAT);
    // Anisotropic filtering for the screen-space composite; the UV-space passes bind an
    // isotropic sampler instead (anisotropic footprints smear texel-exact UV renders).
    glTextureParameterf(t.id(), GL_TEXTURE_MAX_ANISOTROPY, 8.0f);
    return t;
}

}  // namespace

GpuScene GpuScene::upload(const Scene& scene, const SceneAssets& assets) {
    GpuScene gpu;
    gpu.gammaAtUpload = scene.render.gamma;
    std::map<std::string, Mesh> flipped;  // objects[].flip_v copies, each mesh once
    bool first = true;
    for (const auto& obj : scene.objects) {
        auto found = assets.meshes.find(obj.mesh);
        if (found == assets.meshes.end())
            throw Error("{}: mesh not among the scene's loaded assets", obj.mesh);
        const Mesh* meshPtr = &found->second;
        if (obj.flipV) {
            auto it = flipped.find(obj.mesh);
            if (it == flipped.end()) {
                Mesh copy = found->second;
                flipTextureV(copy);
                it = flipped.emplace(obj.mesh, std::move(copy)).first;
            }
            meshPtr = &it->second;
        }
        const Mesh& mesh = *meshPtr;
        GpuObject g;
        g.mesh = uploadMesh(mesh);
        g.material = obj.material;
        g.model = modelMatrix(obj.transform);
        g.normalMatrix = glm::inverseTranspose(g.model);
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (int c = 0; c < 8; ++c) {
            glm::vec3 corner{(c & 1) ? mesh.boundsMax.x : mesh.boundsMin.x,
                             (c & 2) ? mesh.boundsMax.y : mesh.boundsMin.y,
                             (c & 4) ? mesh.boundsMax.z : mesh.boundsMin.z};
            glm::vec3 w = glm::vec3(g.model * glm::vec4(corner, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
        double uvArea = 0.0, worldArea = 0.0;
        for (size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
            const Vertex& a = mesh.vertices[mesh.indices[k]];
            const Vertex& b = mesh.vertices[mesh.indices[k + 1]];
            const Vertex& c = mesh.vertices[mesh.indices[k + 2]];
            const glm::vec2 du = b.uv - a.uv, dv = c.uv - a.uv;
            uvArea += 0.5 * std::abs(double(du.x) * dv.y - double(du.y) * dv.x);
            const glm::vec3 pa = glm::vec3(g.model * glm::vec4(a.posObject, 1.0f));
            const glm::vec3 pb = glm::vec3(g.model * glm::vec4(b.posObject, 1.0f));
            const glm::vec3 pc = glm::vec3(g.model * glm::vec4(c.posObject, 1.0f));
            worldArea += 0.5 * double(glm::length(glm::cross(pb - pa, pc - pa)));
        }
        g.uvTexelsPerUnit = worldArea > 0.0 ? std::sqrt(uvArea / worldArea) : 1.0;
        g.boundsMinWorld = lo;
        g.boundsMaxWorld = hi;
        gpu.boundsMinWorld = first ? lo : glm::min(gpu.boundsMinWorld, lo);
        gpu.boundsMaxWorld = first ? hi : glm::max(gpu.boundsMaxWorld, hi);
        first = false;
        gpu.objects.push_back(std::move(g));
    }

    const GLenum colourFormat = scene.render.gamma ? GL_SRGB8_ALPHA8 : GL_RGBA8;
    static const uint8_t kWhite[4] = {255, 255, 255, 255};
    static const uint8_t kFlatNormal[4] = {128, 128, 255, 255};
    auto image = [&assets](const std::string& path) -> const Image8& {
        auto it = assets.images.find(path);
        if (it == assets.images.end())
            throw Error("{}: image not among the scene's loaded assets", path);
        return it->second;
    };
    for (const auto& [name, desc] : scene.materials) {
        GpuMaterial m;
        if (!desc.albedoMap.empty()) {
            const Image8& img = image(desc.albedoMap);
            m.albedo = imageTexture(img, colourFormat, name + " albedo");
            glm::dvec3 sum(0.0);
            const size_t n = size_t(img.width) * img.height;
            for (size_t i = 0; i < n; i += 7)
                for (int c = 0; c < 3; ++c)
                    sum[c] += physics::decodeSrgb8(
                        img.pixels[i * img.channels + (img.channels >= 3 ? c : 0)]);
            m.meanAlbedo = glm::vec3(sum / double((n + 6) / 7));
        } else {
            m.albedo = solidTexture(GL_RGBA8, kWhite, name + " albedo");
            m.albedoFactor = desc.albedo;
            m.meanAlbedo = desc.albedo;
        }
        m.hasNormalMap = !desc.normalMap.empty();
        m.normal = m.hasNormalMap ? imageTexture(image(desc.normalMap), GL_RGBA8, name + " normal")
                                  : solidTexture(GL_RGBA8, kFlatNormal, name + " normal");
        m.specular = !desc.specularMap.empty()
                         ? imageTexture(image(desc.specularMap), GL_R8, name + " specular")
                         : solidTexture(GL_R8, kWhite, name + " specular");
        m.ao = !desc.aoMap.empty() ? imageTexture(image(desc.aoMap), GL_R8, name + " ao")
                                   : solidTexture(GL_R8, kWhite, name + " ao");
        m.roughness = !desc.roughnessMap.empty()
                          ? imageTexture(image(desc.roughnessMap), GL_R8, name + " roughness")
                          : solidTexture(GL_R8, kWhite, name + " roughness");
        {
            // Detail tiles: generated, not loaded (no licensed pore map exists, technique §7);
            // one layer per tile, mipmapped because they repeat many times per texture.
            const int n = std::max<int>(1, static_cast<int>(desc.detail.tiles.size()));
            const int size = desc.detail.tiles.empty() ? 1 : desc.detail.tileSizeTexels;
            m.detailTiles = gl::Texture({.internalFormat = GL_R16F,
                                         .width = size,
                                         .height = size,
                                         .layers = n,
                                         .levels = gl::fullMipLevels(size, size)},
                                        name + " detail tiles");
            for (int i = 0; i < n; ++i) {
                const std::vector<float> tile =
                    desc.detail.tiles.empty()
                        ? std::vector<float>{1.0f}
                        : physics::makePoreTile(size, static_cast<uint32_t>(desc.detail.seed + i));
                m.detailTiles.upload(GL_RED, GL_FLOAT, tile.data(), i);
            }
            m.detailTiles.generateMipmaps();
            m.detailTiles.setFilter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
            m.detailTiles.setWrap(GL_REPEAT);
        }
        gpu.materials.emplace(name, std::move(m));
    }
    gl::checkError("scene upload");
    return gpu;
}

}  // namespace dermis
