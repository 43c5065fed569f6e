#pragma once
// Internal to dermis_scene: the scene file's key tables, one accessor per object type. Each
// returns a function-local static built on first use (never a global object, so no table
// depends on another file's static initialisation order). Defined one file per section in
// this folder; sceneSchema() is the document's top level.
#include <map>
#include <string>

#include "dermis/scene/SceneDesc.h"
#include "schema/Schema.h"

namespace dermis::scene_detail {

const Schema<CameraDesc>& cameraSchema();                   // CameraKeys.cpp
const Schema<LightDesc>& lightSchema();                     // LightKeys.cpp
const Schema<TransformDesc>& transformSchema();             // ObjectKeys.cpp
const Schema<AnimationDesc>& animationSchema();             // ObjectKeys.cpp
const Schema<JointPoseDesc>& jointPoseSchema();             // ObjectKeys.cpp
const Schema<ObjectDesc>& objectSchema();                   // ObjectKeys.cpp
const Schema<physics::GaussianTerm>& gaussianTermSchema();  // ProfileKeys.cpp
// The object form of a profile: {"gaussians": [...]}.
const Schema<ProfileDesc>& profileObjectSchema();  // ProfileKeys.cpp
const Schema<SpecularLobe>& lobeSchema();          // MaterialKeys.cpp
const Schema<SpecularDesc>& specularSchema();      // MaterialKeys.cpp
const Schema<RimDesc>& rimSchema();                // MaterialKeys.cpp
const Schema<DetailTileDesc>& detailTileSchema();  // MaterialKeys.cpp
const Schema<DetailDesc>& detailSchema();          // MaterialKeys.cpp
const Schema<MaterialDesc>& materialSchema();      // MaterialKeys.cpp
const Schema<RenderDesc>& renderSchema();          // RenderKeys.cpp
const Schema<Scene>& sceneSchema();                // SceneSchema.cpp

// The materials that differ from a to b, by name, with what their keys invalidate.
std::map<std::string, Invalidates> materialChanges(const Scene& a, const Scene& b);

}  // namespace dermis::scene_detail
