#include "batch/Shard.h"

#include "base/Error.h"

#include <algorithm>
#include <cctype>

namespace sarsnap::core {

namespace {

/// A non-negative decimal integer, nothing else (no sign, no spaces, no exponent).
std::optional<std::size_t> parseCount(const std::string& s)
{
    if (s.empty() || s.size() > 12) return std::nullopt;
    std::size_t v = 0;
    for (char c : s) {
        if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
        v = v * 10 + static_cast<std::size_t>(c - '0');
    }
    return v;
}

Shard checked(std::size_t k, std::size_t n, const std::string& what, const std::string& text)
{
    if (n < 1 || n > kMaxShards) throw InputError(what + ": shard count must be 1.." + std::to_string(kMaxShards) + ", got '" + text + "'");
    if (k >= n) throw InputError(what + ": shard index must be 0.." + std::to_string(n - 1) + " (K counts from 0), got '" + text + "'");
    return {k, n};
}

} // namespace

Shard parseShard(const std::string& text, const std::string& what)
{
    const auto slash = text.find('/');
    const auto k = slash == std::string::npos ? std::nullopt : parseCount(text.substr(0, slash));
    const auto n = slash == std::string::npos ? std::nullopt : parseCount(text.substr(slash + 1));
    if (!k || !n) throw InputError(what + ": expected K/N with integers 0 <= K < N (e.g. 0/4), got '" + text + "'");
    return checked(*k, *n, what, text);
}

std::optional<Shard> shardFromEnvironment(const std::function<const char*(const char*)>& getenv)
{
    auto number = [&](const char* name) -> std::optional<std::size_t> {
        const char* v = getenv(name);
        if (!v) return std::nullopt;
        const auto n = parseCount(v);
        if (!n) throw InputError(std::string("environment variable ") + name + ": expected a non-negative integer, got '" + v + "'");
        return n;
    };
    if (const auto id = number("SLURM_ARRAY_TASK_ID")) {
        const auto count = number("SLURM_ARRAY_TASK_COUNT");
        if (!count) throw InputError("environment variable SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not");
        // An array declared --array=1-4 numbers its tasks from 1: shards still count from 0.
        // --array=0-6:2 steps by 2: shard = (ID - MIN) / STEP.
        const std::size_t min = number("SLURM_ARRAY_TASK_MIN").value_or(0);
        const std::size_t step = std::max<std::size_t>(1, number("SLURM_ARRAY_TASK_STEP").value_or(1));
        if (*id < min) throw InputError("environment variable SLURM_ARRAY_TASK_ID is below SLURM_ARRAY_TASK_MIN");
        const std::size_t k = (*id - min) / step;
        return checked(k, *count, "environment SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT",
                       std::to_string(k) + "/" + std::to_string(*count));
    }
    if (const auto index = number("JOB_COMPLETION_INDEX")) {
        const auto count = number("SARSNAP_SHARD_COUNT");
        if (!count)
            throw InputError("environment variable JOB_COMPLETION_INDEX is set but SARSNAP_SHARD_COUNT is not "
                             "(set it to the Indexed Job's completions)");
        return checked(*index, *count, "environment JOB_COMPLETION_INDEX/SARSNAP_SHARD_COUNT",
                       std::to_string(*index) + "/" + std::to_string(*count));
    }
    return std::nullopt;
}

} // namespace sarsnap::core
