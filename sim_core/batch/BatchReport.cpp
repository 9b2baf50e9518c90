#include "batch/BatchReport.h"

#include "base/Error.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>

namespace sarsnap::core {

namespace fs = std::filesystem;

namespace {

std::string csvCell(const std::string& s)
{
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string num(double v, const char* fmt)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

} // namespace

std::vector<ReportRow> collectDoneRecords(const std::string& dir)
{
    if (!fs::is_directory(dir)) throw InputError(describe(dir, "", "not a folder (give the --out folder of a batch run)"));
    std::vector<ReportRow> rows;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (!e.is_directory()) continue;
        const std::string name = e.path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        rows.push_back({name, readDoneRecord((e.path() / kDoneRecordName).string())});
    }
    std::sort(rows.begin(), rows.end(), [](const ReportRow& a, const ReportRow& b) { return a.id < b.id; });
    return rows;
}

std::string reportCsv(const std::vector<ReportRow>& rows)
{
    std::string out = "id,index,ok,request_hash,started_utc,finished_utc,wall_ms,pipeline_ms,write_ms,"
                      "shadow_fraction,fallback_fraction,shard,host,error\n";
    for (const auto& row : rows) {
        out += csvCell(row.id);
        if (!row.record) {
            out += ",,,,,,,,,,,,,no done-record: not run yet, or interrupted\n";
            continue;
        }
        const DoneRecord& r = *row.record;
        out += "," + std::to_string(r.index) + "," + (r.ok ? "1" : "0") + "," + r.requestHash + "," + r.startedUtc + "," + r.finishedUtc +
               "," + num(r.wallMs, "%.2f") + "," + num(r.pipelineMs, "%.2f") + "," + num(r.writeMs, "%.2f") + "," +
               (r.ok ? num(r.shadowFraction, "%.6f") : "") + "," + (r.ok ? num(r.fallbackFraction, "%.6f") : "") + "," + csvCell(r.shard) +
               "," + csvCell(r.host) + "," + csvCell(r.error) + "\n";
    }
    return out;
}

ReportSummary summarizeReport(const std::vector<ReportRow>& rows)
{
    ReportSummary s;
    s.jobs = rows.size();
    double first = std::numeric_limits<double>::infinity(), last = -first, wall = 0;
    for (const auto& row : rows) {
        if (!row.record) {
            ++s.unfinished;
            continue;
        }
        const DoneRecord& r = *row.record;
        first = std::min(first, r.startedUnix);
        last = std::max(last, r.finishedUnix);
        if (r.ok) {
            ++s.ok;
            wall += r.wallMs;
        } else {
            ++s.failed;
            s.failures.emplace_back(row.id, r.error);
        }
    }
    if (last > first) s.spanSeconds = last - first;
    if (s.spanSeconds > 0) s.jobsPerSecond = static_cast<double>(s.ok) / s.spanSeconds;
    if (s.ok > 0) s.meanWallMs = wall / static_cast<double>(s.ok);
    return s;
}

} // namespace sarsnap::core
