#pragma once
// The bench's profile summary: `perf record` attached to this very process (sampling every
// thread, CLOCK_MONOTONIC timestamps) while the bench runs a case once more, the pipeline's stage
// starts recorded on the same clock through the Progress interface, and each sample attributed
// to the stage running at its time. Linux perf only; without it the summary says so.
#include "base/Progress.h"

#include <chrono>
#include <map>
#include <string>
#include <sys/types.h>
#include <vector>

namespace sarsnap::cli {

/// Records when each pipeline stage starts (steady_clock, which is CLOCK_MONOTONIC on Linux).
class StageClock : public core::Progress {
public:
    void update(double) const override {}
    bool isCancelRequested() const override { return false; }
    void stage(const char* name) const override { marks_.push_back({name, std::chrono::steady_clock::now()}); }
    /// Closes the last stage (call after the run returns).
    void end() const { marks_.push_back({"", std::chrono::steady_clock::now()}); }
    struct Mark {
        std::string stage; ///< "" closes the previous one
        std::chrono::steady_clock::time_point at;
    };
    const std::vector<Mark>& marks() const { return marks_; }

private:
    mutable std::vector<Mark> marks_;
};

/// One profiled case: its stage intervals, and after attribution the top symbols per stage.
struct ProfiledCase {
    std::string name;
    std::vector<StageClock::Mark> marks;
    struct Entry {
        std::string symbol;
        int samples = 0;
    };
    std::map<std::string, std::vector<Entry>> topByStage; ///< stage -> symbols, most samples first
    std::map<std::string, int> samplesByStage;
};

class PerfSession {
public:
    /// Starts `perf record` on this process; `available()` false when perf is missing or refused.
    explicit PerfSession(const std::string& dataPath, int frequencyHz = 1999);
    ~PerfSession();
    bool available() const { return pid_ > 0; }
    /// Stops recording and attributes the samples to the cases' stages (top `top` per stage).
    void finish(std::vector<ProfiledCase>& cases, int top = 5);
    const std::string& why() const { return why_; }

private:
    std::string path_, why_;
    pid_t pid_ = -1;
};

/// A demangled symbol made short enough for a table: argument lists, std::function wrappers and
/// the project's namespaces removed ("applyNoise lambda" rather than a 300-character type).
std::string shortSymbol(const std::string& demangled);

/// Markdown: one section per case, one line per stage with its top symbols and sample shares.
std::string profileMarkdown(const std::vector<ProfiledCase>& cases);

} // namespace sarsnap::cli
