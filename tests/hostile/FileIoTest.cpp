// Hostile files under every reader (base::readFileBytes) and atomic writes: files that are
// not regular or too large are refused before reading, fast; a write through a long name,
// a symlink or onto a full device fails with one line or succeeds, and new files get the
// usual mode.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <string>
#include <vector>

#include "dermis/base/Error.h"
#include "dermis/base/FileIo.h"
#include "dermis/io/image/ImageFile.h"
#include "dermis/io/mesh/MeshLoader.h"
#include "hostile/HostileSupport.h"
#include "support/TestSupport.h"

using namespace dermis;
using namespace dermis::io;
namespace fs = std::filesystem;

using dermis::test::thrownMessage;
using dermis::test::writeText;
using dermis::test::hostile::secondsOf;

// ---- files that are not regular, or too large ----------------------------------------

TEST(HostileFiles, DevicesAndFifosAreRefusedBeforeReading) {
    const fs::path dir = dermis::test::scratchDir("HostileDevices");
    std::string m;
    const double s =
        secondsOf([&] { m = thrownMessage([] { base::readFileBytes("/dev/zero"); }); });
    EXPECT_NE(m.find("/dev/zero: is not a regular file"), std::string::npos) << m;
    EXPECT_LT(s, 1.0);
    ASSERT_EQ(::mkfifo((dir / "pipe.obj").c_str(), 0600), 0);
    m = thrownMessage([&] { loadMesh(dir / "pipe.obj"); });  // must not block on the open
    EXPECT_NE(m.find("pipe.obj: is not a regular file"), std::string::npos) << m;
    fs::create_symlink("/dev/zero", dir / "zero.obj");
    m = thrownMessage([&] { loadMesh(dir / "zero.obj"); });
    EXPECT_NE(m.find("zero.obj: is not a regular file"), std::string::npos) << m;
    fs::create_directory(dir / "folder.png");
    m = thrownMessage([&] { loadImage8(dir / "folder.png"); });
    EXPECT_NE(m.find("folder.png: is a folder"), std::string::npos) << m;
}

TEST(HostileFiles, SizeLimitIsCheckedBeforeReading) {
    const fs::path dir = dermis::test::scratchDir("HostileSize");
    // A sparse file: 257 MiB by its size, no blocks on disk.
    const fs::path big = dir / "big.json";
    writeText(big, "{}");
    fs::resize_file(big, base::kMaxDocumentFileBytes + (uint64_t(1) << 20));
    std::string m;
    const double s = secondsOf(
        [&] { m = thrownMessage([&] { base::readFileBytes(big, base::kMaxDocumentFileBytes); }); });
    EXPECT_NE(m.find("big.json: file is too large"), std::string::npos) << m;
    EXPECT_NE(m.find("256 MiB"), std::string::npos) << m;
    EXPECT_LT(s, 1.0);
    writeText(dir / "small.bin", std::string(100, 'x'));
    EXPECT_EQ(base::readFileBytes(dir / "small.bin", 100).size(), 100u);
    m = thrownMessage([&] { base::readFileBytes(dir / "small.bin", 99); });
    EXPECT_NE(m.find("small.bin: file is too large (100 bytes; the limit is 99 bytes)"),
              std::string::npos)
        << m;
}

// ---- atomic writes -------------------------------------------------------------------

TEST(HostileWrites, LongNamesSymlinksAndFullDevices) {
    const fs::path dir = dermis::test::scratchDir("HostileWrites");
    const std::vector<uint8_t> bytes{1, 2, 3};
    // A legal 244-byte name: the temporary must not add a suffix past NAME_MAX (255).
    const fs::path longName = dir / (std::string(240, 'a') + ".png");
    ASSERT_EQ(longName.filename().string().size(), 244u);
    EXPECT_EQ(thrownMessage([&] { base::writeFileAtomic(longName, bytes); }), "");
    EXPECT_EQ(base::readFileBytes(longName), bytes);

    // A link to a regular file: the file is replaced, the link kept.
    writeText(dir / "target.json", "old");
    fs::create_symlink("target.json", dir / "link.json");
    EXPECT_EQ(thrownMessage([&] { base::writeFileAtomic(dir / "link.json", bytes); }), "");
    EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
    EXPECT_EQ(base::readFileBytes(dir / "target.json"), bytes);

    // A link to /dev/full: ENOSPC is an error, the link stays a link.
    fs::create_symlink("/dev/full", dir / "full.png");
    const std::string m = thrownMessage([&] { base::writeFileAtomic(dir / "full.png", bytes); });
    EXPECT_NE(m.find("full.png: cannot write (No space left on device)"), std::string::npos) << m;
    EXPECT_TRUE(fs::is_symlink(dir / "full.png"));

    // No temporaries left behind.
    size_t entries = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        ++entries;
        EXPECT_NE(e.path().filename().string().rfind(".dermis-", 0), 0u) << e.path();
    }
    EXPECT_EQ(entries, 4u);
}

TEST(HostileWrites, NewFilesGetTheUsualMode) {
    const fs::path dir = dermis::test::scratchDir("HostileWriteMode");
    const mode_t mask = ::umask(022);
    base::writeFileAtomic(dir / "out.bin", std::vector<uint8_t>{7});
    ::umask(mask);
    struct stat st {};
    ASSERT_EQ(::stat((dir / "out.bin").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0644u);  // not mkstemp's 0600
}
