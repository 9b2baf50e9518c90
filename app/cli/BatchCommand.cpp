// sarsnap-cli batch JOBS --out DIR ...: one shard of a job list in one process (sim_core/batch);
// sarsnap-cli batch-report DIR: the done-records as one CSV table and a summary.
#include "Commands.h"

#include "CliArgs.h"
#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "batch/BatchJob.h"
#include "batch/BatchReport.h"
#include "batch/BatchRunner.h"
#include "batch/Shard.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace sarsnap::cli {

using namespace core;

namespace {

const char* kBatchHelp = "usage: sarsnap-cli batch JOBS --out DIR [--shard K/N] [--threads T] [--layers] [--list] [--quiet]\n"
                         "JOBS is a JSON-lines file (one request per line, the snapshot request schema plus \"id\") or a\n"
                         "generator spec (one JSON object with \"generate\": see README \"Batch runs\"). Runs shard K of N\n"
                         "(every N-th job from job K, K from 0); without --shard it is read from SLURM_ARRAY_TASK_ID and\n"
                         "SLURM_ARRAY_TASK_COUNT, or JOB_COMPLETION_INDEX and SARSNAP_SHARD_COUNT, else 0/1 (all jobs).\n"
                         "Each job writes DIR/<id>/snapshot.png/.tif/.json (and layers) all or nothing, then\n"
                         "DIR/<id>/done.json; a rerun skips jobs done with the same request and redoes the rest.\n"
                         "--list prints the shard's jobs in job-list order and runs nothing.\n"
                         "Exit status: 0 every job of the shard done, 4 some failed (each recorded), 1 bad options or job file.\n";

const char* kReportHelp = "usage: sarsnap-cli batch-report DIR [--csv FILE]\n"
                          "Every job folder of DIR (a batch --out) with its done-record as CSV (to stdout, or FILE written\n"
                          "atomically): id,index,ok,request_hash,started_utc,finished_utc,wall_ms,pipeline_ms,write_ms,\n"
                          "shadow_fraction,fallback_fraction,shard,host,error; then a summary (jobs, ok, failed,\n"
                          "unfinished, jobs/s) to stderr (stdout with --csv). Exit status 4 when any job failed or is unfinished.\n";

} // namespace

int batchCommand(const std::vector<std::string>& argv)
{
    const CliArgs args(argv, {"out", "shard", "threads"}, {"help", "layers", "list", "quiet"});
    if (args.flag("help")) {
        std::cout << kBatchHelp;
        return 0;
    }
    if (args.positional().size() != 1) throw InputError("give one job file: sarsnap-cli batch JOBS --out DIR (see --help)");
    const std::string jobsPath = args.positional()[0];
    Shard shard;
    if (auto s = args.value("shard")) shard = parseShard(*s);
    else if (auto e = shardFromEnvironment([](const char* n) { return std::getenv(n); })) shard = *e;
    if (auto t = args.value("threads")) {
        const double n = CliArgs::number("threads", *t);
        if (n < 1 || n > 256 || n != std::floor(n)) throw InputError("option --threads: must be 1..256, got " + *t);
        cv::setNumThreads(static_cast<int>(n));
    }
    const auto jobs = readJobsFile(jobsPath);
    if (args.flag("list")) {
        for (const auto& j : jobs)
            if (shard.contains(j.index)) std::cout << describeJob(j) << "\n";
        return 0;
    }
    const auto out = args.value("out");
    if (!out) throw InputError("--out DIR is required");
    std::error_code ec;
    std::filesystem::create_directories(*out, ec); // every task of an array may race to make it
    if (!std::filesystem::is_directory(*out))
        throw InputError("--out " + *out + ": cannot create the folder" + (ec ? ": " + ec.message() : ""));

    BatchOptions opt;
    opt.outDir = *out;
    opt.shard = shard;
    opt.layers = args.flag("layers");
    opt.inputs = {jobsPath};
    const bool quiet = args.flag("quiet");
    const auto summary = runBatch(jobs, opt, [&](const JobReport& r) {
        if (r.outcome == JobOutcome::Failed) {
            std::fprintf(stderr, "%s FAILED: %s\n", r.job->id.c_str(), r.error.c_str());
        } else if (!quiet) {
            if (r.outcome == JobOutcome::Skipped) std::printf("%s skipped (done)\n", r.job->id.c_str());
            else std::printf("%s done %.1f ms\n", r.job->id.c_str(), r.wallMs);
            std::fflush(stdout);
        }
    });
    const std::size_t ran = summary.done + summary.failed;
    std::printf("batch %s of %zu jobs: %zu in shard, %zu done, %zu skipped (done before), %zu failed; %zu scene load%s; "
                "%.2f s, %.2f jobs/s\n",
                shard.text().c_str(), jobs.size(), summary.inShard, summary.done, summary.skipped, summary.failed, summary.sceneLoads,
                summary.sceneLoads == 1 ? "" : "s", summary.seconds,
                summary.seconds > 0 ? static_cast<double>(ran) / summary.seconds : 0.0);
    return summary.failed > 0 ? 4 : 0;
}

int batchReportCommand(const std::vector<std::string>& argv)
{
    const CliArgs args(argv, {"csv"}, {"help"});
    if (args.flag("help")) {
        std::cout << kReportHelp;
        return 0;
    }
    if (args.positional().size() != 1) throw InputError("give the batch's output folder: sarsnap-cli batch-report DIR");
    const auto rows = collectDoneRecords(args.positional()[0]);
    const std::string csv = reportCsv(rows);
    FILE* summaryOut = stderr;
    if (auto f = args.value("csv")) {
        AtomicFiles file;
        {
            std::ofstream o(file.add(*f), std::ios::binary);
            o << csv;
            o.flush();
            if (!o) throw InputError(describe(*f, "", "cannot write the report (does the folder exist? is the disk full?)"));
        }
        file.commit();
        summaryOut = stdout;
    } else {
        std::cout << csv << std::flush;
    }
    const auto s = summarizeReport(rows);
    std::fprintf(summaryOut,
                 "batch-report: %zu jobs: %zu ok, %zu failed, %zu unfinished; %.2f s from first start to last finish, "
                 "%.2f jobs/s overall, %.1f ms per job in its process\n",
                 s.jobs, s.ok, s.failed, s.unfinished, s.spanSeconds, s.jobsPerSecond, s.meanWallMs);
    for (const auto& [id, err] : s.failures) std::fprintf(summaryOut, "  failed %s: %s\n", id.c_str(), err.c_str());
    return s.failed > 0 || s.unfinished > 0 ? 4 : 0;
}

} // namespace sarsnap::cli
