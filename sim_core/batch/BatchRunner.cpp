#include "batch/BatchRunner.h"

#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "base/Geo.h"
#include "base/Units.h"
#include "batch/DoneRecord.h"
#include "batch/LocalityOrder.h"
#include "batch/SceneCache.h"
#include "output/SnapshotWriter.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>

namespace sarsnap::core {

namespace fs = std::filesystem;

namespace {

double nowUnix()
{
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}

double msSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string hostName()
{
    char buf[256] = {};
    if (gethostname(buf, sizeof buf - 1) != 0) return {};
    return buf;
}

std::string resolvePath(const std::string& p, const std::string& baseDir)
{
    if (p.empty() || p == "default" || baseDir.empty() || fs::path(p).is_absolute()) return p;
    return (fs::path(baseDir) / p).string();
}

/// Leftovers of an interrupted write (base/AtomicFiles temporaries: ".NAME.partPID.EXT") and the
/// old done-record: removed before a job is redone, so the folder holds nothing stale.
void clearJobFolder(const fs::path& dir)
{
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (!name.empty() && name[0] == '.' && name.find(".part") != std::string::npos) fs::remove(e.path(), ec);
    }
    fs::remove(dir / kDoneRecordName, ec);
}

/// What the first pass keeps of a job: its hash and whether it resolved, not the request itself
/// (a shard of 100,000 requests with their kernels and tables would take gigabytes); the request
/// is resolved again, deterministically, when the job runs.
struct Resolved {
    const BatchJob* job;
    bool resolved = false;
    std::string error;
    std::string hash;
};

} // namespace

std::string jobOutputPrefix(const std::string& outDir, const std::string& id) { return (fs::path(outDir) / id / "snapshot").string(); }

std::string jobHash(const BatchJob& job, const SnapshotRequest& request, bool layers)
{
    Json r = requestToJson(request);
    if (job.request.is_object() && job.request.contains("scene")) r["scene"] = job.request["scene"];
    return requestHash({{"request", r}, {"layers", layers}});
}

SnapshotRequest resolveJob(const BatchJob& job, SceneCache& scenes)
{
    if (!job.error.empty()) throw InputError(job.error);
    const SnapshotRequest named = requestFromJson(job.request, job.origin);
    SceneRef ref = named.scene;
    if (ref.manifest.empty() && ref.dem.empty())
        throw InputError(describe(job.origin, "scene", "missing (\"default\", a manifest path, or {\"dem\": ...})"));
    ref.manifest = resolvePath(ref.manifest, job.baseDir);
    ref.dem = resolvePath(ref.dem, job.baseDir);
    for (auto& f : ref.features) f = resolvePath(f, job.baseDir);

    SnapshotPipeline& pipeline = scenes.pipeline(ref);
    const SceneDefaults& d = pipeline.scene().defaults();
    SnapshotRequest base;
    base.scene = ref;
    base.patch.center = d.patchCenter;
    base.patch.scaleNmi = d.scaleNmi;
    base.patch.grid = d.grid;
    base.patch.ownship = d.ownship;
    SnapshotRequest r = requestFromJson(job.request, job.origin, base);
    r.scene = ref;
    if (job.generated) {
        const GeneratedParams& g = *job.generated;
        r.patch.ownship.position = pointAtRangeBearingTo(r.patch.center, nmiToM(g.rangeNmi), g.bearingDeg);
        r.patch.ownship.altFt = g.altFt;
        r.patch.ownship.headingDeg = g.headingDeg;
    }
    return r;
}

BatchSummary runBatch(const std::vector<BatchJob>& jobs, const BatchOptions& options, const std::function<void(const JobReport&)>& onJob)
{
    const auto t0 = std::chrono::steady_clock::now();
    if (!fs::is_directory(options.outDir)) throw InputError("--out " + options.outDir + ": not an existing folder");
    BatchSummary summary;
    SceneCache scenes;

    // Resolve the shard's jobs first (scenes load here, once each), then order them.
    std::vector<Resolved> shard;
    std::vector<LocalityKey> keys;
    for (const BatchJob& job : jobs) {
        if (!options.shard.contains(job.index)) continue;
        Resolved r{&job, false, {}, {}};
        LocalityKey k;
        k.index = job.index;
        try {
            const SnapshotRequest req = resolveJob(job, scenes);
            r.hash = jobHash(job, req, options.layers);
            r.resolved = true;
            k.scene = sceneKey(req.scene);
            k.latDeg = req.patch.center.latDeg;
            k.lonDeg = req.patch.center.lonDeg;
        } catch (const std::exception& e) {
            r.error = e.what();
        }
        shard.push_back(std::move(r));
        keys.push_back(std::move(k));
    }
    summary.inShard = shard.size();

    const std::string host = hostName();
    for (std::size_t i : localityOrder(keys)) {
        const Resolved& r = shard[i];
        const BatchJob& job = *r.job;
        const auto jobStart = std::chrono::steady_clock::now();
        JobReport report{&job, JobOutcome::Failed, {}, 0};
        const fs::path dir = fs::path(options.outDir) / job.id;
        const fs::path recordPath = dir / kDoneRecordName;

        DoneRecord rec;
        rec.id = job.id;
        rec.index = job.index;
        rec.requestHash = r.hash;
        rec.shard = options.shard.text();
        rec.host = host;
        rec.pid = static_cast<long>(getpid());
        rec.startedUnix = nowUnix();
        try {
            std::error_code ec;
            fs::create_directories(dir, ec);
            if (ec) throw InputError(describe(dir.string(), "", "cannot create the job's folder: " + ec.message()));
            if (r.resolved) {
                if (const auto old = readDoneRecord(recordPath.string()); old && old->ok && old->requestHash == r.hash) {
                    bool complete = true;
                    for (const auto& f : old->files) complete = complete && fs::exists(dir / f);
                    if (complete) {
                        report.outcome = JobOutcome::Skipped;
                        ++summary.skipped;
                        if (onJob) onJob(report);
                        continue;
                    }
                }
            }
            clearJobFolder(dir);
            if (!r.resolved) throw InputError(r.error);

            const SnapshotRequest request = resolveJob(job, scenes);
            SnapshotPipeline& pipeline = scenes.pipeline(request.scene);
            const std::string prefix = jobOutputPrefix(options.outDir, job.id);
            const auto outputs = snapshotOutputPaths(prefix, options.layers);
            std::vector<std::string> inputs = options.inputs;
            inputs.push_back(request.scene.manifest);
            inputs.push_back(request.scene.dem);
            for (const auto& f : request.scene.features) inputs.push_back(f);
            for (const auto& dem : pipeline.scene().dems()) inputs.push_back(dem->path());
            for (const auto& fr : pipeline.scene().featureReports()) inputs.push_back(fr.path);
            refuseOutputsThatAreInputs(outputs, inputs);

            const Snapshot snap = pipeline.run(request);
            const auto writeStart = std::chrono::steady_clock::now();
            const auto files = writeSnapshot(snap, prefix, options.layers);
            rec.writeMs = msSince(writeStart);
            for (const auto& f : files) rec.files.push_back(fs::path(f).filename().string());
            rec.pipelineMs = snap.totalMs;
            const double pixels = static_cast<double>(snap.geometry->grid()) * snap.geometry->grid();
            rec.shadowFraction = snap.shadows ? snap.shadows->shadowedPixels / pixels : 0.0;
            rec.fallbackFraction = snap.planView ? snap.planView->fallbackFraction : 0.0;
            rec.ok = true;
        } catch (const std::exception& e) {
            rec.ok = false;
            // Every error names the job's line (or generated job), then the field.
            rec.error = e.what();
            if (rec.error.rfind(job.origin, 0) != 0) rec.error = job.origin + ": " + rec.error;
        }
        rec.finishedUnix = nowUnix();
        rec.startedUtc = isoUtc(rec.startedUnix);
        rec.finishedUtc = isoUtc(rec.finishedUnix);
        rec.wallMs = msSince(jobStart);
        try {
            writeDoneRecord(rec, recordPath.string());
        } catch (const std::exception& e) {
            // The job's outputs may be fine, but without its record a rerun redoes it.
            if (rec.ok) rec.error = e.what();
            rec.ok = false;
        }
        report.outcome = rec.ok ? JobOutcome::Done : JobOutcome::Failed;
        report.error = rec.error;
        report.wallMs = rec.wallMs;
        ++(rec.ok ? summary.done : summary.failed);
        if (onJob) onJob(report);
    }
    summary.sceneLoads = scenes.loads();
    summary.seconds = msSince(t0) / 1000.0;
    return summary;
}

} // namespace sarsnap::core
