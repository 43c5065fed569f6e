#include "Progress.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "dermis/base/Error.h"
#include "dermis/base/MessageText.h"

namespace dermis::app {

ProgressReporter::ProgressReporter(std::string label, bool quiet)
    : mLabel(std::move(label)),
      mQuiet(quiet),
      mTty(::isatty(STDERR_FILENO) == 1),
      mStart(std::chrono::steady_clock::now()) {}

void ProgressReporter::update(double fraction) {
    if (mQuiet) return;
    fraction = std::clamp(fraction, 0.0, 1.0);
    const int percent = int(std::floor(fraction * 100.0));
    if (mTty) {
        if (percent == mLastPercent) return;
        constexpr int kWidth = 40;
        const int full = percent * kWidth / 100;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - mStart).count();
        std::string eta;
        if (percent >= 2 && percent < 100) {
            const int left = int(std::lround(elapsed * (1.0 - fraction) / fraction));
            eta = left >= 60 ? fmt::format(", {} min {:02d} s left", left / 60, left % 60)
                             : fmt::format(", {} s left", left);
        }
        std::fprintf(stderr, "\rdermis: %s [%s%s] %3d%%%s\033[K", mLabel.c_str(),
                     std::string(size_t(full), '#').c_str(),
                     std::string(size_t(kWidth - full), ' ').c_str(), percent, eta.c_str());
        if (percent == 100) std::fputc('\n', stderr);
        std::fflush(stderr);
        mLastPercent = percent;
    } else {
        const int quarter = percent / 25;
        if (quarter <= mLastQuarter) return;
        std::fprintf(stderr, "dermis: %s %d%%\n", mLabel.c_str(), quarter * 25);
        mLastQuarter = quarter;
    }
}

void ProgressReporter::abandon() {
    if (!mQuiet && mTty && mLastPercent >= 0 && mLastPercent < 100) std::fputc('\n', stderr);
}

uint64_t parseSeed(const std::string& text, const char* option) {
    uint64_t seed = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, seed);
    const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
    if (digits && ec == std::errc::result_out_of_range)
        throw Error("{}: {} is out of range (0 to {})", option, base::quotedInput(text),
                    std::numeric_limits<uint64_t>::max());
    if (!digits || ec != std::errc() || ptr != end)
        throw Error("{}: expected an integer from 0 to {}, got {}", option,
                    std::numeric_limits<uint64_t>::max(), base::quotedInput(text));
    return seed;
}

}  // namespace dermis::app
