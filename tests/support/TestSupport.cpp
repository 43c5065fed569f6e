#include "support/TestSupport.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace dermis::test {

std::optional<std::filesystem::path> findAssetDir(const std::string& probe) {
    const char* env = std::getenv("DERMIS_ASSET_PATH");
    std::string paths = env ? env : "";
    paths += ":" DERMIS_SOURCE_DIR "/assets";
    std::stringstream ss(paths);
    std::string dir;
    while (std::getline(ss, dir, ':')) {
        if (dir.empty()) continue;
        if (std::filesystem::exists(std::filesystem::path(dir) / probe))
            return std::filesystem::path(dir);
    }
    return std::nullopt;
}

std::filesystem::path scratchDir(const std::string& testName) {
    auto dir = std::filesystem::path(DERMIS_BINARY_DIR) / "test-output" / testName;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

static std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

CommandResult runDermis(const std::string& args) {
    static int counter = 0;
    auto dir = std::filesystem::path(DERMIS_BINARY_DIR) / "test-output" / "cmd";
    std::filesystem::create_directories(dir);
    std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
    auto outPath = dir / (tag + ".out");
    auto errPath = dir / (tag + ".err");
    std::string cmd = std::string("\"") + DERMIS_EXECUTABLE + "\" " + args + " >\"" +
                      outPath.string() + "\" 2>\"" + errPath.string() + "\" </dev/null";
    int status = std::system(cmd.c_str());
    CommandResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(outPath);
    r.err = slurp(errPath);
    std::filesystem::remove(outPath);
    std::filesystem::remove(errPath);
    return r;
}

}  // namespace dermis::test
