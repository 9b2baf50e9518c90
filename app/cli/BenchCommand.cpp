// sarsnap-cli bench: speed against error. For each scene, fidelity preset, grid and range: the
// median of several runs of every stage and of the whole snapshot (scene loaded), the peak
// memory over the loaded footprint, and the error against the `reference` preset on the same
// request; the independent tools timed on the same DEM window; late-stage re-runs and the gain
// LUT. Prints a Markdown table; --csv and --plot write a CSV and a speed-against-error PNG.
#include "Commands.h"

#include "BenchProfile.h"

#include "base/Error.h"
#include "base/Geo.h"
#include "base/Resources.h"
#include "base/Units.h"
#include "CliArgs.h"
#include "referees/Referees.h"
#include "sar/Gain.h"
#include "sar/SnapshotPipeline.h"
#include "scene/DefaultScene.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gdal_alg.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <atomic>
#include <malloc.h>
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace sarsnap::cli {

using namespace core;

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double median(std::vector<double> v)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

/// Resident-set high-water mark (kB), reset by writing 5 to /proc/self/clear_refs.
long readProcKb(const char* key)
{
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(key, 0) == 0) return std::atol(line.c_str() + std::strlen(key));
    return 0;
}
void resetPeak() { std::ofstream("/proc/self/clear_refs") << "5"; }

/// Asks a run to stop from inside one stage (a percentage strictly inside its band) or as soon
/// as that stage is named (`atStart`), and notes when: the cancellation latency is the time from
/// that request to the run's end (as tests/test_cancellation.cpp stops a run, which asserts
/// only that it does end, with Cancelled, in that stage).
class StopInside : public Progress {
public:
    StopInside(double from, double to, const char* atStart) : from_(from), to_(to), atStart_(atStart) {}
    void update(double percent) const override
    {
        if (!atStart_ && percent > from_ && percent < to_) stopNow();
    }
    bool isCancelRequested() const override { return stop_.load(); }
    void stage(const char* name) const override
    {
        if (atStart_ && std::string(name) == atStart_) stopNow();
    }
    /// Milliseconds since the stop was asked for; negative when it never was.
    double msSinceStop() const { return stop_.load() ? msSince(at_.load()) : -1; }

private:
    void stopNow() const
    {
        if (claimed_.exchange(true)) return; // several worker threads may report at once
        at_.store(Clock::now());
        stop_.store(true);
    }
    double from_, to_;
    const char* atStart_;
    mutable std::atomic<bool> claimed_{false};
    mutable std::atomic<Clock::time_point> at_{};
    mutable std::atomic<bool> stop_{false};
};

struct BenchScene {
    std::string name;
    std::shared_ptr<Scene> scene;
    std::string demPath; ///< for the independent tools
    LatLon centre;
    double bearingDeg, altFt;
    double scaleNmi = 2.6;
    std::vector<double> ranges; ///< empty: the bench's own ranges
};

struct Row {
    std::string scene, preset;
    int grid = 0;
    double rangeNmi = 0;
    double totalMs = 0;
    std::map<std::string, double> stageMs;
    double peakMb = 0, bytesPerPixel = 0;
    double shadowDisagreementPct = 0, rmseGrey = 0, maxDiffGrey = 0, incidenceRmse = 0;
    double speedup = 0;               ///< reference total / this total
    std::vector<std::string> skipped; ///< "stage: why" for every stage with nothing to do
    std::string skippedStages;        ///< their names, ';'-separated (the CSV column)
    double peerRatio = 0;             ///< our shadow cells/s over gdal_viewshed's (default preset; 0: not measured)
};

SnapshotRequest requestFor(const BenchScene& s, int grid, double rangeNmi, Fidelity f)
{
    SnapshotRequest r;
    r.patch = patchAtRangeBearing(s.centre, s.scaleNmi, grid, rangeNmi, s.bearingDeg, s.altFt, s.bearingDeg + 90);
    r.fidelity = f;
    r.params = paramsFor(f);
    r.seed = 1;
    return r;
}

/// Median timings of `runs` fresh pipelines (no stage cache), peak memory of the last.
Snapshot timeRuns(const std::shared_ptr<Scene>& scene, const SnapshotRequest& req, int runs, Row& row)
{
    std::map<std::string, std::vector<double>> stages;
    std::vector<double> totals;
    // Memory: one untimed run from a trimmed heap, peak resident set over the footprint before.
    {
        malloc_trim(0);
        const long before = readProcKb("VmRSS:");
        resetPeak();
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(req);
        row.peakMb = std::max(0.0, (readProcKb("VmHWM:") - before) / 1024.0);
    }
    Snapshot last;
    for (int i = 0; i < runs; ++i) {
        last = Snapshot{};
        SnapshotPipeline pipe(scene);
        last = pipe.run(req);
        totals.push_back(last.totalMs);
        for (const auto& t : last.timings) stages[t.stage].push_back(t.ms);
    }
    row.skipped.clear();
    row.skippedStages.clear();
    for (const auto& t : last.timings)
        if (t.skipped) {
            row.skipped.push_back(t.stage + ": " + t.note);
            row.skippedStages += (row.skippedStages.empty() ? "" : ";") + t.stage;
        }
    row.totalMs = median(totals);
    for (auto& [k, v] : stages) row.stageMs[k] = median(v);
    row.bytesPerPixel = row.peakMb * 1024 * 1024 / (static_cast<double>(req.patch.grid) * req.patch.grid);
    return last;
}

/// The peer: gdal_viewshed on a raster with as many cells as the patch has pixels, the DEM
/// window under the radar's path and the patch warped to an azimuthal equidistant CRS on the
/// radar (the metric CRS its curvature needs), square cells. Median of `runs` timings of
/// GDALViewshedGenerate alone (the warp is preparation, timed apart).
struct PeerTiming {
    double viewshedMs = 0, warpMs = 0;
    long cells = 0;
    int cols = 0, rows = 0;
    double cellM = 0;
    std::string error;
};
PeerTiming viewshedPeer(const std::string& demPath, const SnapshotRequest& req, int runs)
{
    PeerTiming out;
    GDALAllRegister();
    const PatchGeometry g(req.patch, req.limits);
    const LatLon own = req.patch.ownship.position;
    // AEQD coordinates of the patch corners and the radar (at the origin).
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    for (double fr : {0.0, 1.0})
        for (double fc : {0.0, 1.0}) {
            const GeodesicInverse gi = geodesicInverse(own, g.pixelToLatLon(fr * g.grid(), fc * g.grid()));
            const double a = gi.azimuth1Deg * kPi / 180;
            const double x = gi.distanceM * std::sin(a), y = gi.distanceM * std::cos(a);
            x0 = std::min(x0, x);
            x1 = std::max(x1, x);
            y0 = std::min(y0, y);
            y1 = std::max(y1, y);
        }
    const double m = g.pixelSizeM() * 2;
    x0 -= m;
    x1 += m;
    y0 -= m;
    y1 += m;
    const double N = g.grid();
    out.cellM = std::sqrt((x1 - x0) * (y1 - y0) / (N * N));
    out.cols = std::max(2, static_cast<int>(std::lround((x1 - x0) / out.cellM)));
    out.rows = std::max(2, static_cast<int>(std::lround((y1 - y0) / out.cellM)));
    out.cells = static_cast<long>(out.cols) * out.rows;
    char srs[256];
    std::snprintf(srs, sizeof srs, "+proj=aeqd +lat_0=%.9f +lon_0=%.9f +datum=WGS84 +units=m +no_defs", own.latDeg, own.lonDeg);
    auto t0 = Clock::now();
    GDALDatasetUniquePtr src(GDALDataset::Open(demPath.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!src) {
        out.error = "cannot open " + demPath;
        return out;
    }
    GDALDatasetUniquePtr warped =
        warpToMemory(*src, {"-t_srs", srs, "-r", "bilinear", "-te", std::to_string(x0), std::to_string(y0),
                            std::to_string(x0 + out.cols * out.cellM), std::to_string(y0 + out.rows * out.cellM), "-ts",
                            std::to_string(out.cols), std::to_string(out.rows), "-ot", "Float32", "-dstnodata", "None"});
    out.warpMs = msSince(t0);
    if (!warped) {
        out.error = std::string("gdalwarp failed: ") + CPLGetLastErrorMsg();
        return out;
    }
    const double cc = req.params.shadow.curvature ? 1.0 - 1.0 / req.params.shadow.kFactor : 0.0;
    // Observer height above the warped DEM under it (the terrain under the radar).
    float under = 0;
    const int oc = std::clamp(static_cast<int>(-x0 / out.cellM), 0, out.cols - 1);
    const int orow = std::clamp(static_cast<int>((y0 + out.rows * out.cellM) / out.cellM), 0, out.rows - 1);
    if (warped->GetRasterBand(1)->RasterIO(GF_Read, oc, orow, 1, 1, &under, 1, 1, GDT_Float32, 0, 0) != CE_None || !(under > -1000))
        under = 0;
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        t0 = Clock::now();
        GDALDatasetUniquePtr vis(GDALDataset::FromHandle(GDALViewshedGenerate(
            GDALRasterBand::ToHandle(warped->GetRasterBand(1)), "MEM", "", nullptr, 0.0, 0.0, std::max(1.0, g.radarAltM() - under), 0.0,
            255, 0, 0, -1, cc, GVM_Edge, 0.0, nullptr, nullptr, GVOT_NORMAL, nullptr)));
        ms.push_back(msSince(t0));
        if (!vis) {
            out.error = std::string("gdal viewshed failed: ") + CPLGetLastErrorMsg();
            return out;
        }
    }
    out.viewshedMs = median(ms);
    return out;
}

void compare(const Snapshot& s, const Snapshot& ref, Row& row)
{
    const double n = static_cast<double>(s.image.total());
    row.shadowDisagreementPct = 100.0 * cv::countNonZero(s.shadows->mask != ref.shadows->mask) / n;
    cv::Mat a, b;
    s.image.convertTo(a, CV_64F);
    ref.image.convertTo(b, CV_64F);
    row.rmseGrey = std::sqrt(cv::norm(a, b, cv::NORM_L2SQR) / n);
    row.maxDiffGrey = cv::norm(a, b, cv::NORM_INF);
    row.incidenceRmse = std::sqrt(cv::norm(s.incidence->iDotN, ref.incidence->iDotN, cv::NORM_L2SQR) / n);
}

void drawPlot(const std::vector<Row>& rows, const std::string& path)
{
    const int W = 1000, H = 640, L = 90, R = 200, T = 40, B = 70;
    cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
    double tmin = 1e9, tmax = 0, emax = 0;
    for (const Row& r : rows) {
        if (r.totalMs <= 0) continue;
        tmin = std::min(tmin, r.totalMs);
        tmax = std::max(tmax, r.totalMs);
        emax = std::max(emax, r.shadowDisagreementPct);
    }
    if (tmax <= 0) return;
    const double lx0 = std::floor(std::log10(tmin)), lx1 = std::ceil(std::log10(tmax));
    emax = std::max(1.0, std::ceil(emax));
    auto px = [&](double ms) { return L + (std::log10(ms) - lx0) / std::max(1e-9, lx1 - lx0) * (W - L - R); };
    auto py = [&](double e) { return H - B - e / emax * (H - T - B); };
    cv::rectangle(img, {L, T}, {W - R, H - B}, cv::Scalar(0, 0, 0), 1);
    for (double d = lx0; d <= lx1; d += 1) {
        const int x = static_cast<int>(px(std::pow(10, d)));
        cv::line(img, {x, T}, {x, H - B}, cv::Scalar(220, 220, 220), 1);
        cv::putText(img, std::to_string(static_cast<long>(std::pow(10, d))) + " ms", {x - 25, H - B + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                    {0, 0, 0}, 1);
    }
    for (int k = 0; k <= 4; ++k) {
        const double e = emax * k / 4;
        const int y = static_cast<int>(py(e));
        cv::line(img, {L, y}, {W - R, y}, cv::Scalar(220, 220, 220), 1);
        std::ostringstream s;
        s.precision(2);
        s << std::fixed << e << " %";
        cv::putText(img, s.str(), {10, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1);
    }
    cv::putText(img, "whole snapshot, median (log scale)", {L + 200, H - 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1);
    cv::putText(img, "shadow disagreement with reference", {L, T - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1);
    const std::map<std::string, cv::Scalar> colour = {
        {"report1989", {40, 40, 200}}, {"fast", {0, 160, 230}}, {"default", {40, 160, 40}}, {"reference", {200, 60, 60}}};
    const std::map<int, int> radius = {{256, 4}, {1024, 7}, {4096, 11}};
    for (const Row& r : rows) {
        if (r.totalMs <= 0) continue;
        const auto c = colour.count(r.preset) ? colour.at(r.preset) : cv::Scalar(0, 0, 0);
        cv::circle(img, {static_cast<int>(px(r.totalMs)), static_cast<int>(py(r.shadowDisagreementPct))},
                   radius.count(r.grid) ? radius.at(r.grid) : 5, c, 2, cv::LINE_AA);
    }
    int y = T + 20;
    for (const auto& [name, c] : colour) {
        cv::circle(img, {W - R + 25, y - 5}, 6, c, 2, cv::LINE_AA);
        cv::putText(img, name, {W - R + 40, y}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1);
        y += 24;
    }
    cv::putText(img, "size: grid 256/1024/4096", {W - R + 10, y + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {0, 0, 0}, 1);
    if (!cv::imwrite(path, img)) throw InputError("--plot " + path + ": cannot write");
}

const char* kHelp =
    "usage: sarsnap-cli bench [--quick] [--runs N] [--csv FILE] [--plot FILE.png] [--profile FILE.md] [--no-profile] [--no-peer]\n"
    "                         [--grids 256,1024,4096] [--ranges 5,20,40] [--scenes default,monaco_osm,...]\n"
    "                         [--data DIR] [--no-cancel]   (--data: default $SARSNAP_DATA, else the build tree's link to ../shared/data)\n"
    "For each scene (the default scene, and São Tomé, Monaco, Mt Hood from ../shared/data where present),\n"
    "each preset (report1989, fast, default, reference), grid 256/1024/4096 and range 5/20/40 nmi where the\n"
    "DEM holds the geometry: median of N runs (default 5) of every stage and of the whole snapshot (scene\n"
    "loaded), peak memory over the loaded footprint, and error against `reference` on the same request\n"
    "(shadow disagreement %, final image RMSE and max difference in grey levels, incidence RMSE). Then\n"
    "gdal_viewshed and gdaldem hillshade against our stages on the same DEM window, late-stage re-runs and\n"
    "the gain LUT at 1024 x 1024. Monaco with its OSM buildings (1.3 nmi, 12 nmi, 8,000 ft) is always included\n"
    "when the data is present. Per case: the stages skipped and why; the peer: gdal_viewshed on as many cells\n"
    "as the patch has pixels, our shadow stage's cells/s over its own; the profile: perf record on one more\n"
    "run per default-preset case, top 5 symbols per stage (also written to --profile). CSV: the columns\n"
    "skipped_stages and peer_ratio are appended at the end. --quick: 256 and 1024, 20 nmi (12 for Monaco).\n"
    "Last, the cancellation latency (not with --no-cancel): a 4096 reference run on the default scene stopped\n"
    "at its plan view's start, inside its plan view and inside its shadows, N times each: the median and the\n"
    "worst time from the stop to the run's end, beside the 100 ms bound (printed, never an exit status).\n";

} // namespace

int benchCommand(const std::vector<std::string>& argv)
{
    const CliArgs args(argv, {"runs", "csv", "plot", "data", "profile", "grids", "ranges", "scenes"},
                       {"help", "quick", "no-profile", "no-peer", "no-cancel"});
    if (args.flag("help")) {
        std::cout << kHelp;
        return 0;
    }
    const bool quick = args.flag("quick");
    const int runs = static_cast<int>(CliArgs::number("runs", args.value("runs").value_or("5")));
    if (runs < 1 || runs > 100) throw InputError("option --runs: must be 1..100");
    const std::string data = args.value("data").value_or(defaultDataDir());

    std::vector<BenchScene> scenes;
    {
        const auto def = Scene::loadManifest(defaultSceneManifest());
        scenes.push_back({"default", def, def->dems().front()->path(), def->defaults().patchCenter, 180, 15000, 2.6, {}});
    }
    // A feature-dense real scene: Monaco's OSM buildings on SRTM, 1.3 nmi from the sea to the
    // south at 12 nmi, 8,000 ft (the referee's feature case), in --quick too.
    {
        const std::string dem = "/vsizip/" + data + "/monaco/N43E007.hgt.zip/N43E007.hgt", osm = data + "/monaco/monaco.osm.gz";
        if (std::filesystem::exists(data + "/monaco/N43E007.hgt.zip") && std::filesystem::exists(osm)) {
            BenchScene m{"monaco_osm", Scene::fromFiles(dem, {osm}), dem, {43.737, 7.423}, 0, 8000, 1.3, {12}};
            scenes.push_back(m);
        } else {
            std::printf("(monaco_osm skipped: %s absent)\n", osm.c_str());
        }
    }
    if (!quick) {
        auto addReal = [&](const char* name, const std::string& dem, LatLon c, double bearing, double alt) {
            const std::string file = dem.rfind("/vsizip/", 0) == 0 ? dem.substr(8, dem.find(".zip") - 4) : dem;
            if (!std::filesystem::exists(file)) {
                std::printf("(%s skipped: %s absent)\n", name, file.c_str());
                return;
            }
            scenes.push_back({name, Scene::fromFiles(dem, {}), dem, c, bearing, alt, 2.6, {}});
        };
        // The referees' real scenes (one table: referees/Referees.h), the first case of each DEM
        // for its centre and bearing; the bench flies them all at 15,000 ft.
        std::vector<std::string> seen;
        for (const ViewshedCase& c : standardViewshedCases()) {
            if (std::find(seen.begin(), seen.end(), c.dem) != seen.end()) continue;
            seen.push_back(c.dem);
            addReal(c.name.substr(0, c.name.find(' ')).c_str(), c.demPath(data), c.centre, c.bearingDeg, 15000);
        }
    }
    auto list = [&](const char* name, std::vector<double> def) {
        const auto v = args.value(name);
        if (!v) return def;
        std::vector<double> out;
        std::stringstream in(*v);
        for (std::string item; std::getline(in, item, ',');) out.push_back(CliArgs::number(name, item));
        if (out.empty()) throw InputError(std::string("option --") + name + ": expected a comma-separated list");
        return out;
    };
    if (auto only = args.value("scenes")) {
        const std::string want = "," + *only + ",";
        scenes.erase(std::remove_if(scenes.begin(), scenes.end(),
                                    [&](const BenchScene& b) { return want.find("," + b.name + ",") == std::string::npos; }),
                     scenes.end());
        if (scenes.empty())
            throw InputError("option --scenes " + *only + ": no such scene (default, monaco_osm, sao_tome, monaco, mt_hood)");
    }
    std::vector<int> grids;
    for (double gdim : list("grids", quick ? std::vector<double>{256, 1024} : std::vector<double>{256, 1024, 4096})) {
        if (gdim < 64 || gdim > 4096) throw InputError("option --grids: each grid must be 64..4096");
        grids.push_back(static_cast<int>(gdim));
    }
    const std::vector<double> ranges = list("ranges", quick ? std::vector<double>{20} : std::vector<double>{5, 20, 40});
    const std::vector<Fidelity> presets = {Fidelity::Report1989, Fidelity::Fast, Fidelity::Default};

    std::vector<Row> rows;
    std::printf("| scene | preset | grid | range nmi | total ms | planView | shadows | incidence | blur+noise | peak MB | B/px | shadow "
                "disagr. %% | RMSE grey | max diff | I.N RMSE | x faster than ref |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    auto print = [](const Row& r) {
        std::printf("| %s | %s | %d | %.0f | %.1f | %.1f | %.1f | %.1f | %.1f | %.0f | %.0f | %.3f | %.2f | %.0f | %.4f | %.1f |\n",
                    r.scene.c_str(), r.preset.c_str(), r.grid, r.rangeNmi, r.totalMs, r.stageMs.at("planView"), r.stageMs.at("shadows"),
                    r.stageMs.at("incidence"), r.stageMs.at("blur") + r.stageMs.at("noise"), r.peakMb, r.bytesPerPixel,
                    r.shadowDisagreementPct, r.rmseGrey, r.maxDiffGrey, r.incidenceRmse, r.speedup);
        std::fflush(stdout);
    };
    for (const BenchScene& s : scenes)
        for (double range : s.ranges.empty() ? ranges : s.ranges) {
            const auto own = pointAtRangeBearingTo(s.centre, nmiToM(range), s.bearingDeg);
            if (!s.scene->elevation(own).onDem) {
                std::printf("| %s | (range %.0f nmi: the ownship would be off the DEM) |\n", s.name.c_str(), range);
                continue;
            }
            for (int grid : grids) {
                Row ref;
                ref.scene = s.name;
                ref.preset = "reference";
                ref.grid = grid;
                ref.rangeNmi = range;
                const int refRuns = grid >= 4096 ? std::min(runs, 3) : runs;
                const Snapshot refSnap = timeRuns(s.scene, requestFor(s, grid, range, Fidelity::Reference), refRuns, ref);
                ref.speedup = 1;
                for (Fidelity f : presets) {
                    Row row;
                    row.scene = s.name;
                    row.preset = fidelityName(f);
                    row.grid = grid;
                    row.rangeNmi = range;
                    const Snapshot snap = timeRuns(s.scene, requestFor(s, grid, range, f), runs, row);
                    compare(snap, refSnap, row);
                    row.speedup = ref.totalMs / row.totalMs;
                    print(row);
                    rows.push_back(row);
                }
                print(ref);
                rows.push_back(ref);
            }
        }

    // Stages with nothing to do, per case (the `default` preset), and why.
    std::printf("\nstages skipped (nothing to do), default preset:\n");
    for (const Row& r : rows) {
        if (r.preset != "default") continue;
        std::printf("  %s %d %.0f nmi:", r.scene.c_str(), r.grid, r.rangeNmi);
        if (r.skipped.empty()) std::printf(" none");
        for (const std::string& k : r.skipped) std::printf(" [%s]", k.c_str());
        std::printf("\n");
    }

    // The peer in the same run: gdal_viewshed on as many cells as the patch has pixels.
    if (!args.flag("no-peer")) {
        std::printf("\npeer: gdal_viewshed (GDAL API, observer = radar, 4/3 earth) on a raster of N x N cells over the radar's path and "
                    "the patch (AEQD on the radar), against our shadow stage (default preset), cells per second:\n");
        for (const BenchScene& s : scenes) {
            const double range = s.ranges.empty() ? 20 : s.ranges.front();
            for (int grid : grids) {
                auto it = std::find_if(rows.begin(), rows.end(), [&](const Row& r) {
                    return r.scene == s.name && r.preset == "default" && r.grid == grid && r.rangeNmi == range;
                });
                if (it == rows.end()) continue;
                const PeerTiming p = viewshedPeer(s.demPath, requestFor(s, grid, range, Fidelity::Default), grid >= 4096 ? 3 : 5);
                if (!p.error.empty()) {
                    std::printf("  %s %d: %s\n", s.name.c_str(), grid, p.error.c_str());
                    continue;
                }
                const double ours = static_cast<double>(grid) * grid / (it->stageMs.at("shadows") / 1000);
                const double theirs = p.cells / (p.viewshedMs / 1000);
                it->peerRatio = ours / theirs;
                std::printf(
                    "  %s %d: ours %.1f ms (%.1f M px/s); gdal_viewshed %.1f ms on %d x %d cells of %.1f m (%.1f M cells/s; warp %.0f ms "
                    "apart): ratio %.2f%s\n",
                    s.name.c_str(), grid, it->stageMs.at("shadows"), ours / 1e6, p.viewshedMs, p.cols, p.rows, p.cellM, theirs / 1e6,
                    p.warpMs, it->peerRatio, grid >= 1024 && it->peerRatio < 1.0 ? " (MISS: target >= 1.0)" : "");
            }
        }
    }

    // The profile: one more run of every default-preset case under perf, samples per stage.
    if (!args.flag("no-profile")) {
        const std::string tmp = (std::filesystem::temp_directory_path() / ("sarsnap-bench-" + std::to_string(getpid()) + ".perf")).string();
        std::vector<ProfiledCase> cases;
        for (const BenchScene& s : scenes) {
            const double range = s.ranges.empty() ? 20 : s.ranges.front();
            for (int grid : grids) {
                ProfiledCase c;
                c.name = s.name + " " + std::to_string(grid) + " " + std::to_string(static_cast<int>(range)) + " nmi, default";
                cases.push_back(c);
            }
        }
        PerfSession perf(tmp);
        if (perf.available()) {
            std::size_t k = 0;
            for (const BenchScene& s : scenes) {
                const double range = s.ranges.empty() ? 20 : s.ranges.front();
                for (int grid : grids) {
                    const StageClock clock;
                    SnapshotPipeline pipe(s.scene);
                    pipe.run(requestFor(s, grid, range, Fidelity::Default), &clock);
                    clock.end();
                    cases[k++].marks = clock.marks();
                }
            }
            perf.finish(cases);
            const std::string md = profileMarkdown(cases);
            std::printf("\nprofile (perf record, all threads, samples attributed to the stage running; top 5 per stage):\n\n%s",
                        md.c_str());
            if (auto pf = args.value("profile")) {
                std::ofstream out(*pf);
                out << "# sarsnap-cli bench: profile summary\n\n" << md;
                if (!out) throw InputError("--profile " + *pf + ": cannot write");
            }
        } else {
            std::printf("\nprofile: not taken (%s)\n", perf.why().c_str());
        }
    }

    // The independent tools on the same DEM window, as ratios.
    std::printf("\nindependent tools (grid 256, same DEM window):\n");
    for (const BenchScene& s : scenes) {
        const double range = 20;
        const auto own = pointAtRangeBearingTo(s.centre, nmiToM(range), s.bearingDeg);
        if (!s.scene->elevation(own).onDem) continue;
        for (Fidelity f : {Fidelity::Default, Fidelity::Reference}) {
            std::vector<double> ours, theirs, warp;
            ViewshedComparison v;
            for (int i = 0; i < runs; ++i) {
                v = compareWithViewshed(s.demPath, requestFor(s, 256, range, f));
                ours.push_back(v.oursMs);
                theirs.push_back(v.viewshedMs);
                warp.push_back(v.warpMs);
            }
            std::printf("  %s %s: our shadow stage %.1f ms; gdal_viewshed %.2f ms on its warped window (+%.1f ms to warp the DEM to AEQD "
                        "on the observer, which it needs for curvature): ours/theirs %.1f (%.2f with the warp); agreement %.3f %%\n",
                        s.name.c_str(), fidelityName(f).c_str(), median(ours), median(theirs), median(warp), median(ours) / median(theirs),
                        median(ours) / (median(theirs) + median(warp)), 100 * v.agreement);
        }
    }
    const std::string hood = data + "/mt_hood/lf_elev_220_mt_hood_utm.tif";
    if (std::filesystem::exists(hood)) {
        std::vector<double> ours, theirs;
        for (int i = 0; i < runs; ++i) {
            const HillshadeComparison h = compareWithHillshade(hood, 270, 10, 40);
            ours.push_back(h.oursMs);
            theirs.push_back(h.gdaldemMs);
        }
        std::printf("  mt_hood 1013x799 grid: our I.N %.1f ms, gdaldem hillshade %.1f ms: ratio ours/theirs %.2f\n", median(ours),
                    median(theirs), median(ours) / median(theirs));
    }

    // Late-stage re-runs and the gain LUT at 1024 x 1024, default preset.
    {
        const BenchScene& s = scenes.front();
        SnapshotRequest req = requestFor(s, 1024, 20, Fidelity::Default);
        req.patch.ownship.headingDeg = s.bearingDeg + 45; // squint 45: the blur stage has work
        SnapshotPipeline pipe(s.scene);
        Snapshot snap = pipe.run(req);
        std::map<std::string, std::vector<double>> t;
        for (int i = 0; i < std::max(runs, 5); ++i) {
            req.params.noise.sigma = 5 + i;
            auto t0 = Clock::now();
            snap = pipe.run(req);
            t["noise"].push_back(msSince(t0));
            req.params.farShore.pixels = 2 + i % 3;
            t0 = Clock::now();
            snap = pipe.run(req);
            t["farShore"].push_back(msSince(t0));
            req.params.blur.smallKernel = {1, 2 + double(i), 2 + double(i), 1};
            t0 = Clock::now();
            snap = pipe.run(req);
            t["blur"].push_back(msSince(t0));
        }
        std::vector<double> gain;
        for (int i = 0; i < 20; ++i) {
            const auto t0 = Clock::now();
            const cv::Mat shown = applyGain(snap.image, 1.0 + i * 0.05, i);
            gain.push_back(msSince(t0));
        }
        std::printf("\nre-run from a late stage at 1024 x 1024 (default): noise %.1f ms, far shore %.1f ms, blur %.1f ms (geometry change: "
                    "full run); gain LUT %.2f ms\n",
                    median(t["noise"]), median(t["farShore"]), median(t["blur"]), median(gain));
    }

    // Cancellation latency: a 4096 x 4096 `reference` run on the default scene stopped inside its
    // long stages, the time from the stop to the run's end. The bound (100 ms) is held
    // here, printed beside the figures, not in a test: a wall-clock bound in the suite fails on
    // a loaded machine and proves nothing on a fast one.
    if (!args.flag("no-cancel")) {
        const BenchScene& s = scenes.front();
        // The test's request: the scene's own patch centre and ownship, 2.6 nmi.
        SnapshotRequest req;
        req.patch.center = s.scene->defaults().patchCenter;
        req.patch.ownship = s.scene->defaults().ownship;
        req.patch.scaleNmi = 2.6;
        req.patch.grid = 4096;
        req.fidelity = Fidelity::Reference;
        req.params = paramsFor(req.fidelity);
        struct Where {
            const char* name;
            double from, to;
            const char* atStart;
        };
        // The pipeline's bands: plan view 5..30 %, shadows 30..60 % (as the test stops them).
        const Where where[] = {
            {"plan view start", 5, 5, "planView"}, {"plan view", 5.5, 29.5, nullptr}, {"radial shadows", 30.5, 59.5, nullptr}};
        constexpr double kBoundMs = 100;
        std::printf("\ncancellation latency, 4096 x 4096 reference, default scene (from the stop to the run's end: median of %d runs, "
                    "worst; bound %.0f ms):\n",
                    runs, kBoundMs);
        for (const Where& w : where) {
            std::vector<double> ms;
            int unstopped = 0;
            for (int i = 0; i < runs; ++i) {
                SnapshotPipeline pipe(s.scene); // fresh: nothing cached, the stage runs in full
                const StopInside stop(w.from, w.to, w.atStart);
                try {
                    pipe.run(req, &stop);
                    ++unstopped;
                } catch (const Cancelled&) {
                    ms.push_back(stop.msSinceStop());
                }
            }
            const double med = median(ms), worst = ms.empty() ? 0 : *std::max_element(ms.begin(), ms.end());
            std::printf("  %s: %.1f ms, max %.1f ms%s%s\n", w.name, med, worst, med > kBoundMs ? " (OVER THE BOUND)" : "",
                        unstopped ? (" (" + std::to_string(unstopped) + " runs not stopped)").c_str() : "");
        }
    }

    if (auto csv = args.value("csv")) {
        std::ofstream out(*csv);
        out << "scene,preset,grid,range_nmi,total_ms,plan_view_ms,shadows_ms,incidence_ms,blur_ms,noise_ms,"
               "shadow_disagreement_pct,rmse_grey,maxdiff_grey,incidence_rmse,peak_mb,bytes_per_pixel,speedup_vs_reference,"
               "skipped_stages,peer_ratio\n";
        for (const Row& r : rows)
            out << r.scene << "," << r.preset << "," << r.grid << "," << r.rangeNmi << "," << r.totalMs << "," << r.stageMs.at("planView")
                << "," << r.stageMs.at("shadows") << "," << r.stageMs.at("incidence") << "," << r.stageMs.at("blur") << ","
                << r.stageMs.at("noise") << "," << r.shadowDisagreementPct << "," << r.rmseGrey << "," << r.maxDiffGrey << ","
                << r.incidenceRmse << "," << r.peakMb << "," << r.bytesPerPixel << "," << r.speedup << "," << r.skippedStages << ","
                << (r.peerRatio > 0 ? std::to_string(r.peerRatio) : std::string()) << "\n";
        if (!out) throw InputError("--csv " + *csv + ": cannot write");
    }
    if (auto plot = args.value("plot")) drawPlot(rows, *plot);
    return 0;
}

} // namespace sarsnap::cli
