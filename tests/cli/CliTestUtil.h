#pragma once
// Shared helpers of the `cli` suite: tiny scenes, file writers and the bad-input
// contract check (README §Commands: non-zero exit, one line on stderr that names the file
// and the problem, never a crash, never a partial file left where the output should be).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/TestSupport.h"

namespace dermis::clitest {

namespace fs = std::filesystem;
using dermis::test::CommandResult;

// The suite's minimal valid scene: builtin:plane under an orthographic camera, one
// head-on light without shadows, constant albedo, no specular; every target tiny so a
// run costs well under a second on llvmpipe.
inline nlohmann::json planeScene() {
    return nlohmann::json::parse(R"({
      "units_mm": 1.0,
      "camera": {"projection": "orthographic", "eye": [0,0,100], "target": [0,0,0], "ortho_height": 100},
      "lights": [{"type": "directional", "to_light": [0,0,1], "intensity": 1.0, "shadow": false}],
      "objects": [{"mesh": "builtin:plane", "transform": {"scale": 100}, "material": "skin"}],
      "materials": {"skin": {"albedo": [0.5,0.5,0.5], "profile": "gpu-gems-3", "specular": {"model": "none"}}},
      "render": {"width": 16, "height": 16, "irradiance_size": 32, "shadow_size": 64}
    })");
}

// A command's exit status and output, for a failed expectation's message.
inline std::string trace(const CommandResult& r) {
    return "\n  exit " + std::to_string(r.exitCode) + "\n  stderr: [" + r.err + "]\n  stdout: [" +
           r.out + "]";
}

// A fresh scratch folder named after the running test (parameterised names included).
inline fs::path testDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("cli_") + info->test_suite_name() + "_" + info->name();
    for (auto& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
    return dermis::test::scratchDir(name);
}

inline void writeText(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
    ASSERT_TRUE(out.good()) << "cannot write " << p;
}

inline void writeBytes(const fs::path& p, const std::vector<unsigned char>& bytes) {
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    ASSERT_TRUE(out.good()) << "cannot write " << p;
}

inline std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline void writeScene(const fs::path& p, const nlohmann::json& doc) {
    writeText(p, doc.dump(2));
}

// Single-quotes a path or value for /bin/sh (runDermis appends args as given).
inline std::string q(const std::string& s) {
    std::string r = "'";
    for (char c : s) {
        if (c == '\'')
            r += "'\\''";
        else
            r += c;
    }
    return r + "'";
}
inline std::string q(const fs::path& p) {
    return q(p.string());
}

inline std::string lower(std::string s) {
    for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

inline size_t lineCount(const std::string& s) {
    return size_t(std::count(s.begin(), s.end(), '\n'));
}

// Every regular file and folder below `root`, relative, dot-files (the writer's
// temporaries are ".NAME.PID.N.tmp") included.
inline std::set<std::string> listTree(const fs::path& root) {
    std::set<std::string> names;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(root, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        names.insert(fs::relative(it->path(), root).string());
    return names;
}

// What a bad input must produce. `file` is the name the message must contain (a base
// name or a path fragment); `words` are the problem's key words (case-insensitive; each
// entry may list alternatives separated by '|').
struct BadInput {
    std::string what;                // for the failure trace
    std::string args;                // appended to `dermis`
    std::string file;                // must appear in the message
    std::vector<std::string> words;  // must appear in the message
    fs::path out;                    // the --out / --json target that must not exist afterwards
};

// Runs one bad input in `dir` and checks the whole contract. Any entry that appears in
// `dir` during the run (the output, a temporary, a half-written file) is a failure.
inline CommandResult expectBadInput(const fs::path& dir, const BadInput& b) {
    SCOPED_TRACE("bad input: " + b.what + "\n  dermis " + b.args);
    const auto before = listTree(dir);
    CommandResult r = dermis::test::runDermis(b.args);
    const auto after = listTree(dir);
    const std::string trace = clitest::trace(r);

    EXPECT_NE(r.exitCode, 0) << "a bad input must exit non-zero" << trace;
    EXPECT_LT(r.exitCode, 128) << "the program was killed by a signal (crash)" << trace;
    EXPECT_EQ(lineCount(r.err), 1u) << "stderr must be exactly one line" << trace;
    EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n')
        << "stderr must be one complete line" << trace;
    EXPECT_EQ(r.err.rfind("dermis: ", 0), 0u) << "the message must start with 'dermis: '" << trace;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos)
        << "a bad input must be reported as such, not as an internal error" << trace;
    EXPECT_EQ(r.err.find("wrote"), std::string::npos)
        << "a failed run must not report an output" << trace;
    EXPECT_NE(r.err.find(b.file), std::string::npos)
        << "the message must name '" << b.file << "'" << trace;
    const std::string err = lower(r.err);
    for (const auto& word : b.words) {
        bool found = false;
        std::stringstream alts(word);
        std::string alt;
        while (std::getline(alts, alt, '|'))
            if (err.find(lower(alt)) != std::string::npos) found = true;
        EXPECT_TRUE(found) << "the message must say '" << word << "'" << trace;
    }
    if (!b.out.empty()) {
        EXPECT_FALSE(fs::exists(b.out))
            << "output " << b.out << " must not exist after a failed run" << trace;
    }
    std::vector<std::string> added;
    std::set_difference(after.begin(), after.end(), before.begin(), before.end(),
                        std::back_inserter(added));
    for (const auto& a : added)
        ADD_FAILURE() << "the failed run left '" << a << "' in " << dir << trace;
    // Remove what a misbehaving run left so the next check starts from the same folder.
    std::error_code ignored;
    for (auto it = added.rbegin(); it != added.rend(); ++it) fs::remove_all(dir / *it, ignored);
    return r;
}

// Sets an environment variable for one test and restores it afterwards (the child
// `dermis` started by std::system inherits this process's environment).
class ScopedEnv {
public:
    ScopedEnv(const char* name, const std::string& value) : mName(name) {
        if (const char* old = std::getenv(name)) mOld = old;
        ::setenv(name, value.c_str(), 1);
    }
    ~ScopedEnv() {
        if (mOld)
            ::setenv(mName.c_str(), mOld->c_str(), 1);
        else
            ::unsetenv(mName.c_str());
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    std::string mName;
    std::optional<std::string> mOld;
};

}  // namespace dermis::clitest
