#pragma once
// Helpers shared by the scene tests.
#include <cstdlib>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "dermis/base/Error.h"
#include "dermis/scene/SceneLoader.h"

namespace dermis::test {

// The message of the dermis::Error `f` throws, or "(no error)".
inline std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const dermis::Error& e) {
        return e.what();
    }
    return "(no error)";
}

// Parses `text` as a scene named "head.json" (messages say "head.json: …"), assets
// resolved next to the working folder and along DERMIS_ASSET_PATH.
inline Scene parseText(const std::string& text, const std::vector<std::string>& overrides = {}) {
    return parseScene(nlohmann::json::parse(text), "head.json", overrides);
}

inline std::string parseError(const std::string& text,
                              const std::vector<std::string>& overrides = {}) {
    return errorOf([&] { parseText(text, overrides); });
}

// Sets (or unsets, for nullopt) DERMIS_ASSET_PATH for one scope, restoring it after.
class AssetPathGuard {
public:
    explicit AssetPathGuard(const std::optional<std::string>& value) {
        if (const char* old = std::getenv("DERMIS_ASSET_PATH")) mSaved = old;
        if (value)
            setenv("DERMIS_ASSET_PATH", value->c_str(), 1);
        else
            unsetenv("DERMIS_ASSET_PATH");
    }
    ~AssetPathGuard() {
        if (mSaved)
            setenv("DERMIS_ASSET_PATH", mSaved->c_str(), 1);
        else
            unsetenv("DERMIS_ASSET_PATH");
    }
    AssetPathGuard(const AssetPathGuard&) = delete;
    AssetPathGuard& operator=(const AssetPathGuard&) = delete;

private:
    std::optional<std::string> mSaved;
};

}  // namespace dermis::test
