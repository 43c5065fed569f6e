#pragma once
// The scene's GPU side: meshes in vertex/index buffers, material maps in textures.
// Uploaded from a Scene and its SceneAssets (loaded on the CPU beforehand, or handed
// over by an embedding application); rebuilt when the meshes, maps or render.gamma change.
#include <glm/mat4x4.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dermis/asset/Mesh.h"
#include "dermis/asset/Rig.h"
#include "dermis/gl/Buffer.h"
#include "dermis/gl/Texture.h"
#include "dermis/gl/VertexArray.h"
#include "dermis/scene/SceneAssets.h"
#include "dermis/scene/SceneDesc.h"

namespace dermis {

// A deforming mesh's GPU side (DeformPass): the rest vertices, skin joints and weights, morph
// deltas, and the per-frame joint matrices and morph weights. The deformed vertices go into
// GpuMesh::vertices, which the vertex array reads.
struct GpuDeform {
    std::shared_ptr<const Rig> rig;    // null: a rigid mesh
    std::shared_ptr<const Mesh> rest;  // the CPU rest mesh (bounds, the CPU reference)
    gl::Buffer restVertices, skin, morphDeltas, jointMatrices, morphWeights;
    GLsizei vertexCount = 0;
    int morphCount = 0;
};

struct GpuMesh {
    std::string name;
    gl::VertexArray vertexArray;
    gl::Buffer vertices, indices;
    GLsizei indexCount = 0;
    GpuDeform deform;
    // |mean curvature| per vertex, 1/scene unit, at attribute 4 (render.method
    // "pre-integrated" only; empty until attachCurvature). From the rest pose: a deforming
    // mesh keeps its rest curvature.
    gl::Buffer curvature;
    void draw() const;
    void attachCurvature(const std::vector<float>& perVertex);
};

struct GpuMaterial {
    gl::Texture albedo;       // SRGB8_ALPHA8 (linear RGBA8 when render.gamma is off)
    gl::Texture normal;       // RGBA8, tangent space
    gl::Texture specular;     // R8, ρs multiplier
    gl::Texture ao;           // R8
    gl::Texture roughness;    // R8, multiplies every lobe's m
    gl::Texture detailTiles;  // R16F array, one procedural height tile per layer (mipmapped)
    bool hasNormalMap = false;
    glm::vec3 albedoFactor{1.0f};  // the constant albedo when there is no map, else 1
    glm::vec3 meanAlbedo{0.5f};    // average linear albedo (for the seam clear colour)
};

struct GpuObject {
    GpuMesh mesh;
    std::string material;
    glm::mat4 model{1.0f};
    glm::mat4 normalMatrix{1.0f};
    glm::vec3 boundsMinWorld{0.0f}, boundsMaxWorld{0.0f};
    // sqrt(UV area / world area): texels per scene unit for a 1-texel texture; times the
    // irradiance size and divided by units_mm, the mean texels per mm (before any pass runs).
    double uvTexelsPerUnit = 1.0;
};

class GpuScene {
public:
    // Uploads every mesh and map the scene names; `assets` must hold them all
    // (completeSceneAssets). Throws dermis::Error for an asset missing from `assets`.
    static GpuScene upload(const Scene& scene, const SceneAssets& assets);
    std::vector<GpuObject> objects;
    std::map<std::string, GpuMaterial> materials;
    glm::vec3 boundsMinWorld{0.0f}, boundsMaxWorld{0.0f};
    bool gammaAtUpload = true;
};

// The object's transform from its TransformDesc (scale, then rotate X, Y, Z, then translate).
glm::mat4 modelMatrix(const TransformDesc& t);
}  // namespace dermis
