#pragma once
// Internal to dermis_scene: the --set override parser behind applyOverride (SceneLoader.h),
// for parseScene, which needs the key path each override set.
#include <nlohmann/json.hpp>
#include <string>

namespace dermis::scene_detail {

// applyOverride, returning the key path as messages write it ("lights[0].intensity").
std::string applyOverrideTracked(nlohmann::json& doc, const std::string& assignment,
                                 const std::string& what);

}  // namespace dermis::scene_detail
