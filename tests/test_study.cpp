// The experimenter's study tools: effect presets (round trip to the image byte, the
// built-ins read-only, bad entries refused with the validation's message), the parameter
// differences and hashes, image statistics and differences against hand-computed values.
#include "base/Error.h"
#include "base/JsonUtil.h"
#include "output/SnapshotWriter.h"
#include "sar/RadarModes.h"
#include "sar/RequestValidation.h"
#include "sar/SnapshotPipeline.h"
#include "scene/DefaultScene.h"
#include "study/EffectPreset.h"
#include "study/ImageStats.h"
#include "TestSupport.h"

#include <opencv2/imgcodecs.hpp>

#include <QFileInfo>
#include <QTest>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

std::shared_ptr<const Scene> defaultScene()
{
    static std::shared_ptr<const Scene> scene = Scene::loadManifest(defaultSceneManifest());
    return scene;
}

SnapshotRequest defaultRequest(int grid = 256)
{
    const auto scene = defaultScene();
    SnapshotRequest r;
    r.scene.manifest = "default";
    r.patch.center = scene->defaults().patchCenter;
    r.patch.scaleNmi = scene->defaults().scaleNmi;
    r.patch.ownship = scene->defaults().ownship;
    r.patch.grid = grid;
    return r;
}

std::string readBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string pngBytes(const cv::Mat& image, const std::string& path)
{
    if (!cv::imwrite(path, image)) return {};
    return readBytes(path);
}

void writeText(const std::string& path, const std::string& text)
{
    std::ofstream out(path);
    out << text;
}

/// The InputError message of `f`, or "" when it does not throw.
template <class F> QString errorOf(F&& f)
{
    try {
        f();
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

} // namespace

class TestStudy : public QObject {
    Q_OBJECT
private slots:
    void sectionsAndBuiltIns();
    void presetRoundTripToTheByte();
    void builtInsAreReadOnly();
    void invalidEntriesRefused();
    void differencesListTheChangedFields();
    void hashIsStableAndEffective();
    void summaryHoldsPresetAndHash();
    void statisticsByHand();
    void differenceByHand();
};

void TestStudy::sectionsAndBuiltIns()
{
    QCOMPARE(effectSections().size(), std::size_t(7));
    for (EffectSection s : effectSections()) QCOMPARE(parseSection(sectionKey(s)), s);
    QVERIFY(errorOf([] { parseSection("gain"); }).contains("known: planView, shadow"));
    // The built-ins are what the request's fidelity presets say.
    QVERIFY(builtInPreset("defaults").builtIn);
    QCOMPARE(effectiveParamsHash(builtInPreset("defaults").params), effectiveParamsHash(paramsFor(Fidelity::Default)));
    QCOMPARE(effectiveParamsHash(builtInPreset("report 1989").params), effectiveParamsHash(paramsFor(Fidelity::Report1989)));
    QVERIFY(builtInPreset("report 1989").params.shadow.rays == 9 && !builtInPreset("report 1989").params.shadow.curvature);
    QVERIFY(errorOf([] { builtInPreset("nope"); }).contains("'defaults', 'report 1989'"));
    // Both built-ins pass the validation.
    for (const EffectPreset& p : builtInPresets()) QVERIFY(presetProblems(p.params, "x").empty());
}

void TestStudy::presetRoundTripToTheByte()
{
    const std::string dir = tempDir("study_roundtrip");
    SnapshotRequest edited = defaultRequest();
    edited.params.farShore.pixels = 5;
    edited.params.brightening.shift = 2;
    edited.params.incidence.tlu = {0.0, 0.2, 0.5, 0.9, 1.0};
    edited.params.blur.smallRows = 1;
    edited.params.blur.smallCols = 3;
    edited.params.blur.smallKernel = {0.25, 0.5, 0.25};
    edited.params.noise.sigma = 7.5;
    edited.params.shadow.smoothRows = 1;
    edited.params.shadow.smoothCols = 1;
    edited.params.shadow.smoothKernel = {1.0};
    const EffectPreset saved = presetFromRequest(edited, "my study");
    const std::string path = dir + "/my_study.json";
    savePreset(saved, path);
    const EffectPreset loaded = loadPreset(path);
    QCOMPARE(loaded.name, std::string("my study"));
    QVERIFY(!loaded.builtIn);
    QCOMPARE(effectiveParamsHash(loaded.params), effectiveParamsHash(saved.params));
    QVERIFY(parameterDifferences(loaded.params, saved.params).empty());
    // Saved again from the loaded preset: the same bytes (a canonical file).
    savePreset(loaded, dir + "/again.json");
    QCOMPARE(readBytes(dir + "/again.json"), readBytes(path));

    // Applied to a default request, the same image bytes as the edited request's.
    SnapshotRequest applied = defaultRequest();
    applied.params.gain = edited.params.gain;
    applyPreset(loaded, applied);
    QCOMPARE(applied.preset, std::string("my study"));
    SnapshotPipeline a(defaultScene()), b(defaultScene());
    const Snapshot sa = a.run(edited), sb = b.run(applied);
    const std::string pa = pngBytes(sa.displayed(), dir + "/a.png"), pb = pngBytes(sb.displayed(), dir + "/b.png");
    QVERIFY(!pa.empty());
    QVERIFY(pa == pb);
    // ...and differs from the defaults' image (the edits act), so the comparison can fail.
    SnapshotPipeline c(defaultScene());
    QVERIFY(pngBytes(c.run(defaultRequest()).displayed(), dir + "/c.png") != pa);
    // The request with its preset name round-trips through the request JSON.
    const SnapshotRequest back = requestFromJson(requestToJson(applied), "mem");
    QCOMPARE(back.preset, std::string("my study"));
    QCOMPARE(effectiveParamsHash(back.params), effectiveParamsHash(applied.params));

    // Reset one section, then all.
    EffectPreset r = loaded;
    resetSection(r.params, EffectSection::FarShore);
    QCOMPARE(r.params.farShore.pixels, FarShoreParams{}.pixels);
    QCOMPARE(r.params.brightening.shift, 2); // other sections untouched
    resetAll(r.params);
    QVERIFY(parameterDifferences(r.params, builtInPreset("defaults").params).empty());
}

void TestStudy::builtInsAreReadOnly()
{
    const std::string dir = tempDir("study_readonly");
    for (const EffectPreset& p : builtInPresets()) {
        const std::string path = dir + "/builtin_" + std::to_string(&p - builtInPresets().data()) + ".json";
        const QString e = errorOf([&] { savePreset(p, path); });
        QVERIFY2(e.contains("read-only") && e.contains(QString::fromStdString(p.name)), qPrintable(e));
        QVERIFY(!std::filesystem::exists(path));
        // A user's copy under the built-in's name is refused too, on saving and on loading.
        EffectPreset copy = p;
        copy.builtIn = false;
        QVERIFY(errorOf([&] { savePreset(copy, path); }).contains("read-only"));
        writeText(path, presetToJson(copy).dump());
        QVERIFY(errorOf([&] { loadPreset(path); }).contains("built-in preset's name"));
    }
    // resolvePreset: names are the built-ins, anything else a file.
    QCOMPARE(resolvePreset("report 1989").name, std::string("report 1989"));
    QVERIFY(errorOf([&] { resolvePreset(dir + "/absent.json"); }).contains("absent.json"));
}

void TestStudy::invalidEntriesRefused()
{
    const std::string dir = tempDir("study_invalid");
    struct Case {
        const char* json;
        const char* expect;
    };
    const Case cases[] = {
        {R"({"preset":"z","params":{"blur":{"smallKernel":[0,0,0,0]}}})",
         "params.blur.smallKernel: weights sum to 0; a low-pass kernel needs a positive sum"},
        {R"({"preset":"z","params":{"farShore":{"pixels":100}}})",
         "params.farShore.pixels: 100 is not allowed: must be 0..64 px (whole numbers)"},
        {R"({"preset":"z","params":{"incidence":{"tlu":[0,5]}}})", "params.incidence.tlu[1]: 5 is not allowed: entries must be 0..4"},
        {R"({"preset":"z","params":{"shadow":{"smoothRows":2}}})",
         "params.shadow.smoothKernel: needs rows x cols = 2 x 3 = 6 weights, got 9"},
        {R"({"preset":"z","params":{"incidence":{"k1":null}}})", "params.incidence.k1"},
        {R"({"preset":"z","params":{"gain":{"slope":2}}})", "params.gain: the display gain is not part of a preset"},
        {R"({"preset":"z","params":{"farShore":{"pixel":2}}})", "params.farShore.pixel: unknown field (did you mean 'pixels'?)"},
        {R"({"preset":"z","parms":{}})", "parms: unknown field"},
        {R"({"params":{}})", "needs a \"preset\" name"},
        {R"({"preset":"z","params":{"noise":{"sigma":NaN}}})", "bad.json"}, // JSON has no NaN: a parse error naming the file
    };
    for (const Case& c : cases) {
        const std::string path = dir + "/bad.json";
        writeText(path, c.json);
        const QString e = errorOf([&] { loadPreset(path); });
        QVERIFY2(e.contains(QString::fromStdString(path)) || e.startsWith("bad.json") || e.contains("bad.json"), qPrintable(e));
        QVERIFY2(e.contains(c.expect), qPrintable(c.json + QString(" -> ") + e));
    }
    // NaN and out-of-range values from memory (an editor's bad entry) are refused on saving, with
    // the request validation's message and range; nothing is written.
    EffectPreset p{"nan", builtInPreset("defaults").params, false};
    p.params.incidence.k1 = std::nan("");
    const std::string path = dir + "/nan.json";
    QString e = errorOf([&] { savePreset(p, path); });
    QVERIFY2(e.contains("nan.json: params.incidence.k1: nan is not allowed: must be 0..4"), qPrintable(e));
    QVERIFY(!std::filesystem::exists(path));
    p.params = builtInPreset("defaults").params;
    p.params.blur.largeKernel.assign(32, 0.0);
    p.params.noise.sigma = 300;
    e = errorOf([&] { savePreset(p, path); });
    QVERIFY2(e.contains("params.blur.largeKernel: weights sum to 0") &&
                 e.contains("params.noise.sigma: 300 is not allowed: must be 0..255"),
             qPrintable(e));
    // The same messages as the request validation gives for the same request.
    SnapshotRequest r = defaultRequest();
    r.params.noise.sigma = 300;
    const std::vector<std::string> req = requestProblems(r);
    QCOMPARE(req.size(), std::size_t(1));
    QVERIFY(e.contains(QString::fromStdString(req[0].substr(std::string("request: ").size()))));
}

void TestStudy::differencesListTheChangedFields()
{
    SnapshotParams a = builtInPreset("defaults").params, b = a;
    QVERIFY(parameterDifferences(a, b).empty());
    b.blur.noneAboveDeg = 45;
    b.incidence.tlu[4] = 0.5;
    b.farShore.enabled = false;
    b.shadow.smoothKernel = {1.0};
    b.gain.slope = 3; // not an effect parameter: not listed
    const auto d = parameterDifferences(a, b);
    QCOMPARE(d.size(), std::size_t(4));
    // Request order: shadow, incidence, farShore, blur.
    QCOMPARE(d[0].field, std::string("params.shadow.smoothKernel")); // lengths differ: the whole list
    QCOMPARE(d[0].valueB, std::string("[1.0]"));
    QCOMPARE(d[1].field, std::string("params.incidence.tlu[4]"));
    QCOMPARE(d[1].valueA, Json(a.incidence.tlu[4]).dump());
    QCOMPARE(d[1].valueB, std::string("0.5"));
    QCOMPARE(d[2].field, std::string("params.farShore.enabled"));
    QCOMPARE(d[2].valueA + "/" + d[2].valueB, std::string("true/false"));
    QCOMPARE(d[3].field, std::string("params.blur.noneAboveDeg"));
    QCOMPARE(d[3].valueA + "/" + d[3].valueB, std::string("60.0/45.0"));
}

void TestStudy::hashIsStableAndEffective()
{
    // FNV-1a 64's published test vectors (Fowler/Noll/Vo).
    QCOMPARE(fnv1a64Hex(""), std::string("cbf29ce484222325"));
    QCOMPARE(fnv1a64Hex("a"), std::string("af63dc4c8601ec8c"));
    QCOMPARE(fnv1a64Hex("foobar"), std::string("85944171f73967e8"));
    const SnapshotParams p = builtInPreset("defaults").params;
    const std::string h = effectiveParamsHash(p);
    QCOMPARE(h.size(), std::size_t(16));
    QCOMPARE(h, fnv1a64Hex(effectParamsJson(p).dump()));
    // Every effect field changes it; the gain does not.
    SnapshotParams q = p;
    q.gain.intercept = 20;
    QCOMPARE(effectiveParamsHash(q), h);
    q.noise.threshold = 17;
    QVERIFY(effectiveParamsHash(q) != h);
    q = p;
    q.incidence.tlu.back() = 0.999;
    QVERIFY(effectiveParamsHash(q) != h);
    // "-1 = the mode's value" resolved: the same hash as the values written out.
    const RadarModeTable modes = RadarModeTable::loadDefault();
    const RadarMode& map = modes.mode("map");
    SnapshotParams explicitNoise = p;
    explicitNoise.noise.sigma = map.sigma;
    explicitNoise.noise.threshold = map.threshold >= 0 ? map.threshold : 16.0;
    QCOMPARE(effectiveParamsHash(resolveNoise(p, map)), effectiveParamsHash(explicitNoise));
    QVERIFY(effectiveParamsHash(resolveNoise(p, modes.mode("search"))) != effectiveParamsHash(resolveNoise(p, map)));
}

void TestStudy::summaryHoldsPresetAndHash()
{
    SnapshotRequest r = defaultRequest(128);
    applyPreset(builtInPreset("report 1989"), r);
    SnapshotPipeline pipe(defaultScene());
    const Snapshot s = pipe.run(r);
    const Json j = snapshotSummary(s);
    QCOMPARE(j["preset"].get<std::string>(), std::string("report 1989"));
    QCOMPARE(j["request"]["preset"].get<std::string>(), std::string("report 1989"));
    QCOMPARE(j["effectiveParamsHash"].get<std::string>(), snapshotParamsHash(s));
    // The snapshot's hash is that of its parameters with the noise the mode gave.
    const RadarModeTable modes = RadarModeTable::loadDefault();
    QCOMPARE(snapshotParamsHash(s), effectiveParamsHash(resolveNoise(r.params, modes.mode(r.mode))));
    // A request without a preset writes no "preset" into its request JSON (old files unchanged).
    QVERIFY(!requestToJson(defaultRequest()).contains("preset"));
}

void TestStudy::statisticsByHand()
{
    // 4 x 4: values 0, 10, 255 and a 2 x 2 block of 100; a shadow mask with 3 zeros.
    cv::Mat img(4, 4, CV_8U, cv::Scalar(0));
    img.at<std::uint8_t>(0, 1) = 10;
    img.at<std::uint8_t>(3, 3) = 255;
    img(cv::Rect(0, 2, 2, 2)).setTo(100);
    cv::Mat mask(4, 4, CV_8U, cv::Scalar(1));
    mask.at<std::uint8_t>(0, 0) = mask.at<std::uint8_t>(1, 1) = mask.at<std::uint8_t>(2, 2) = 0;
    const ImageStats s = imageStats(img, mask);
    const double mean = (10.0 + 255.0 + 400.0) / 16.0;
    const double var = (100.0 + 255.0 * 255.0 + 4 * 10000.0) / 16.0 - mean * mean;
    QCOMPARE(s.pixels, 16LL);
    QVERIFY(std::abs(s.mean - mean) < 1e-12);
    QVERIFY(std::abs(s.stdDev - std::sqrt(var)) < 1e-9);
    QCOMPARE(s.histogram[0], std::uint64_t(10));
    QCOMPARE(s.histogram[100], std::uint64_t(4));
    QCOMPARE(s.histogram[255], std::uint64_t(1));
    QCOMPARE(s.saturatedFraction, 1.0 / 16.0);
    QCOMPARE(s.shadowFraction, 3.0 / 16.0);
    QVERIFY(std::isnan(imageStats(img).shadowFraction));
    QVERIFY(!errorOf([] { imageStats(cv::Mat(2, 2, CV_32F, cv::Scalar(0))); }).isEmpty());
    QVERIFY(!errorOf([&] { imageStats(img, cv::Mat(3, 3, CV_8U)); }).isEmpty());
}

void TestStudy::differenceByHand()
{
    cv::Mat a(2, 3, CV_8U, cv::Scalar(100)), b = a.clone();
    b.at<std::uint8_t>(0, 0) = 140; // +40
    b.at<std::uint8_t>(1, 2) = 80;  // -20
    b.at<std::uint8_t>(0, 2) = 101; // +1
    const ImageDifference d = imageDifference(a, b);
    QCOMPARE(d.pixels, 6LL);
    QVERIFY(std::abs(d.rmse - std::sqrt((1600.0 + 400.0 + 1.0) / 6.0)) < 1e-12);
    QCOMPARE(d.maxAbs, 40.0);
    QCOMPARE(d.changedFraction, 3.0 / 6.0);
    QCOMPARE(imageDifference(a, b, 1.0).changedFraction, 2.0 / 6.0); // |d| > 1
    QVERIFY(!errorOf([&] { imageDifference(a, cv::Mat(3, 2, CV_8U)); }).isEmpty());
    // Float against byte works (layers against images).
    cv::Mat af;
    a.convertTo(af, CV_32F);
    QCOMPARE(imageDifference(af, b).maxAbs, 40.0);

    // The colour map: white at 0, pure red at +limit, pure blue at -limit, symmetric.
    const cv::Mat c = differenceImage(a, b); // limit = 40
    QCOMPARE(c.type(), CV_8UC3);
    QCOMPARE(c.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));     // +40: red (BGR)
    QCOMPARE(c.at<cv::Vec3b>(0, 1), cv::Vec3b(255, 255, 255)); // 0: white
    QCOMPARE(c.at<cv::Vec3b>(1, 2), cv::Vec3b(255, 128, 128)); // -20 = -0.5: half blue (255 * 0.5 rounded)
    const cv::Mat c20 = differenceImage(a, b, 20.0);
    QCOMPARE(c20.at<cv::Vec3b>(1, 2), cv::Vec3b(255, 0, 0)); // -20 at limit 20: pure blue
    QCOMPARE(c20.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255)); // +40 saturates at red
    for (double t : {0.1, 0.37, 0.8}) {
        const cv::Vec3b p = divergingColour(t), n = divergingColour(-t);
        QCOMPARE(p[2], n[0]); // the saturated channel
        QCOMPARE(p[0], n[2]);
        QCOMPARE(p[1], n[1]);
    }
}

QTEST_GUILESS_MAIN(TestStudy)
#include "test_study.moc"
