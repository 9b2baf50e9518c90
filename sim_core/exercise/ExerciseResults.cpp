#include "exercise/ExerciseResults.h"

#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "base/JsonUtil.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace sarsnap::core {

namespace {

std::string readAll(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string csvField(const std::string& v)
{
    if (v.find_first_of(",\"\n") == std::string::npos) return v;
    std::string s = "\"";
    for (char c : v) s += c == '"' ? std::string("\"\"") : std::string(1, c);
    return s + "\"";
}

std::string numText(double v, int digits = 10)
{
    std::ostringstream s;
    s.precision(digits);
    s << v;
    return s.str();
}

std::string csvLine(const TrialResult& r)
{
    std::ostringstream s;
    s << csvField(r.trainee) << ',' << csvField(r.exercise) << ',' << csvField(r.trial) << ',' << csvField(r.target) << ','
      << numText(r.truth.latDeg, 12) << ',' << numText(r.truth.lonDeg, 12) << ',' << numText(r.answer.latDeg, 12) << ','
      << numText(r.answer.lonDeg, 12) << ',' << numText(r.errorM) << ',' << numText(r.errorPx) << ',' << numText(r.timeS) << ','
      << numText(r.gainSlope) << ',' << numText(r.gainIntercept) << ',' << numText(r.zoom) << ',' << r.paramsHash << ',' << r.utc;
    return s.str();
}

Json toJson(const TrialResult& r)
{
    return {{"trainee", r.trainee},
            {"exercise", r.exercise},
            {"trial", r.trial},
            {"target", r.target},
            {"truthLat", r.truth.latDeg},
            {"truthLon", r.truth.lonDeg},
            {"answerLat", r.answer.latDeg},
            {"answerLon", r.answer.lonDeg},
            {"errorM", r.errorM},
            {"errorPx", r.errorPx},
            {"timeS", r.timeS},
            {"gainSlope", r.gainSlope},
            {"gainIntercept", r.gainIntercept},
            {"zoom", r.zoom},
            {"paramsHash", r.paramsHash},
            {"utc", r.utc}};
}

std::vector<std::string> splitCsv(const std::string& line)
{
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                out.back() += '"';
                ++i;
            } else if (c == '"') quoted = false;
            else out.back() += c;
        } else if (c == '"') quoted = true;
        else if (c == ',') out.emplace_back();
        else out.back() += c;
    }
    return out;
}

void rewriteWithLine(const std::string& path, const std::string& header, const std::string& line)
{
    std::string text = readAll(path);
    if (text.empty() && !header.empty()) text = header + "\n";
    if (!text.empty() && text.back() != '\n') text += '\n'; // a torn last line stays its own line
    text += line + "\n";
    AtomicFiles files;
    const std::string temp = files.add(path);
    {
        std::ofstream out(temp, std::ios::binary);
        out << text;
        out.flush();
        out.close();
        if (!out) throw InputError(describe(path, "", "cannot write the results file"));
    }
    files.commit();
}

std::vector<ResultSummary> summarize(const std::vector<TrialResult>& results, bool byTrainee)
{
    std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> groups;
    for (const auto& r : results) {
        auto& g = groups[byTrainee ? r.trainee : r.exercise + " / " + r.trial];
        g.first.push_back(r.errorM);
        g.second.push_back(r.timeS);
    }
    std::vector<ResultSummary> out;
    for (const auto& [key, g] : groups)
        out.push_back({key, static_cast<int>(g.first.size()), percentile(g.first, 50), percentile(g.first, 90), percentile(g.second, 50),
                       percentile(g.second, 90)});
    return out;
}

} // namespace

std::string resultsCsvHeader()
{
    return "trainee,exercise,trial,target,truth_lat,truth_lon,answer_lat,answer_lon,error_m,error_px,time_s,gain_slope,"
           "gain_intercept,zoom,params_hash,utc";
}

void appendResult(const TrialResult& r, const std::string& csvPath, const std::string& jsonlPath)
{
    if (!csvPath.empty()) rewriteWithLine(csvPath, resultsCsvHeader(), csvLine(r));
    if (!jsonlPath.empty()) rewriteWithLine(jsonlPath, "", toJson(r).dump());
}

std::vector<TrialResult> readResults(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(describe(path, "", "file not found"));
    const bool csv = std::filesystem::path(path).extension() == ".csv";
    std::vector<TrialResult> out;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (line.empty() || (csv && n == 1)) continue;
        const std::string at = "line " + std::to_string(n);
        TrialResult r;
        if (csv) {
            const auto f = splitCsv(line);
            if (f.size() != 16) throw InputError(describe(path, at, "expected 16 comma-separated fields, got " + std::to_string(f.size())));
            auto number = [&](int i) {
                try {
                    std::size_t used = 0;
                    const double v = std::stod(f[i], &used);
                    if (used != f[i].size()) throw std::invalid_argument("trailing");
                    return v;
                } catch (const std::exception&) {
                    throw InputError(describe(path, at, "field " + std::to_string(i + 1) + " '" + f[i] + "' is not a number"));
                }
            };
            r = {f[0],
                 f[1],
                 f[2],
                 f[3],
                 {number(4), number(5)},
                 {number(6), number(7)},
                 number(8),
                 number(9),
                 number(10),
                 number(11),
                 number(12),
                 number(13),
                 f[14],
                 f[15]};
        } else {
            Json j;
            try {
                j = Json::parse(line);
            } catch (const std::exception&) {
                throw InputError(describe(path, at, "not a JSON object"));
            }
            const JsonField o(j, path, at);
            r.trainee = o["trainee"].str();
            r.exercise = o["exercise"].str();
            r.trial = o["trial"].str();
            r.target = o["target"].str();
            r.truth = {o["truthLat"].num(), o["truthLon"].num()};
            r.answer = {o["answerLat"].num(), o["answerLon"].num()};
            r.errorM = o["errorM"].num();
            r.errorPx = o["errorPx"].num();
            r.timeS = o["timeS"].num();
            r.gainSlope = o.numOr("gainSlope", 1);
            r.gainIntercept = o.numOr("gainIntercept", 0);
            r.zoom = o.numOr("zoom", 1);
            r.paramsHash = o.strOr("paramsHash", "");
            r.utc = o.strOr("utc", "");
        }
        out.push_back(r);
    }
    return out;
}

double percentile(std::vector<double> v, double pct)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const double pos = pct / 100.0 * (v.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(pos));
    if (i + 1 >= v.size()) return v.back();
    return v[i] + (pos - i) * (v[i + 1] - v[i]);
}

std::vector<ResultSummary> summarizeByTrainee(const std::vector<TrialResult>& results) { return summarize(results, true); }
std::vector<ResultSummary> summarizeByTrial(const std::vector<TrialResult>& results) { return summarize(results, false); }

std::string utcNow()
{
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

} // namespace sarsnap::core
