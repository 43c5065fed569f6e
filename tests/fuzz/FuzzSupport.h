#pragma once
// Shared by the libFuzzer targets in this folder (docs/architecture.md §Tests, "Fuzzing").
//
// dermis's loaders take file paths, so each input is written to a file in a private
// folder of this process (under /dev/shm when it exists, else $TMPDIR or /tmp), then
// loaded. The folder is removed at exit. DERMIS_ASSET_PATH is cleared so that scene
// asset lookups only ever see that (empty) folder.
//
// A dermis::Error is the expected answer to bad input; anything else (a crash, a
// sanitizer report, another exception escaping, a hang) is a finding.
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <system_error>
#include <vector>

namespace dermis::fuzz {

inline const std::filesystem::path& workDir() {
    static const std::filesystem::path dir = [] {
        ::unsetenv("DERMIS_ASSET_PATH");
        std::error_code ec;
        std::filesystem::path base = "/dev/shm";
        if (!std::filesystem::is_directory(base, ec)) {
            const char* tmp = std::getenv("TMPDIR");
            base = tmp && *tmp ? tmp : "/tmp";
        }
        // The pid zero-padded to a fixed width: the path's length then never varies, so
        // neither do the code paths taken on it (scripts/fuzz --runs is reproducible).
        char name[32];
        std::snprintf(name, sizeof name, "dermis-fuzz-%010ld", long(::getpid()));
        std::filesystem::path d = base / name;
        std::filesystem::create_directories(d);
        static const std::filesystem::path removeAtExit = d;
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(removeAtExit, ignored);
        });
        return d;
    }();
    return dir;
}

// Writes the input to workDir()/name (replacing it) and returns the path.
inline std::filesystem::path writeInput(const char* name, const uint8_t* data, size_t size) {
    const std::filesystem::path path = workDir() / name;
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (size && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    return path;
}

// The name the image8 target gives an input: input.img when it starts with a PNG, JPEG or
// BMP signature, else input.tga (loadImage8 knows TGA by its extension alone).
// tests/hostile/ImageReaderTest.cpp names its inputs the same way.
inline const char* image8Name(const uint8_t* data, size_t size) {
    auto startsWith = [&](std::initializer_list<uint8_t> magic) {
        return size >= magic.size() && std::equal(magic.begin(), magic.end(), data);
    };
    const bool signed_ = startsWith({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}) ||
                         startsWith({0xff, 0xd8, 0xff}) || startsWith({'B', 'M'});
    return signed_ ? "input.img" : "input.tga";
}

// The scene target's --set overrides: the input's leading "//set key=value" lines (16 at
// most; the rest of the text, those lines included, is the scene document, where they are
// comments). tests/hostile/SceneReaderTest.cpp replays the inputs the same way.
inline std::vector<std::string> sceneOverrides(const std::string& text) {
    std::vector<std::string> overrides;
    size_t pos = 0;
    while (text.compare(pos, 6, "//set ") == 0 && overrides.size() < 16) {
        const size_t end = text.find('\n', pos);
        const size_t stop = end == std::string::npos ? text.size() : end;
        overrides.push_back(text.substr(pos + 6, stop - pos - 6));
        if (end == std::string::npos) break;
        pos = end + 1;
    }
    return overrides;
}

}  // namespace dermis::fuzz
