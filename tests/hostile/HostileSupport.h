#pragma once
// What the hostile-input suites share: a message is one line, the time a load takes, and
// the fuzz targets' inputs (tests/fuzz/corpus/<target>/ and tests/fuzz/regressions/<target>/)
// replayed as the fuzz targets replay them (tests/fuzz/Fuzz*.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "dermis/base/Error.h"

namespace dermis::test::hostile {

namespace fs = std::filesystem;

inline void expectOneLine(const std::string& message) {
    EXPECT_FALSE(message.empty()) << "expected an Error";
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.find('\r'), std::string::npos) << message;
}

inline double secondsOf(const std::function<void()>& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline const fs::path kFuzzDir = fs::path(DERMIS_SOURCE_DIR) / "tests" / "fuzz";

// The files of corpus/<target> and regressions/<target>, sorted.
inline std::vector<fs::path> inputsOf(const std::string& target) {
    std::vector<fs::path> files;
    for (const char* folder : {"corpus", "regressions"}) {
        const fs::path dir = kFuzzDir / folder / target;
        if (!fs::is_directory(dir)) continue;
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

inline std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Copies `input` to a temporary file named `name` (the loaders dispatch on the extension,
// and the fuzz targets name their input so; `name` is a string or a function of the
// input's bytes) and runs `load` on it.
template <typename Name, typename Load>
void expectLoadsOrError(const std::string& target, Name&& name, Load&& load) {
    const std::vector<fs::path> inputs = inputsOf(target);
    ASSERT_FALSE(inputs.empty()) << "no inputs in " << (kFuzzDir / "corpus" / target);
    const fs::path dir = fs::temp_directory_path() / ("dermis-fuzz-regression-" + target);
    fs::create_directories(dir);
    for (const fs::path& input : inputs) {
        SCOPED_TRACE(input.string());
        fs::path copy;
        if constexpr (std::is_invocable_v<Name, const std::string&>)
            copy = dir / name(readFile(input));
        else
            copy = dir / name;
        fs::copy_file(input, copy, fs::copy_options::overwrite_existing);
        try {
            load(copy, fs::file_size(copy));
        } catch (const Error&) {
            // expected for bad input
        }
    }
    fs::remove_all(dir);
}

}  // namespace dermis::test::hostile
