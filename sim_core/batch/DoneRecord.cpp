#include "batch/DoneRecord.h"

#include "base/AtomicFiles.h"
#include "base/Error.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

namespace sarsnap::core {

std::string requestHash(const nlohmann::json& canonical)
{
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char c : canonical.dump()) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::string isoUtc(double unixSeconds)
{
    const auto whole = static_cast<std::time_t>(std::floor(unixSeconds));
    int ms = static_cast<int>(std::floor((unixSeconds - static_cast<double>(whole)) * 1000.0));
    if (ms > 999) ms = 999;
    std::tm tm{};
    gmtime_r(&whole, &tm);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour,
                  tm.tm_min, tm.tm_sec, ms);
    return buf;
}

nlohmann::json doneRecordToJson(const DoneRecord& r)
{
    return {{"id", r.id},
            {"index", r.index},
            {"ok", r.ok},
            {"error", r.error},
            {"requestHash", r.requestHash},
            {"startedUnix", r.startedUnix},
            {"finishedUnix", r.finishedUnix},
            {"startedUtc", r.startedUtc},
            {"finishedUtc", r.finishedUtc},
            {"wallMs", r.wallMs},
            {"pipelineMs", r.pipelineMs},
            {"writeMs", r.writeMs},
            {"shadowFraction", r.shadowFraction},
            {"fallbackFraction", r.fallbackFraction},
            {"files", r.files},
            {"shard", r.shard},
            {"host", r.host},
            {"pid", r.pid}};
}

void writeDoneRecord(const DoneRecord& r, const std::string& path)
{
    AtomicFiles file;
    {
        std::ofstream out(file.add(path));
        out << doneRecordToJson(r).dump(2) << "\n";
        out.flush();
        if (!out) throw InputError(describe(path, "", "cannot write the done-record (is the disk full?)"));
    }
    file.commit();
}

std::optional<DoneRecord> readDoneRecord(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream ss;
    ss << in.rdbuf();
    const auto j = nlohmann::json::parse(ss.str(), nullptr, false);
    if (j.is_discarded() || !j.is_object()) return std::nullopt;
    try {
        DoneRecord r;
        r.id = j.at("id").get<std::string>();
        r.index = j.at("index").get<std::size_t>();
        r.ok = j.at("ok").get<bool>();
        r.error = j.at("error").get<std::string>();
        r.requestHash = j.at("requestHash").get<std::string>();
        r.startedUnix = j.at("startedUnix").get<double>();
        r.finishedUnix = j.at("finishedUnix").get<double>();
        r.startedUtc = j.at("startedUtc").get<std::string>();
        r.finishedUtc = j.at("finishedUtc").get<std::string>();
        r.wallMs = j.at("wallMs").get<double>();
        r.pipelineMs = j.at("pipelineMs").get<double>();
        r.writeMs = j.at("writeMs").get<double>();
        r.shadowFraction = j.at("shadowFraction").get<double>();
        r.fallbackFraction = j.at("fallbackFraction").get<double>();
        r.files = j.at("files").get<std::vector<std::string>>();
        r.shard = j.value("shard", "");
        r.host = j.value("host", "");
        r.pid = j.value("pid", 0L);
        return r;
    } catch (const nlohmann::json::exception&) {
        return std::nullopt;
    }
}

} // namespace sarsnap::core
