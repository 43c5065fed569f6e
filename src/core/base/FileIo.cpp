// Whole files in and out: readFileBytes, writeFileAtomic and lowerExtension (FileIo.h).
#include "dermis/base/FileIo.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>
#include <utility>

#include "dermis/base/Error.h"
#include "dermis/base/MessageText.h"

namespace dermis::base {
namespace fs = std::filesystem;

namespace {

// "256 MiB", "2 GiB", or bytes.
std::string sizeText(uint64_t bytes) {
    if (bytes >= (uint64_t(1) << 30) && bytes % (uint64_t(1) << 30) == 0)
        return fmt::format("{} GiB", bytes >> 30);
    if (bytes >= (uint64_t(1) << 20) && bytes % (uint64_t(1) << 20) == 0)
        return fmt::format("{} MiB", bytes >> 20);
    return fmt::format("{} bytes", bytes);
}

// Closes a descriptor once; close() reports the last write error on some file systems,
// so the writer calls it explicitly and checks it.
struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
    int release() { return std::exchange(fd, -1); }
};

// write() until all bytes are out; false with errno set on failure.
bool writeAll(int fd, std::span<const uint8_t> bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        if (n == 0) {
            errno = EIO;
            return false;
        }
        done += size_t(n);
    }
    return true;
}

// The file `path` names after following symbolic links (a dangling link: the file it
// would create). Relative link targets are relative to the link's folder.
fs::path followLinks(const fs::path& path, const std::string& name) {
    fs::path target = path;
    for (int hops = 0;; ++hops) {
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(target, ec))) return target;
        if (hops == 40) throw Error("{}: cannot write (too many levels of symbolic links)", name);
        const fs::path link = fs::read_symlink(target, ec);
        if (ec) throw Error("{}: cannot write ({})", name, ec.message());
        target = link.is_absolute() ? link : target.parent_path() / link;
    }
}

}  // namespace

std::vector<uint8_t> readFileBytes(const fs::path& path, uint64_t maxBytes) {
    const std::string name = displayPath(path);
    // O_NONBLOCK: a FIFO must not block the open; it is refused below like a device.
    Fd file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK)};
    if (file.fd < 0) {
        if (errno == ENOENT || errno == ENOTDIR) throw Error("{}: file not found", name);
        throw Error("{}: cannot open ({})", name, std::strerror(errno));
    }
    struct stat st {};
    if (::fstat(file.fd, &st) != 0) throw Error("{}: cannot read ({})", name, std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw Error("{}: is a folder, not a file", name);
    if (!S_ISREG(st.st_mode))
        throw Error("{}: is not a regular file (a device, FIFO or socket)", name);
    auto tooLarge = [&](uint64_t size) {
        return Error("{}: file is too large ({} bytes; the limit is {})", name, size,
                     sizeText(maxBytes));
    };
    if (uint64_t(st.st_size) > maxBytes) throw tooLarge(uint64_t(st.st_size));

    std::vector<uint8_t> bytes;
    bytes.reserve(size_t(st.st_size));
    uint8_t buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw Error("{}: cannot read ({})", name, std::strerror(errno));
        }
        if (n == 0) break;
        // A file that grows while it is read (or a /proc file, which reports size 0).
        if (bytes.size() + size_t(n) > maxBytes) throw tooLarge(bytes.size() + size_t(n));
        bytes.insert(bytes.end(), buffer, buffer + n);
    }
    return bytes;
}

void writeFileAtomic(const fs::path& path, std::span<const uint8_t> bytes) {
    const std::string name = displayPath(path);
    auto fail = [&](const std::string& reason) {
        throw Error("{}: cannot write ({})", name, reason);
    };
    // Through a symbolic link to what it names, so the link is kept.
    const fs::path target = followLinks(path, name);
    std::error_code ec;
    const fs::file_status targetStatus = fs::status(target, ec);
    if (fs::is_directory(targetStatus)) fail("it is a folder");

    if (fs::exists(targetStatus) && !fs::is_regular_file(targetStatus)) {
        // A device or FIFO cannot be replaced by a rename; write to it directly.
        Fd file{::open(target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY)};
        if (file.fd < 0) fail(std::strerror(errno));
        if (!writeAll(file.fd, bytes)) fail(std::strerror(errno));
        // Devices and FIFOs need not support fsync (EINVAL, ENOTSUP).
        if (::fsync(file.fd) != 0 && errno != EINVAL && errno != ENOTSUP && errno != EROFS)
            fail(std::strerror(errno));
        if (::close(file.release()) != 0) fail(std::strerror(errno));
        return;
    }

    // The temporary lives in the destination folder so the rename stays on one file
    // system and is atomic; mkstemp keeps concurrent writers apart, and its short name
    // keeps a destination name of up to NAME_MAX bytes legal.
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string temp = (folder / ".dermis-XXXXXX").string();
    Fd file{::mkstemp(temp.data())};
    if (file.fd < 0) fail(std::strerror(errno));
    auto failTemp = [&](int error) {
        if (file.fd >= 0) ::close(file.release());
        ::unlink(temp.c_str());
        fail(std::strerror(error));
    };
    // mkstemp creates the file 0600; an output gets the usual 0666 & ~umask, or the mode
    // of the file it replaces.
    mode_t mode = 0;
    if (fs::is_regular_file(targetStatus)) {
        struct stat st {};
        mode = ::stat(target.c_str(), &st) == 0 ? st.st_mode & 07777 : 0644;
    } else {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    if (::fchmod(file.fd, mode) != 0) failTemp(errno);
    if (!writeAll(file.fd, bytes)) failTemp(errno);
    if (::fsync(file.fd) != 0) failTemp(errno);
    if (::close(file.release()) != 0) failTemp(errno);
    if (::rename(temp.c_str(), target.c_str()) != 0) failTemp(errno);
}

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

}  // namespace dermis::base
