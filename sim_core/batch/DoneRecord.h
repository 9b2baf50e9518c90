#pragma once
// The done-record of one batch job, DIR/<id>/done.json, written atomically after the job's
// outputs: its presence with "ok" and the same request hash is what makes a rerun skip the job.
// A folder without one was not run or was interrupted, and is redone.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sarsnap::core {

struct DoneRecord {
    std::string id;
    std::size_t index = 0; ///< position in the job list
    bool ok = false;
    std::string error;                        ///< why it failed (empty when ok)
    std::string requestHash;                  ///< requestHash() of the resolved request and outputs
    double startedUnix = 0, finishedUnix = 0; ///< seconds since 1970 UTC
    std::string startedUtc, finishedUtc;      ///< the same as ISO 8601 with milliseconds
    double wallMs = 0;                        ///< the whole job: resolve, simulate, write
    double pipelineMs = 0;                    ///< the pipeline's own total (stages)
    double writeMs = 0;                       ///< writing the outputs
    double shadowFraction = -1;               ///< shadowed pixels / all pixels, -1 when failed
    double fallbackFraction = -1;             ///< pixels on fallback elevation / all pixels, -1 when failed
    std::vector<std::string> files;           ///< output file names inside DIR/<id>/
    std::string shard;                        ///< "K/N" of the run that wrote it
    std::string host;
    long pid = 0;
};

/// 16 hex digits of FNV-1a 64 over the JSON text (nlohmann's dump: keys sorted, shortest
/// round-trip numbers), the same on every platform for the same request.
std::string requestHash(const nlohmann::json& canonical);

inline constexpr const char* kDoneRecordName = "done.json";

nlohmann::json doneRecordToJson(const DoneRecord& r);
/// Writes `path` atomically (base/AtomicFiles). Throws InputError naming it.
void writeDoneRecord(const DoneRecord& r, const std::string& path);
/// nullopt when absent or unreadable (a record is replaced whole, so unreadable means damaged
/// by hand: the job is redone).
std::optional<DoneRecord> readDoneRecord(const std::string& path);

/// Seconds since 1970 UTC as ISO 8601 with milliseconds: "2026-12-13T09:48:44.123Z".
std::string isoUtc(double unixSeconds);

} // namespace sarsnap::core
