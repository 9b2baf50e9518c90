#include "BenchProfile.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <set>
#include <sstream>
#include <spawn.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace sarsnap::cli {

PerfSession::PerfSession(const std::string& dataPath, int frequencyHz) : path_(dataPath)
{
    const std::string pid = std::to_string(getpid()), freq = std::to_string(frequencyHz);
    std::vector<std::string> args = {"perf", "record", "-q", "-F", freq, "-k", "CLOCK_MONOTONIC", "-p", pid, "-o", path_};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    pid_t child = -1;
    const int rc = posix_spawnp(&child, "perf", &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
        why_ = "perf not found (install linux-perf)";
        return;
    }
    // perf opens its events on every thread of this process before it writes the file header;
    // give it time (its exit within that time means it was refused: perf_event_paranoid).
    for (int i = 0; i < 40; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
        int status = 0;
        if (waitpid(child, &status, WNOHANG) == child) {
            why_ = "perf record exited at once (perf_event_paranoid too strict?)";
            return;
        }
    }
    pid_ = child;
}

PerfSession::~PerfSession()
{
    if (pid_ > 0) {
        kill(pid_, SIGINT);
        int status = 0;
        waitpid(pid_, &status, 0);
    }
}

std::string shortSymbol(const std::string& s)
{
    std::string t = s;
    const std::string fh = "std::_Function_handler<void (cv::Range const&), ";
    if (t.rfind(fh, 0) == 0) t = t.substr(fh.size());
    // Drop everything inside parentheses and angle brackets, keeping "lambda" markers.
    std::string out;
    int paren = 0, angle = 0;
    bool lambda = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const char ch = t[i];
        if (ch == '(' && t.compare(i, 21, "(anonymous namespace)") == 0) {
            i += 20;
            continue;
        }
        if (ch == '(') {
            ++paren;
            continue;
        }
        if (ch == ')') {
            paren = std::max(0, paren - 1);
            continue;
        }
        if (ch == '<' && paren == 0 && t.compare(i, 2, "<=") != 0 && (out.empty() || out.back() != 'r')) {
            ++angle;
            continue;
        }
        if (ch == '>') {
            angle = std::max(0, angle - 1);
            continue;
        }
        if (paren || angle) continue;
        if (ch == '{' && t.compare(i, 7, "{lambda") == 0) {
            lambda = true;
            const std::size_t e = t.find('}', i);
            i = e == std::string::npos ? t.size() : e;
            continue;
        }
        out += ch;
    }
    for (const std::string ns : {"sarsnap::core::", "sarsnap::cli::", "::_M_invoke", "GeographicLib::"}) {
        for (std::size_t p; (p = out.find(ns)) != std::string::npos;) out.erase(p, ns.size());
    }
    for (std::size_t p; (p = out.find("::::")) != std::string::npos;) out.erase(p, 2);
    for (std::size_t p; (p = out.find("::operator")) != std::string::npos;) out.erase(p, 10);
    while (!out.empty() && (out.back() == ':' || out.back() == ' ')) out.pop_back();
    while (!out.empty() && (out.front() == ':' || out.front() == ' ')) out.erase(0, 1);
    if (out.size() > 2 && out.compare(out.size() - 2, 2, "::") == 0) out.resize(out.size() - 2);
    if (lambda) out += " lambda";
    return out.empty() ? s : out;
}

void PerfSession::finish(std::vector<ProfiledCase>& cases, int top)
{
    if (pid_ <= 0) return;
    kill(pid_, SIGINT);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    const std::string cmd = "perf script -i '" + path_ + "' -F time,ip,sym --ns 2>/dev/null";
    FILE* in = popen(cmd.c_str(), "r");
    if (!in) {
        why_ = "perf script failed";
        return;
    }
    // Stage intervals of every case on the monotonic clock, in nanoseconds.
    struct Interval {
        long long from, to;
        ProfiledCase* c;
        std::string stage;
    };
    std::vector<Interval> iv;
    for (ProfiledCase& c : cases)
        for (std::size_t i = 0; i + 1 < c.marks.size(); ++i) {
            if (c.marks[i].stage.empty()) continue;
            auto ns = [](std::chrono::steady_clock::time_point t) {
                return static_cast<long long>(std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count());
            };
            iv.push_back({ns(c.marks[i].at), ns(c.marks[i + 1].at), &c, c.marks[i].stage});
        }
    std::sort(iv.begin(), iv.end(), [](const Interval& a, const Interval& b) { return a.from < b.from; });
    std::map<std::pair<ProfiledCase*, std::string>, std::map<std::string, int>> counts;
    char buf[8192];
    while (std::fgets(buf, sizeof buf, in)) {
        std::string line(buf);
        const std::size_t colon = line.find(':');
        if (colon == std::string::npos) continue;
        std::string ts = line.substr(0, colon);
        ts.erase(0, ts.find_first_not_of(' '));
        const std::size_t dot = ts.find('.');
        if (dot == std::string::npos) continue;
        const long long t = std::atoll(ts.substr(0, dot).c_str()) * 1000000000LL + std::atoll(ts.substr(dot + 1).c_str());
        std::string sym = line.substr(colon + 1);
        sym.erase(0, sym.find_first_not_of(" \t"));
        while (!sym.empty() && (sym.back() == '\n' || sym.back() == ' ')) sym.pop_back();
        // "ip symbol": drop the address if perf printed one.
        if (const std::size_t sp = sym.find(' '); sp != std::string::npos && sym.find_first_not_of("0123456789abcdef") == sp)
            sym = sym.substr(sp + 1);
        auto it = std::upper_bound(iv.begin(), iv.end(), t, [](long long v, const Interval& a) { return v < a.from; });
        if (it == iv.begin()) continue;
        --it;
        if (t >= it->to) continue;
        ++counts[{it->c, it->stage}][shortSymbol(sym)];
    }
    pclose(in);
    std::error_code ec;
    std::filesystem::remove(path_, ec);
    for (auto& [k, m] : counts) {
        std::vector<ProfiledCase::Entry> v;
        int total = 0;
        for (auto& [s, n] : m) {
            v.push_back({s, n});
            total += n;
        }
        std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.samples > b.samples; });
        if (static_cast<int>(v.size()) > top) v.resize(top);
        k.first->topByStage[k.second] = v;
        k.first->samplesByStage[k.second] = total;
    }
}

std::string profileMarkdown(const std::vector<ProfiledCase>& cases)
{
    std::ostringstream o;
    for (const ProfiledCase& c : cases) {
        o << "### " << c.name << "\n\n| stage | samples | top entries (share of the stage's samples) |\n|---|---|---|\n";
        std::set<std::string> done; // a stage marked in several runs: one line
        for (const StageClock::Mark& m : c.marks) {
            if (m.stage.empty() || !c.topByStage.count(m.stage) || !done.insert(m.stage).second) continue;
            const int total = c.samplesByStage.at(m.stage);
            o << "| " << m.stage << " | " << total << " | ";
            bool first = true;
            for (const auto& e : c.topByStage.at(m.stage)) {
                char pct[32];
                std::snprintf(pct, sizeof pct, "%.0f %%", 100.0 * e.samples / std::max(1, total));
                o << (first ? "" : "; ") << "`" << e.symbol << "` " << pct;
                first = false;
            }
            o << " |\n";
        }
        o << "\n";
    }
    return o.str();
}

} // namespace sarsnap::cli
