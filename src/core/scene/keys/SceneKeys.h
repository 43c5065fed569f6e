#pragma once
// Internal to dermis_scene: the key table's entry points for SceneLoader.cpp (defined in
// keys/SceneSchema.cpp).
#include <filesystem>
#include <nlohmann/json.hpp>

#include "dermis/scene/SceneDesc.h"
#include "schema/ParseContext.h"

namespace dermis::scene_detail {

Scene readScene(const nlohmann::json& doc, const ParseContext& ctx);
nlohmann::json writeScene(const Scene& scene, const std::filesystem::path& relativeTo);

}  // namespace dermis::scene_detail
