#pragma once
// Whole files in and out: a size-limited reader that refuses anything but a regular file,
// an atomic writer, the size limits on input files, and a path's lower-case extension.
//
// Errors: both throw dermis::Error with one line that names the file and the problem.
// The writer is atomic: it writes a temporary file in the destination folder and renames
// it over the destination, so a failed write never leaves a partial file where the output
// should be (README §Commands).
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace dermis::base {

// Size limits on input files (docs/scene-format.md, "Limits"): scene files and `dermis
// fit` parameter files are text; meshes, glTF buffers and images are data.
constexpr uint64_t kMaxDocumentFileBytes = uint64_t(256) << 20;  // 256 MiB
constexpr uint64_t kMaxDataFileBytes = uint64_t(2) << 30;        // 2 GiB

// The whole file, which must be a regular file (symbolic links are followed) of at most
// `maxBytes`: a folder, a device such as /dev/zero, a FIFO or a socket is refused
// before anything is read. Throws Error ("<path>: file not found", "<path>: is a
// folder, not a file", "<path>: is not a regular file (a device, FIFO or socket)",
// "<path>: file is too large (N bytes; the limit is 256 MiB)", "<path>: cannot read (...)").
std::vector<uint8_t> readFileBytes(const std::filesystem::path& path,
                                   uint64_t maxBytes = kMaxDataFileBytes);

// Writes `bytes` to a temporary file beside `path` (".dermis-XXXXXX", so a name of up
// to NAME_MAX bytes stays legal), flushes it to disk, then renames it over `path`.
// On any failure the temporary is removed and Error names `path` and the reason.
// The destination folder must exist (it is not created). When `path` is a symbolic
// link, the file it points to is written: a regular file (or a missing one) is replaced
// atomically and the link kept; a non-regular target (a device such as /dev/full or
// /dev/null, a FIFO) is written directly, and a failed write (ENOSPC) is an Error.
void writeFileAtomic(const std::filesystem::path& path, std::span<const uint8_t> bytes);

// The path's extension as std::filesystem::path::extension() gives it (the last '.' of
// the file name and what follows), with ASCII letters lowered: "face.PNG" → ".png",
// "a.tar.GZ" → ".gz"; "" when the name has no extension (or is a dot file, ".hdr").
std::string lowerExtension(const std::filesystem::path& path);

}  // namespace dermis::base
