#include "dermis/render/passes/DeformPass.h"

#include "dermis/base/Error.h"

namespace dermis {

DeformPass::DeformPass(const gl::ShaderLibrary& library)
    : mDeform(library, {.label = "deform", .compute = "deform/deform.comp"}) {}

void DeformPass::run(GpuMesh& mesh, const RigFrame& frame) {
    GpuDeform& d = mesh.deform;
    DERMIS_ASSERT(d.rig && frame.jointMatrices.size() == d.rig->palette.size() &&
                  int(frame.morphWeights.size()) == d.morphCount);
    if (!frame.jointMatrices.empty())
        d.jointMatrices.update(0, frame.jointMatrices.size() * sizeof(glm::mat4),
                               frame.jointMatrices.data());
    if (!frame.morphWeights.empty())
        d.morphWeights.update(0, frame.morphWeights.size() * sizeof(float),
                              frame.morphWeights.data());
    mDeform.use();
    mDeform.set("uVertexCount", int(d.vertexCount));
    mDeform.set("uMorphCount", d.morphCount);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, d.restVertices.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, mesh.vertices.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, d.skin.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, d.morphDeltas.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, d.jointMatrices.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, d.morphWeights.id());
    glDispatchCompute(GLuint((d.vertexCount + DERMIS_DEFORM_GROUP - 1) / DERMIS_DEFORM_GROUP), 1,
                      1);
    // The passes read the result as vertex attributes.
    glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    for (GLuint b = 0; b < 6; ++b) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b, 0);
}

}  // namespace dermis
