#include "study/Sweep.h"

#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "base/JsonUtil.h"
#include "sar/RadarModes.h"
#include "sar/RequestValidation.h"
#include "sar/SnapshotPipeline.h"
#include "study/EffectPreset.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>

namespace sarsnap::core {

namespace {

constexpr std::size_t kMaxRuns = 1000;

const std::vector<std::string> kParamGroups = {"planView", "shadow", "incidence", "brightening", "farShore", "blur", "noise", "gain"};

std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}

std::vector<std::string> splitPath(const std::string& path)
{
    std::vector<std::string> parts;
    std::string cur;
    for (char c : path) {
        if (c == '.') {
            parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    parts.push_back(cur);
    return parts;
}

/// {"a": {"b": value}} for "a.b".
Json overlayFor(const std::string& path, const Json& value)
{
    const std::vector<std::string> parts = splitPath(path);
    Json j = value;
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) j = Json{{*it, j}};
    return j;
}

/// The base request's value at `path`, as text (strings bare), or "" when absent.
std::string valueText(const Json& request, const std::string& path)
{
    const Json* v = &request;
    for (const std::string& p : splitPath(path)) {
        if (!v->is_object() || !v->contains(p)) return {};
        v = &(*v)[p];
    }
    return v->is_string() ? v->get<std::string>() : v->dump();
}

std::string comboLabel(const std::vector<SweepAxis>& axes, const std::vector<std::size_t>& idx)
{
    std::string s = "--vary ";
    for (std::size_t a = 0; a < axes.size(); ++a) s += (a ? ", " : "") + axes[a].field + "=" + axes[a].texts[idx[a]];
    return s;
}

/// The sweep's share of the progress bar for one run.
class RunProgress : public Progress {
public:
    RunProgress(const Progress* parent, double from, double span) : parent_(parent), from_(from), span_(span) {}
    void update(double percent) const override
    {
        if (parent_) parent_->update(from_ + span_ * percent / 100.0);
    }
    bool isCancelRequested() const override { return parent_ && parent_->isCancelRequested(); }
    void stage(const char* name) const override
    {
        if (parent_) parent_->stage(name);
    }

private:
    const Progress* parent_;
    double from_, span_;
};

void writePng(const cv::Mat& image, const std::string& path, AtomicFiles& files)
{
    bool ok = false;
    try {
        ok = cv::imwrite(files.add(path), image);
    } catch (const cv::Exception&) {
        ok = false;
    }
    if (!ok) throw InputError(describe(path, "", "cannot write the PNG (is the disk full?)"));
}

std::string csvField(const std::string& s)
{
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string fmt(const char* f, double v)
{
    if (std::isnan(v)) return "nan";
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

SweepRun makeRun(const std::string& name, std::vector<std::string> values, const Snapshot& s)
{
    SweepRun r;
    r.name = name;
    r.values = std::move(values);
    r.request = s.request;
    r.image = s.displayed();
    r.timings = s.timings;
    r.totalMs = s.totalMs;
    r.stats = snapshotStats(s);
    r.paramsHash = snapshotParamsHash(s);
    return r;
}

} // namespace

std::string sweepFieldPath(const std::string& field)
{
    const std::string first = splitPath(field).front();
    if (std::find(kParamGroups.begin(), kParamGroups.end(), first) != kParamGroups.end()) return "params." + field;
    return field;
}

int sweepStageRank(const std::string& path)
{
    const std::vector<std::string> p = splitPath(path);
    if (p[0] == "params" && p.size() > 1) {
        const std::string& g = p[1];
        if (g == "planView") return 1;
        if (g == "shadow") return 2;
        if (g == "incidence" || g == "brightening" || g == "farShore") return 3;
        if (g == "blur") return 4;
        if (g == "noise") return 5;
        if (g == "gain") return 6;
    }
    if (p[0] == "mode" || p[0] == "seed") return 5;
    if (p[0] == "fidelity") return 1;
    return 0; // patch, ownship, limits, correlation: everything re-runs
}

SweepAxis parseSweepAxis(const std::string& spec)
{
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--vary " + spec + ": needs FIELD=V1,V2,... (e.g. farShore.pixels=1,3,5)");
    SweepAxis a;
    a.field = trim(spec.substr(0, eq));
    a.path = sweepFieldPath(a.field);
    const std::string first = splitPath(a.path).front();
    if (first == "scene") throw InputError("--vary " + a.field + ": the scene cannot be swept (a sweep runs on one scene)");
    if (first == "sensors" || first == "environment")
        throw InputError("--vary " + a.field + ": a sweep varies the SAR snapshot's request fields, not the other sensors'");
    std::vector<std::string> texts;
    std::string cur;
    int depth = 0;
    for (char c : spec.substr(eq + 1)) {
        if (c == '[') ++depth;
        if (c == ']') --depth;
        if (c == ',' && depth == 0) {
            texts.push_back(trim(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    texts.push_back(trim(cur));
    if (depth != 0) throw InputError("--vary " + spec + ": unbalanced [ ]");
    for (const std::string& t : texts) {
        if (t.empty()) throw InputError("--vary " + spec + ": an empty value (values are separated by single commas)");
        Json v;
        try {
            v = Json::parse(t);
        } catch (const Json::exception&) {
            v = t; // a bare word: a mode name, a fidelity, a sweep kind
        }
        a.values.push_back(v);
        a.texts.push_back(t);
    }
    if (a.values.size() > kMaxRuns)
        throw InputError("--vary " + a.field + ": " + std::to_string(a.values.size()) + " values; at most 1000");
    return a;
}

std::vector<SweepCombination> sweepCombinations(const SnapshotRequest& base, const std::vector<SweepAxis>& axes,
                                                const RadarModeTable* modes)
{
    if (axes.empty()) throw InputError("a sweep needs at least one --vary FIELD=V1,V2,...");
    std::size_t count = 1;
    for (std::size_t a = 0; a < axes.size(); ++a) {
        if (axes[a].values.empty()) throw InputError("--vary " + axes[a].field + ": no values");
        for (std::size_t b = 0; b < a; ++b)
            if (axes[b].path == axes[a].path) throw InputError("--vary " + axes[a].field + ": the field is varied twice");
        count *= axes[a].values.size();
        if (count > kMaxRuns)
            throw InputError("the sweep has more than " + std::to_string(kMaxRuns) + " combinations (the product of the value counts)");
    }
    // Each value on its own first, so a bad one is named alone.
    for (const SweepAxis& a : axes)
        for (std::size_t i = 0; i < a.values.size(); ++i) {
            const std::string label = "--vary " + a.field + "=" + a.texts[i];
            const SnapshotRequest r = requestFromJson(overlayFor(a.path, a.values[i]), label, base);
            for (const std::string& p : requestProblems(r, modes))
                if (p.rfind("request: ", 0) == 0) throw InputError(label + ": " + p.substr(9));
                else throw InputError(label + ": " + p);
        }
    // Run order: the axis of the earliest stage outermost, so later stages vary fastest.
    std::vector<std::size_t> order(axes.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return sweepStageRank(axes[x].path) < sweepStageRank(axes[y].path); });
    std::vector<SweepCombination> out;
    std::vector<std::size_t> idx(axes.size(), 0);
    for (std::size_t n = 0; n < count; ++n) {
        Json overlay = Json::object();
        for (std::size_t a = 0; a < axes.size(); ++a) overlay.merge_patch(overlayFor(axes[a].path, axes[a].values[idx[a]]));
        const std::string label = comboLabel(axes, idx);
        SweepCombination c;
        c.valueIndex = idx;
        c.request = requestFromJson(overlay, label, base);
        // Combinations can fail where each value alone does not (narrowBelowDeg > noneAboveDeg).
        const std::vector<std::string> problems = requestProblems(c.request, modes);
        if (!problems.empty()) {
            std::string all;
            for (const std::string& p : problems)
                all += (all.empty() ? "" : "\n") + label + ": " + (p.rfind("request: ", 0) == 0 ? p.substr(9) : p);
            throw InputError(all);
        }
        out.push_back(std::move(c));
        // Odometer over `order`, its last axis fastest.
        for (std::size_t k = order.size(); k-- > 0;) {
            const std::size_t a = order[k];
            if (++idx[a] < axes[a].values.size()) break;
            idx[a] = 0;
        }
    }
    return out;
}

const std::vector<std::string>& sweepStageNames()
{
    static const std::vector<std::string> names = {"geometry", "terrainMesh", "planView", "shadows", "incidence", "blur", "noise"};
    return names;
}

std::vector<std::string> sweepOutputPaths(const std::string& dir, std::size_t runs)
{
    const std::filesystem::path d(dir);
    std::vector<std::string> p = {(d / "base.png").string(), (d / "contact_sheet.png").string(), (d / "sweep.csv").string(),
                                  (d / "sweep_request.json").string()};
    for (std::size_t i = 1; i <= runs; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "run_%03zu.png", i);
        p.push_back((d / name).string());
    }
    return p;
}

cv::Mat contactSheet(const SweepRun& base, const std::vector<SweepRun>& runs, const std::vector<SweepAxis>& axes, int thumbnailPx)
{
    std::vector<const SweepRun*> all = {&base};
    for (const SweepRun& r : runs) all.push_back(&r);
    int thumb = std::max(32, thumbnailPx);
    for (const SweepRun* r : all) thumb = std::min(thumb, std::max(r->image.cols, r->image.rows)); // never enlarge
    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(all.size()))));
    const int rows = static_cast<int>((all.size() + cols - 1) / cols);
    const int margin = 6, lineH = 15;
    const int labelH = lineH * static_cast<int>(1 + axes.size()) + 4;
    const int cellW = thumb + margin, cellH = thumb + labelH + margin;
    cv::Mat sheet(rows * cellH + margin, cols * cellW + margin, CV_8UC3, cv::Scalar(255, 255, 255));
    const int font = cv::FONT_HERSHEY_SIMPLEX;
    for (std::size_t i = 0; i < all.size(); ++i) {
        const SweepRun& r = *all[i];
        const int x = margin + static_cast<int>(i % cols) * cellW, y = margin + static_cast<int>(i / cols) * cellH;
        cv::Mat small;
        const double f = static_cast<double>(thumb) / std::max(r.image.cols, r.image.rows);
        if (r.image.empty()) continue;
        cv::resize(r.image, small, cv::Size(), f, f, f < 1 ? cv::INTER_AREA : cv::INTER_NEAREST);
        cv::Mat bgr;
        cv::cvtColor(small, bgr, cv::COLOR_GRAY2BGR);
        bgr.copyTo(sheet(cv::Rect(x, y, bgr.cols, bgr.rows)));
        std::vector<std::string> lines = {r.name};
        for (std::size_t a = 0; a < axes.size() && a < r.values.size(); ++a) {
            std::string text = axes[a].field + "=" + r.values[a];
            if (text.size() > 44) text = text.substr(0, 41) + "..."; // a long list (a TLU): its start
            lines.push_back(text);
        }
        for (std::size_t l = 0; l < lines.size(); ++l) {
            // Shrunk to the thumbnail's width when long.
            double scale = 0.42;
            int base_ = 0;
            cv::Size sz = cv::getTextSize(lines[l], font, scale, 1, &base_);
            if (sz.width > thumb) scale *= static_cast<double>(thumb) / sz.width;
            const cv::Scalar colour = l == 0 ? cv::Scalar(90, 90, 90) : cv::Scalar(0, 0, 0);
            cv::putText(sheet, lines[l], cv::Point(x, y + thumb + lineH * static_cast<int>(l + 1)), font, scale, colour, 1, cv::LINE_AA);
        }
    }
    return sheet;
}

std::string sweepCsv(const SweepResult& res)
{
    std::ostringstream o;
    o << "run,file";
    for (const SweepAxis& a : res.axes) o << "," << csvField(a.field);
    for (const std::string& s : sweepStageNames()) o << "," << s << "_ms";
    o << ",cached_stages,total_ms,mean,std,shadow_fraction,saturated_fraction,rmse_vs_base,max_abs_vs_base,changed_fraction_vs_base,"
         "params_hash";
    // The histogram in 16 bands of 16 grey levels, as fractions of the pixels (hist_000_015 is
    // grey 0..15), after the hash so that the columns before it keep their places.
    constexpr int kBand = 16;
    auto grey3 = [](int g) { return std::string(g < 10 ? "00" : g < 100 ? "0" : "") + std::to_string(g); };
    for (int b = 0; b < 256; b += kBand) o << ",hist_" << grey3(b) << "_" << grey3(b + kBand - 1);
    o << "\n";
    auto row = [&](const SweepRun& r) {
        o << r.name << "," << r.name << ".png";
        for (std::size_t a = 0; a < res.axes.size(); ++a) o << "," << csvField(a < r.values.size() ? r.values[a] : "");
        std::string cached;
        for (const std::string& s : sweepStageNames()) {
            const auto t = std::find_if(r.timings.begin(), r.timings.end(), [&](const StageTiming& x) { return x.stage == s; });
            o << "," << (t == r.timings.end() ? std::string() : fmt("%.3f", t->ms));
            if (t != r.timings.end() && t->cached) cached += (cached.empty() ? "" : ";") + s;
        }
        o << "," << cached << "," << fmt("%.3f", r.totalMs) << "," << fmt("%.6f", r.stats.mean) << "," << fmt("%.6f", r.stats.stdDev) << ","
          << fmt("%.8f", r.stats.shadowFraction) << "," << fmt("%.8f", r.stats.saturatedFraction) << "," << fmt("%.6f", r.vsBase.rmse)
          << "," << fmt("%.0f", r.vsBase.maxAbs) << "," << fmt("%.8f", r.vsBase.changedFraction) << "," << r.paramsHash;
        for (int b = 0; b < 256; b += kBand) {
            std::uint64_t n = 0;
            for (int g = b; g < b + kBand; ++g) n += r.stats.histogram[static_cast<std::size_t>(g)];
            o << "," << fmt("%.8f", r.stats.pixels > 0 ? static_cast<double>(n) / static_cast<double>(r.stats.pixels) : 0.0);
        }
        o << "\n";
    };
    row(res.base);
    for (const SweepRun& r : res.runs) row(r);
    return o.str();
}

SweepResult runSweep(std::shared_ptr<const Scene> scene, const SnapshotRequest& base, const std::vector<SweepAxis>& axes,
                     const std::string& outDir, const SweepOptions& options, const Progress* progress)
{
    const auto t0 = std::chrono::steady_clock::now();
    const RadarModeTable modes = RadarModeTable::loadDefault();
    validateRequest(base, &modes);
    validateAgainstScene(base.patch, *scene);
    const std::vector<SweepCombination> combos = sweepCombinations(base, axes, &modes);
    for (const SweepCombination& c : combos) {
        try {
            validateAgainstScene(c.request.patch, *scene);
        } catch (const InputError& e) {
            throw InputError(comboLabel(axes, c.valueIndex) + ": " + e.what());
        }
    }
    if (!outDir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(outDir, ec);
        if (ec || !std::filesystem::is_directory(outDir))
            throw InputError(describe(outDir, "", "cannot create the sweep's output folder: " + ec.message()));
    }
    SweepResult res;
    res.axes = axes;
    const double span = 100.0 / static_cast<double>(combos.size() + 1);
    auto pipeline = std::make_unique<SnapshotPipeline>(scene);
    auto write = [&](const SweepRun& r) {
        if (outDir.empty()) return;
        AtomicFiles f; // each image whole or not at all, as soon as its run is done
        const std::string path = (std::filesystem::path(outDir) / (r.name + ".png")).string();
        writePng(r.image, path, f);
        for (const std::string& p : f.commit()) res.files.push_back(p);
    };

    {
        const RunProgress rp(progress, 0, span);
        const Snapshot s = pipeline->run(base, &rp);
        const Json bj = requestToJson(base);
        std::vector<std::string> values;
        for (const SweepAxis& a : axes) values.push_back(valueText(bj, a.path));
        res.base = makeRun("base", values, s);
        write(res.base);
    }
    for (std::size_t i = 0; i < combos.size(); ++i) {
        checkCancel(progress);
        if (!options.reuseStages) pipeline = std::make_unique<SnapshotPipeline>(scene);
        const RunProgress rp(progress, span * static_cast<double>(i + 1), span);
        const Snapshot s = pipeline->run(combos[i].request, &rp);
        std::vector<std::string> values;
        for (std::size_t a = 0; a < axes.size(); ++a) values.push_back(axes[a].texts[combos[i].valueIndex[a]]);
        char name[32];
        std::snprintf(name, sizeof name, "run_%03zu", i + 1);
        SweepRun r = makeRun(name, values, s);
        if (r.image.size() == res.base.image.size()) {
            r.vsBase = imageDifference(res.base.image, r.image, options.changedTolerance);
        } else { // a grid sweep: no pixel-wise difference from the base
            const double nan = std::numeric_limits<double>::quiet_NaN();
            r.vsBase = {static_cast<long long>(r.image.total()), nan, nan, nan};
        }
        write(r);
        res.runs.push_back(std::move(r));
    }
    res.base.vsBase = imageDifference(res.base.image, res.base.image);
    res.contactSheet = contactSheet(res.base, res.runs, axes, options.thumbnailPx);
    res.totalMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!outDir.empty()) {
        AtomicFiles set;
        const std::filesystem::path d(outDir);
        writePng(res.contactSheet, (d / "contact_sheet.png").string(), set);
        {
            const std::string csv = (d / "sweep.csv").string();
            std::ofstream out(set.add(csv));
            out << sweepCsv(res);
            out.flush();
            if (!out) throw InputError(describe(csv, "", "cannot write (is the disk full?)"));
        }
        {
            const std::string req = (d / "sweep_request.json").string();
            std::ofstream out(set.add(req));
            Json j = requestToJson(base);
            Json vary = Json::array();
            for (const SweepAxis& a : axes) vary.push_back({{"field", a.field}, {"path", a.path}, {"values", a.values}});
            out << std::setprecision(12) << Json{{"base", j}, {"vary", vary}}.dump(2) << "\n";
            out.flush();
            if (!out) throw InputError(describe(req, "", "cannot write (is the disk full?)"));
        }
        for (const std::string& p : set.commit()) res.files.push_back(p);
    }
    if (progress) progress->update(100);
    return res;
}

} // namespace sarsnap::core
