// `sarsnap-cli sweep` and study/Sweep: every combination run once (the CSV holds the
// product of the value counts), the CSV's statistics recomputed here from the PNGs it names,
// each image byte-identical to `sarsnap-cli snapshot` of the same request and to a sweep without
// the stage cache, the later-stage sweeps reusing the cached earlier stages, bad values refused
// before any work naming field, value and range, outputs that are inputs refused, and a
// cancelled sweep stopping between runs.
#include "base/Error.h"
#include "base/JsonUtil.h"
#include "base/Progress.h"
#include "sar/RadarModes.h"
#include "sar/SnapshotPipeline.h"
#include "scene/DefaultScene.h"
#include "study/EffectPreset.h"
#include "study/ImageStats.h"
#include "study/Sweep.h"
#include "TestSupport.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <QDir>
#include <QFileInfo>
#include <QTest>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

std::shared_ptr<const Scene> defaultScene()
{
    static std::shared_ptr<const Scene> scene = Scene::loadManifest(defaultSceneManifest());
    return scene;
}

SnapshotRequest baseRequest()
{
    const auto scene = defaultScene();
    SnapshotRequest r;
    r.scene.manifest = "default";
    r.patch.center = scene->defaults().patchCenter;
    r.patch.scaleNmi = scene->defaults().scaleNmi;
    r.patch.ownship = scene->defaults().ownship;
    r.patch.grid = 128;
    r.seed = 7;
    return r;
}

std::string writeRequest(const SnapshotRequest& r, const std::string& path)
{
    std::ofstream(path) << requestToJson(r).dump(2);
    return path;
}

int cli(const QStringList& args, QString* log) { return runProcess(qEnvironmentVariable("SARSNAP_CLI"), args, log); }

std::string readBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

using Row = std::map<std::string, std::string>;

/// The CSV as rows keyed by the header (no quoted fields in these sweeps).
std::vector<Row> readCsv(const std::string& path)
{
    std::ifstream in(path);
    std::string line;
    std::vector<std::string> header;
    std::vector<Row> rows;
    auto split = [](const std::string& s) {
        std::vector<std::string> out;
        std::string cur;
        for (char c : s) {
            if (c == ',') {
                out.push_back(cur);
                cur.clear();
            } else {
                cur += c;
            }
        }
        out.push_back(cur);
        return out;
    };
    if (std::getline(in, line)) header = split(line);
    while (std::getline(in, line)) {
        const auto f = split(line);
        Row r;
        for (std::size_t i = 0; i < header.size() && i < f.size(); ++i) r[header[i]] = f[i];
        rows.push_back(r);
    }
    return rows;
}

double num(const Row& r, const std::string& k) { return std::stod(r.at(k)); }

/// Asks to stop once the noise stage (re-run by every run of a noise sweep) starts for the
/// (runs + 1)-th time: the base and runs - 1 combinations finish.
class CancelAfter : public Progress {
public:
    explicit CancelAfter(int runs) : runs_(runs) {}
    void update(double) const override {}
    bool isCancelRequested() const override { return noiseStages_ > runs_; }
    void stage(const char* name) const override
    {
        if (std::string(name) == "noise") ++noiseStages_;
    }

private:
    int runs_;
    mutable std::atomic<int> noiseStages_{0};
};

} // namespace

class TestSweep : public QObject {
    Q_OBJECT
private slots:
    void cliSweepEveryCombinationAndStatistics();
    void badValuesRefusedBeforeAnyWork();
    void outputsThatAreInputsRefused();
    void cancelStopsBetweenRuns();
    void snapshotPresetInTheSummary();
};

void TestSweep::cliSweepEveryCombinationAndStatistics()
{
    const std::string dir = tempDir("sweep_cli");
    const std::string base = writeRequest(baseRequest(), dir + "/base.json");
    const std::string out = dir + "/out";
    QString log;
    // 2 x 3 x 2 = 12 combinations, given in an order the sweep reorders (noise fastest).
    const QStringList vary = {"--vary", "noise.sigma=0,12", "--vary", "farShore.pixels=1,4,8", "--vary", "params.blur.noneAboveDeg=20,90"};
    QCOMPARE(cli(QStringList{"sweep", "--params", QString::fromStdString(base), "--out", QString::fromStdString(out)} + vary, &log), 0);
    const std::vector<Row> rows = readCsv(out + "/sweep.csv");
    QCOMPARE(rows.size(), std::size_t(1 + 12));
    QCOMPARE(rows[0].at("run"), std::string("base"));
    std::set<std::string> combos;
    for (std::size_t i = 1; i < rows.size(); ++i)
        combos.insert(rows[i].at("noise.sigma") + "/" + rows[i].at("farShore.pixels") + "/" + rows[i].at("params.blur.noneAboveDeg"));
    QCOMPARE(combos.size(), std::size_t(12)); // each combination once
    for (const char* s : {"0", "12"})
        for (const char* p : {"1", "4", "8"})
            for (const char* b : {"20", "90"}) QVERIFY(combos.count(std::string(s) + "/" + p + "/" + b));

    // The statistics, recomputed from the PNGs (tolerances: the CSV's printed digits).
    const cv::Mat baseImg = cv::imread(out + "/base.png", cv::IMREAD_UNCHANGED);
    QCOMPARE(baseImg.type(), CV_8UC1);
    SnapshotPipeline pipe(defaultScene());
    const Snapshot baseSnap = pipe.run(baseRequest());
    const double shadowFraction = static_cast<double>(cv::countNonZero(baseSnap.shadows->mask == 0)) / baseSnap.shadows->mask.total();
    for (const Row& r : rows) {
        const cv::Mat img = cv::imread(out + "/" + r.at("file"), cv::IMREAD_UNCHANGED);
        QVERIFY2(!img.empty(), r.at("file").c_str());
        cv::Scalar mean, sd;
        cv::meanStdDev(img, mean, sd); // OpenCV's own, not study/ImageStats
        QVERIFY2(std::abs(num(r, "mean") - mean[0]) < 2e-6, r.at("run").c_str());
        QVERIFY2(std::abs(num(r, "std") - sd[0]) < 2e-6, r.at("run").c_str());
        QVERIFY(std::abs(num(r, "saturated_fraction") - static_cast<double>(cv::countNonZero(img == 255)) / img.total()) < 1e-8);
        // No shadow parameter is swept: every run has the base's shadow.
        QVERIFY(std::abs(num(r, "shadow_fraction") - shadowFraction) < 1e-8);
        cv::Mat a, b, d;
        baseImg.convertTo(a, CV_64F);
        img.convertTo(b, CV_64F);
        d = b - a;
        const double rmse = std::sqrt(d.dot(d) / d.total());
        double lo, hi;
        cv::minMaxLoc(cv::abs(d), &lo, &hi);
        QVERIFY2(std::abs(num(r, "rmse_vs_base") - rmse) < 2e-6, r.at("run").c_str());
        QCOMPARE(num(r, "max_abs_vs_base"), hi);
        QVERIFY(std::abs(num(r, "changed_fraction_vs_base") - static_cast<double>(cv::countNonZero(img != baseImg)) / img.total()) < 1e-8);
        QVERIFY(num(r, "total_ms") >= 0);
        // The histogram's 16 bands, against OpenCV's own histogram of the PNG.
        cv::Mat hist;
        const int histSize = 16;
        const float range[] = {0, 256};
        const float* ranges[] = {range};
        const int channel = 0;
        cv::calcHist(&img, 1, &channel, cv::Mat(), hist, 1, &histSize, ranges);
        double sum = 0;
        for (int band = 0; band < 16; ++band) {
            char name[32];
            std::snprintf(name, sizeof name, "hist_%03d_%03d", 16 * band, 16 * band + 15);
            const double f = num(r, name);
            QVERIFY2(std::abs(f - hist.at<float>(band) / img.total()) < 1e-8, name);
            sum += f;
        }
        QVERIFY(std::abs(sum - 1.0) < 1e-6);
        QCOMPARE(r.at("params_hash").size(), std::size_t(16));
        if (r.at("run") != "base") {
            // Only effect parameters vary: geometry, plan view and shadows come from the cache.
            QVERIFY2(r.at("cached_stages").find("geometry;planView;shadows") == 0, r.at("cached_stages").c_str());
            QCOMPARE(num(r, "planView_ms"), 0.0);
        }
    }
    // The base PNG is the one `snapshot` writes for the same request.
    QCOMPARE(cli({"snapshot", "--params", QString::fromStdString(base), "--out", QString::fromStdString(dir + "/snap")}, &log), 0);
    QVERIFY(readBytes(dir + "/snap.png") == readBytes(out + "/base.png"));
    // ...and so is a run's: the row with sigma 12, 8 px, no blur, as a request file.
    const auto row = std::find_if(rows.begin(), rows.end(), [](const Row& r) {
        return r.count("noise.sigma") && r.at("noise.sigma") == "12" && r.at("farShore.pixels") == "8" &&
               r.at("params.blur.noneAboveDeg") == "20";
    });
    QVERIFY(row != rows.end());
    SnapshotRequest one = baseRequest();
    one.params.noise.sigma = 12;
    one.params.farShore.pixels = 8;
    one.params.blur.noneAboveDeg = 20;
    writeRequest(one, dir + "/one.json");
    QVERIFY2(cli({"snapshot", "--params", QString::fromStdString(dir + "/one.json"), "--out", QString::fromStdString(dir + "/one_snap")},
                 &log) == 0,
             qPrintable(log));
    QVERIFY(readBytes(dir + "/one_snap.png") == readBytes(out + "/" + row->at("file")));
    QVERIFY(readBytes(dir + "/one_snap.png") != readBytes(out + "/base.png"));
    // The noise-only steps reuse incidence and blur too: noise is the fastest axis, so every
    // second run (sigma 0 -> 12) differs from the one before it in noise only.
    int noiseOnly = 0;
    for (std::size_t i = 2; i < rows.size(); i += 2) noiseOnly += rows[i].at("cached_stages") == "geometry;planView;shadows;incidence;blur";
    QCOMPARE(noiseOnly, 6);

    // From scratch (--no-cache): nothing cached, the very same images.
    const std::string fresh = dir + "/fresh";
    QCOMPARE(
        cli(QStringList{"sweep", "--no-cache", "--params", QString::fromStdString(base), "--out", QString::fromStdString(fresh)} + vary,
            &log),
        0);
    const std::vector<Row> freshRows = readCsv(fresh + "/sweep.csv");
    QCOMPARE(freshRows.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        QCOMPARE(freshRows[i].at("cached_stages"), std::string());
        QVERIFY(num(freshRows[i], "planView_ms") > 0);
        QCOMPARE(freshRows[i].at("params_hash"), rows[i].at("params_hash"));
        QVERIFY(readBytes(fresh + "/" + rows[i].at("file")) == readBytes(out + "/" + rows[i].at("file")));
    }

    // The contact sheet holds every run's image unscaled (grid 128 < the 256 px thumbnails).
    const cv::Mat sheet = cv::imread(out + "/contact_sheet.png", cv::IMREAD_COLOR);
    QVERIFY(!sheet.empty());
    cv::Mat sheetGrey;
    cv::cvtColor(sheet, sheetGrey, cv::COLOR_BGR2GRAY);
    for (const Row& r : rows) {
        const cv::Mat img = cv::imread(out + "/" + r.at("file"), cv::IMREAD_UNCHANGED);
        cv::Mat score;
        cv::matchTemplate(sheetGrey, img, score, cv::TM_SQDIFF);
        cv::Point at;
        cv::minMaxLoc(score, nullptr, nullptr, &at); // the best match (matchTemplate sums in float)...
        const cv::Mat cell = sheetGrey(cv::Rect(at, img.size()));
        QVERIFY2(cv::countNonZero(cell != img) == 0, r.at("file").c_str()); // ...is the image, pixel for pixel
    }
    // The base request is kept with the sweep's fields.
    const Json kept = readJsonFile(out + "/sweep_request.json");
    QCOMPARE(kept["vary"].size(), std::size_t(3));
    QCOMPARE(kept["vary"][2]["path"].get<std::string>(), std::string("params.blur.noneAboveDeg"));
    QCOMPARE(requestFromJson(kept["base"], "kept").seed, std::uint64_t(7));
}

void TestSweep::badValuesRefusedBeforeAnyWork()
{
    const std::string dir = tempDir("sweep_bad");
    const std::string base = writeRequest(baseRequest(), dir + "/base.json");
    struct Case {
        QStringList vary;
        const char* expect;
    };
    const Case cases[] = {
        {{"farShore.pixels=1,99"},
         "--vary farShore.pixels=99: params.farShore.pixels: 99 is not allowed: must be 0..64 px (whole numbers)"},
        {{"noise.sigma=5,-3"}, "params.noise.sigma: -3 is not allowed: must be 0..255 grey levels, or -1"},
        {{"farShore.pixel=1"}, "params.farShore.pixel: unknown field (did you mean 'pixels'?)"},
        {{"blur.smallKernel=[0,0,0,0]"}, "params.blur.smallKernel: weights sum to 0"},
        {{"blur.smallCols=3"}, "params.blur.smallKernel: needs rows x cols = 1 x 3 = 3 weights, got 4"},
        {{"incidence.k1=abc"}, "params.incidence.k1"},
        // Each value alone is valid; the combination is not (narrow below 50 > none above 40).
        {{"blur.narrowBelowDeg=10,50", "blur.noneAboveDeg=40"},
         "--vary blur.narrowBelowDeg=50, blur.noneAboveDeg=40: params.blur: narrowBelowDeg (50)"},
        {{"farShore.pixels=1", "params.farShore.pixels=2"}, "varied twice"},
        {{"scene=x"}, "the scene cannot be swept"},
        {{"farShore.pixels"}, "needs FIELD=V1,V2"},
        {{"farShore.pixels=1,,2"}, "an empty value"},
    };
    for (const Case& c : cases) {
        const std::string out = dir + "/out";
        std::filesystem::remove_all(out);
        QStringList args = {"sweep", "--params", QString::fromStdString(base), "--out", QString::fromStdString(out)};
        for (const QString& v : c.vary) args << "--vary" << v;
        QString log;
        QCOMPARE(cli(args, &log), 1);
        QVERIFY2(log.contains(c.expect), qPrintable(c.vary.join(" ") + " -> " + log));
        QVERIFY2(!std::filesystem::exists(out), "no work (no folder, no file) before every combination is valid");
    }
}

void TestSweep::outputsThatAreInputsRefused()
{
    const std::string dir = tempDir("sweep_inputs");
    const std::string out = dir + "/out";
    std::filesystem::create_directories(out);
    // The base request where the sweep would write its own request copy.
    const std::string base = writeRequest(baseRequest(), out + "/sweep_request.json");
    QString log;
    QCOMPARE(
        cli({"sweep", "--params", QString::fromStdString(base), "--vary", "noise.sigma=1,2", "--out", QString::fromStdString(out)}, &log),
        1);
    QVERIFY2(log.contains("sweep_request.json"), qPrintable(log));
    QCOMPARE(requestFromJson(readJsonFile(base), base).seed, std::uint64_t(7)); // untouched
    QVERIFY(!std::filesystem::exists(out + "/base.png"));
}

void TestSweep::cancelStopsBetweenRuns()
{
    const std::string out = tempDir("sweep_cancel") + "/out";
    const std::vector<SweepAxis> axes = {parseSweepAxis("noise.sigma=1,2,3,4,5,6")};
    const CancelAfter cancel(3); // the base and two runs
    bool cancelled = false;
    try {
        runSweep(defaultScene(), baseRequest(), axes, out, {}, &cancel);
    } catch (const Cancelled&) {
        cancelled = true;
    }
    QVERIFY(cancelled);
    // The finished runs' images stay; no CSV or sheet of a sweep that did not finish.
    QVERIFY(std::filesystem::exists(out + "/base.png"));
    QVERIFY(std::filesystem::exists(out + "/run_002.png"));
    QVERIFY(!std::filesystem::exists(out + "/run_003.png"));
    QVERIFY(!std::filesystem::exists(out + "/sweep.csv"));
    // In memory, without a folder: every run, nothing written.
    const SweepResult r = runSweep(defaultScene(), baseRequest(), axes, "");
    QCOMPARE(r.runs.size(), std::size_t(6));
    QVERIFY(r.files.empty());
    QCOMPARE(r.runs[2].values[0], std::string("3"));
    // The noise is linear in sigma on the same uniforms: the nearer sigma to the base's (the map
    // mode's 10), the nearer the image.
    for (std::size_t i = 1; i < r.runs.size(); ++i) QVERIFY(r.runs[i].vsBase.rmse < r.runs[i - 1].vsBase.rmse);
    // A grid sweep: images of other sizes have no pixel difference from the base (NaN), the rest does.
    const SweepResult g = runSweep(defaultScene(), baseRequest(), {parseSweepAxis("patch.grid=64,128")}, "");
    QCOMPARE(g.runs[0].image.rows, 64);
    QVERIFY(std::isnan(g.runs[0].vsBase.rmse));
    QCOMPARE(g.runs[1].vsBase.rmse, 0.0);
    QVERIFY(sweepCsv(g).find(",nan,nan,nan,") != std::string::npos);
}

void TestSweep::snapshotPresetInTheSummary()
{
    const std::string dir = tempDir("sweep_preset");
    const std::string base = writeRequest(baseRequest(), dir + "/base.json");
    QString log;
    // A built-in preset by name: its name and the hash of its parameters (noise as the mode's).
    QVERIFY2(
        cli({"snapshot", "--params", QString::fromStdString(base), "--preset", "report 1989", "--out", QString::fromStdString(dir + "/r")},
            &log) == 0,
        qPrintable(log));
    const Json j = readJsonFile(dir + "/r.json");
    QCOMPARE(j["preset"].get<std::string>(), std::string("report 1989"));
    const RadarModeTable modes = RadarModeTable::loadDefault();
    QCOMPARE(j["effectiveParamsHash"].get<std::string>(),
             effectiveParamsHash(resolveNoise(builtInPreset("report 1989").params, modes.mode("map"))));
    // A preset file: the same image as the request with those parameters written in.
    SnapshotRequest edited = baseRequest();
    edited.params.farShore.pixels = 7;
    edited.params.noise.sigma = 4;
    savePreset(presetFromRequest(edited, "seven"), dir + "/seven.json");
    QVERIFY2(cli({"snapshot", "--params", QString::fromStdString(base), "--preset", QString::fromStdString(dir + "/seven.json"), "--out",
                  QString::fromStdString(dir + "/p")},
                 &log) == 0,
             qPrintable(log));
    writeRequest(edited, dir + "/edited.json");
    QVERIFY2(
        cli({"snapshot", "--params", QString::fromStdString(dir + "/edited.json"), "--out", QString::fromStdString(dir + "/e")}, &log) == 0,
        qPrintable(log));
    QVERIFY(readBytes(dir + "/p.png") == readBytes(dir + "/e.png"));
    const Json p = readJsonFile(dir + "/p.json"), e = readJsonFile(dir + "/e.json");
    QCOMPARE(p["preset"].get<std::string>(), std::string("seven"));
    QCOMPARE(e["preset"].get<std::string>(), std::string()); // none applied
    QCOMPARE(p["effectiveParamsHash"].get<std::string>(), e["effectiveParamsHash"].get<std::string>());
    // A bad preset file is refused naming it and the field; a preset output over its input too.
    std::ofstream(dir + "/bad.json") << R"({"preset":"b","params":{"blur":{"smallKernel":[0,0,0,0]}}})";
    QCOMPARE(cli({"snapshot", "--params", QString::fromStdString(base), "--preset", QString::fromStdString(dir + "/bad.json"), "--out",
                  QString::fromStdString(dir + "/x")},
                 &log),
             1);
    QVERIFY2(log.contains("bad.json: params.blur.smallKernel: weights sum to 0"), qPrintable(log));
    QCOMPARE(cli({"snapshot", "--params", QString::fromStdString(base), "--preset", QString::fromStdString(dir + "/seven.json"), "--out",
                  QString::fromStdString(dir + "/seven")},
                 &log),
             1);
    QVERIFY2(log.contains("seven.json") && log.contains("input"), qPrintable(log));
}

QTEST_GUILESS_MAIN(TestSweep)
#include "test_sweep.moc"
