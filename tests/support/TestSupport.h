#pragma once
// Shared helpers for the test suites.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "dermis/base/Error.h"

namespace dermis::test {

// The message of the dermis::Error that `f()` throws, or "" when it throws none (the
// scene tests' errorOf in unit/scene/SceneTestSupport.h says "(no error)" instead).
template <typename F>
std::string thrownMessage(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// Writes `text` to `path` as is (binary).
inline void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// Standard base64 with padding (glTF data: URIs in test files).
inline std::string base64(const std::vector<uint8_t>& data) {
    static const char* kAlphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < data.size(); i += 3) {
        const uint32_t b0 = data[i], b1 = i + 1 < data.size() ? data[i + 1] : 0,
                       b2 = i + 2 < data.size() ? data[i + 2] : 0;
        const uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
        out += kAlphabet[(triple >> 18) & 63];
        out += kAlphabet[(triple >> 12) & 63];
        out += i + 1 < data.size() ? kAlphabet[(triple >> 6) & 63] : '=';
        out += i + 2 < data.size() ? kAlphabet[triple & 63] : '=';
    }
    return out;
}

// The folder that holds the demo assets (DERMIS_ASSET_PATH's first entry that has
// `probe`), or nullopt; tests that need assets GTEST_SKIP() with the reason.
std::optional<std::filesystem::path> findAssetDir(const std::string& probe);

// A fresh, empty folder under the build tree for one test's outputs.
std::filesystem::path scratchDir(const std::string& testName);

struct CommandResult {
    int exitCode = -1;
    std::string out;  // stdout
    std::string err;  // stderr
};
// Runs `dermis ARGS` (the built executable) through /bin/sh; args are appended as given.
CommandResult runDermis(const std::string& args);

}  // namespace dermis::test
