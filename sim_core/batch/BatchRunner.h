#pragma once
// Runs one shard of a job list in one process: resolves each job's request (its scene loaded
// once, batch/SceneCache.h), orders them by terrain locality, skips jobs whose done-record says
// they are done with the same request, and for the others writes DIR/<id>/snapshot.* all or
// nothing (output/SnapshotWriter) and then DIR/<id>/done.json. A failing job records its error
// and the shard goes on.
#include "batch/BatchJob.h"
#include "batch/Shard.h"
#include "sar/SnapshotRequest.h"

#include <functional>
#include <string>
#include <vector>

namespace sarsnap::core {

class SceneCache;

struct BatchOptions {
    std::string outDir; ///< DIR; must exist
    Shard shard;
    bool layers = false;             ///< also every intermediate layer (snapshotOutputPaths)
    std::vector<std::string> inputs; ///< files no output may overwrite (the job file)
};

enum class JobOutcome { Done, Skipped, Failed };

struct JobReport {
    const BatchJob* job = nullptr;
    JobOutcome outcome = JobOutcome::Failed;
    std::string error;
    double wallMs = 0;
};

struct BatchSummary {
    std::size_t inShard = 0, done = 0, skipped = 0, failed = 0;
    std::size_t sceneLoads = 0;
    double seconds = 0; ///< wall time of the whole shard, resolve included
};

/// The prefix of a job's outputs: DIR/<id>/snapshot.
std::string jobOutputPrefix(const std::string& outDir, const std::string& id);

/// The job's full request: its scene's defaults, then the job's fields over them (relative scene
/// paths against the job file's folder), then a generated job's ownship placement. Throws
/// InputError naming the job's origin and field.
SnapshotRequest resolveJob(const BatchJob& job, SceneCache& scenes);

/// What the done-record's hash covers: the resolved request (with the scene as the job names
/// it, so the hash does not depend on where the job file is or how it was named on the command
/// line) and which outputs were asked for.
std::string jobHash(const BatchJob& job, const SnapshotRequest& request, bool layers);

/// Runs the shard's jobs; `onJob` hears about each as it finishes (for progress lines).
BatchSummary runBatch(const std::vector<BatchJob>& jobs, const BatchOptions& options,
                      const std::function<void(const JobReport&)>& onJob = {});

} // namespace sarsnap::core
