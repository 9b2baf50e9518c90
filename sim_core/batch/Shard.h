#pragma once
// Shard K of N of a job list: every N-th job, starting at job K (K counts from 0), so N
// processes split the work with no coordination. The shard comes from --shard K/N or from the
// scheduler's environment (Slurm job arrays, Kubernetes Indexed Jobs).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace sarsnap::core {

struct Shard {
    std::size_t index = 0; ///< K, 0 <= K < N
    std::size_t count = 1; ///< N >= 1
    /// Whether job number `jobIndex` (0-based position in the job list) belongs to this shard.
    bool contains(std::size_t jobIndex) const { return jobIndex % count == index; }
    std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// The most shards a job list is split into (a sanity bound against typos like 0/10000000000).
inline constexpr std::size_t kMaxShards = 1000000;

/// "K/N" -> Shard; InputError naming `what` (e.g. "option --shard") and the text when K or N
/// is not an integer, N < 1, N > kMaxShards or K >= N.
Shard parseShard(const std::string& text, const std::string& what = "option --shard");

/// The shard from the environment (`getenv` is injectable for tests), first match wins:
///   SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT   (K = (ID - SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP,
///                                                 each when set)
///   JOB_COMPLETION_INDEX, SARSNAP_SHARD_COUNT     (Kubernetes Indexed Job; the count is ours to set)
/// nullopt when neither index variable is set. InputError naming the variable when one is set
/// but malformed, or its count is missing.
std::optional<Shard> shardFromEnvironment(const std::function<const char*(const char*)>& getenv);

} // namespace sarsnap::core
