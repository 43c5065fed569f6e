#pragma once
// The deformation pre-pass (docs/architecture.md, "Deforming meshes"): before anything
// draws, a compute shader writes each deforming mesh's skinned and morphed vertices into the
// buffer its vertex array reads (shaders/deform/deform.comp), so every later pass draws the
// same deformed mesh.
//   in:  the rest vertices, skin and morph data (GpuDeform), one RigFrame (joint matrices,
//        morph weights) from the CPU animation sampling (core/scene/Rig.h)
//   out: GpuMesh::vertices
#include "dermis/asset/Rig.h"
#include "dermis/gl/Program.h"
#include "dermis/render/resources/GpuScene.h"

namespace dermis {

class DeformPass {
public:
    explicit DeformPass(const gl::ShaderLibrary& library);
    // Deforms `mesh` (which must have a rig) to `frame`.
    void run(GpuMesh& mesh, const RigFrame& frame);

private:
    gl::Program mDeform;
};

}  // namespace dermis
