#pragma once
// One job of a batch: an id and a request (the request schema of sar/SnapshotRequest.h), read
// from a JSON-lines file (one request per line, each with an "id") or expanded from a generator
// spec (batch/JobGenerator.h). A line that cannot be read is still a job, one that fails with the
// reason, so fixing it later does not move any other job to another shard.
#include "base/JsonUtil.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace sarsnap::core {

/// The parameters a generated job was made from (for listings and the order test).
struct GeneratedParams {
    double latDeg = 0, lonDeg = 0, scaleNmi = 0, rangeNmi = 0, bearingDeg = 0, altFt = 0, headingDeg = 0;
    std::string mode, fidelity, sensor;
    std::uint64_t seed = 0;
};

struct BatchJob {
    std::size_t index = 0; ///< position in the job list, 0-based: what shards are cut by
    std::string id;        ///< folder name of its outputs under the batch's --out
    std::string origin;    ///< where it came from for messages: "jobs.jsonl:17", "spec.json: job 17"
    Json request;          ///< the request without "id" (null when `error` is set)
    std::string error;     ///< why the job's line could not be read (the job fails with it)
    std::string baseDir;   ///< relative scene paths in the request are relative to this folder
    std::optional<GeneratedParams> generated;
};

/// An id is a folder name: 1..128 of [A-Za-z0-9._-], not starting with '.'; empty when valid,
/// else why not.
std::string idProblem(const std::string& id);

/// Reads a job list: a generator spec when the file is one JSON object with a "generate" member,
/// otherwise JSON lines (blank lines are skipped but keep the line numbers). InputError naming
/// the file for a file that cannot be read or a bad generator spec; bad lines become failing
/// jobs (error naming the line and field). Duplicate ids: the later line fails, naming the first.
std::vector<BatchJob> readJobsFile(const std::string& path);

/// The JSON-lines part of readJobsFile, on text (`file` names it in messages).
std::vector<BatchJob> parseJobLines(const std::string& text, const std::string& file, const std::string& baseDir);

/// One line describing a job for `batch --list`: index, id and, for generated jobs, the
/// parameters (fixed decimals); otherwise the request JSON.
std::string describeJob(const BatchJob& job);

} // namespace sarsnap::core
