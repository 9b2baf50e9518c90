#pragma once
// `sarsnap-cli batch-report DIR`: every job folder's done-record in one CSV table and a summary,
// so a run of 100,000 jobs is checked without opening folders.
#include "batch/DoneRecord.h"

#include <optional>
#include <string>
#include <vector>

namespace sarsnap::core {

struct ReportRow {
    std::string id;                   ///< the folder name
    std::optional<DoneRecord> record; ///< nullopt: no done-record (not run yet, or interrupted)
};

struct ReportSummary {
    std::size_t jobs = 0, ok = 0, failed = 0, unfinished = 0;
    double spanSeconds = 0;                                    ///< first start to last finish over all records (all shards)
    double jobsPerSecond = 0;                                  ///< ok / spanSeconds: the cluster's rate
    double meanWallMs = 0;                                     ///< per ok job, in its process
    std::vector<std::pair<std::string, std::string>> failures; ///< id, error
};

/// The job folders of DIR (sub-folders, by name), each with its record. InputError naming DIR
/// when it is not a folder.
std::vector<ReportRow> collectDoneRecords(const std::string& dir);

/// Header: id,index,ok,request_hash,started_utc,finished_utc,wall_ms,pipeline_ms,write_ms,
/// shadow_fraction,fallback_fraction,shard,host,error (RFC 4180 quoting; empty cells for
/// unfinished jobs, whose error says so).
std::string reportCsv(const std::vector<ReportRow>& rows);

ReportSummary summarizeReport(const std::vector<ReportRow>& rows);

} // namespace sarsnap::core
