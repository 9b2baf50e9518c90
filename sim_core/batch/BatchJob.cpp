#include "batch/BatchJob.h"

#include "base/Error.h"
#include "batch/JobGenerator.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace sarsnap::core {

std::string idProblem(const std::string& id)
{
    if (id.empty()) return "must not be empty";
    if (id.size() > 128) return "must be at most 128 characters";
    if (id[0] == '.') return "must not start with '.'";
    for (char c : id)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
            return std::string("may hold only letters, digits, '.', '_' and '-' (it names a folder), got '") + c + "'";
    return {};
}

std::vector<BatchJob> parseJobLines(const std::string& text, const std::string& file, const std::string& baseDir)
{
    std::vector<BatchJob> jobs;
    std::map<std::string, std::string> seen; // id -> origin of its first line
    std::istringstream in(text);
    std::string line;
    for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        BatchJob job;
        job.index = jobs.size();
        job.origin = file + ":" + std::to_string(lineNo);
        job.baseDir = baseDir;
        job.id = "line-" + std::to_string(lineNo); // until the line names a valid one
        try {
            Json j = parseJsonText(line, job.origin);
            const JsonField root(j, job.origin);
            if (!root.isObject()) root.fail("a job line must be a JSON object (a request with an \"id\")");
            const std::string id = root["id"].str();
            if (const auto why = idProblem(id); !why.empty()) root["id"].fail(why);
            if (const auto first = seen.find(id); first != seen.end())
                root["id"].fail("'" + id + "' is already the id of the job at " + first->second);
            job.id = id;
            seen[id] = job.origin;
            j.erase("id");
            job.request = std::move(j);
        } catch (const InputError& e) {
            job.error = e.what();
            job.request = nullptr;
            // The fallback id could collide with a real one: make it unique.
            while (seen.count(job.id)) job.id += "_";
            seen[job.id] = job.origin;
        }
        jobs.push_back(std::move(job));
    }
    return jobs;
}

std::vector<BatchJob> readJobsFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(describe(path, "", "cannot open the job file"));
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    const std::string baseDir = std::filesystem::path(path).parent_path().string();
    // One JSON document with "generate" is a generator spec; anything else is read as lines
    // (a one-line job file parses as one document too, but has no "generate").
    const Json whole = Json::parse(text, nullptr, false);
    if (!whole.is_discarded() && whole.is_object() && whole.contains("generate")) return generateJobs(whole, path, baseDir);
    return parseJobLines(text, path, baseDir);
}

std::string describeJob(const BatchJob& job)
{
    char buf[512];
    if (job.generated) {
        const GeneratedParams& g = *job.generated;
        std::snprintf(
            buf, sizeof buf,
            "%zu %s lat=%.6f lon=%.6f scale=%.3f range=%.3f bearing=%.3f alt=%.1f heading=%.3f mode=%s fidelity=%s sensor=%s seed=%llu",
            job.index, job.id.c_str(), g.latDeg, g.lonDeg, g.scaleNmi, g.rangeNmi, g.bearingDeg, g.altFt, g.headingDeg, g.mode.c_str(),
            g.fidelity.c_str(), g.sensor.c_str(), static_cast<unsigned long long>(g.seed));
        return buf;
    }
    std::snprintf(buf, sizeof buf, "%zu %s ", job.index, job.id.c_str());
    return std::string(buf) + (job.error.empty() ? job.request.dump() : "ERROR " + job.error);
}

} // namespace sarsnap::core
