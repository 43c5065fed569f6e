#pragma once
// Internal to dermis_scene: the asset search behind resolveAsset (SceneLoader.h), shared with
// the key table's file keys and SceneLoader.cpp.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dermis::scene_detail {

// `p` made absolute (when the current folder can be read) and lexically normal.
std::filesystem::path absoluteNormal(const std::filesystem::path& p);

// resolveAsset's search, without throwing: the found file, or nullopt with the folders
// that were tried in `looked`.
std::optional<std::filesystem::path> findAsset(const std::string& name,
                                               const std::filesystem::path& sceneDir,
                                               std::vector<std::filesystem::path>& looked);
std::string assetNotFoundMessage(const std::string& name,
                                 const std::vector<std::filesystem::path>& looked);

}  // namespace dermis::scene_detail
