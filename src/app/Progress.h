#pragma once
// What the long-running commands (bake ao, reference) share: the progress bar on stderr and
// the --seed parser.
#include <chrono>
#include <cstdint>
#include <string>

namespace dermis::app {

// Progress on stderr: a bar redrawn in place on a terminal, with the time left once a
// few percent are done; on a pipe or a log file, where '\r' would pile up, a line at each
// quarter. `label` says what runs ("baking AO").
class ProgressReporter {
public:
    ProgressReporter(std::string label, bool quiet);

    void update(double fraction);
    // After an error or an interruption, end the half-drawn bar so the next message starts
    // on its own line.
    void abandon();

private:
    std::string mLabel;
    bool mQuiet;
    bool mTty;
    std::chrono::steady_clock::time_point mStart;
    int mLastPercent = -1;  // terminal: the percentage drawn last
    int mLastQuarter = 0;   // pipe: the last quarter printed (0 = none yet)
};

// --seed: a decimal integer in [0, 2^64 − 1]; a sign, a fraction or a larger number is an
// error naming `option`, not a wrapped seed.
uint64_t parseSeed(const std::string& text, const char* option = "--seed");

}  // namespace dermis::app
