#pragma once
// Internal to dermis_scene: the key table's entry points for SceneLoader.cpp (defined in
// keys/SceneSchema.cpp).
#include <filesystem>
#include <nlohmann/json.hpp>

#include "dermis/scene/SceneDesc.h"
#include "schema/ParseContext.h"

namespace dermis::scene_detail {

// Parses and validates; file keys keep their names as written (no filesystem access).
Scene readScene(const nlohmann::json& doc, const ParseContext& ctx);
// Looks up every file the scene names (its key table's file keys) in ctx.sceneDir and along
// DERMIS_ASSET_PATH; messages name the key: "<file>: objects[0].mesh: 'a.glb' not found …".
void resolveScene(const ParseContext& ctx, Scene& scene);
nlohmann::json writeScene(const Scene& scene, const std::filesystem::path& relativeTo);

}  // namespace dermis::scene_detail
