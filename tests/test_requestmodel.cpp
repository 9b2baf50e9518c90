// The request model, history model, labels and map painter without a window (offscreen): every
// rule applied once through sim_core's request validation, refusals that leave the request as
// it was and name the limit, the history's grouping and de-duplication, the scene reference in
// settings, the cost estimate and the map painter on a plain QImage. Expected values are typed
// or come from independent sources (GeographicLib directly, the radar mode file's numbers).
#include "FileDialogs.h"
#include "Labels.h"
#include "MapPainter.h"
#include "panels/HistoryModel.h"
#include "RequestModel.h"
#include "sar/RadarModes.h"
#include "sar/SnapshotPipeline.h"
#include "scene/Scene.h"
#include "BackgroundJobs.h"
#include "scene/DefaultScene.h"
#include "SnapshotController.h"
#include "TestSupport.h"

#include <GeographicLib/Geodesic.hpp>

#include <algorithm>

#include <QFile>
#include <QPainter>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTest>

using namespace sarsnap;

namespace {

/// Ownship at the equator on the prime meridian, patch 10 nmi due north.
core::SnapshotRequest equatorRequest()
{
    core::SnapshotRequest r;
    r.patch.ownship.position = {0.0, 0.0};
    r.patch.ownship.altFt = 20000;
    r.patch.ownship.headingDeg = 90;
    r.patch.center = {10 * 1852.0 / 110574.3, 0.0}; // about 10 nmi north (1 deg of latitude at the equator is 110574 m)
    r.patch.scaleNmi = 1.3;
    r.patch.grid = 256;
    return r;
}

std::shared_ptr<const core::Snapshot> fakeSnapshot(const core::SnapshotRequest& r, int fill)
{
    auto s = std::make_shared<core::Snapshot>();
    s->request = r;
    s->geometry = std::make_shared<core::PatchGeometry>(r.patch, r.limits);
    s->image = cv::Mat(64, 64, CV_8U, cv::Scalar(fill));
    s->sigma = r.params.noise.sigma < 0 ? 10 : r.params.noise.sigma;
    return s;
}

} // namespace

class TestRequestModel : public QObject {
    Q_OBJECT
private slots:
    void rangeOverLimitRefusedAndValueStays();
    void rangeBearingPlacesPatchOnTheGeodesic();
    void noiseSigmaRangeFromTheCore();
    void gridScaleAndModeChoices();
    void ownshipAboveTerrain();
    void sceneDefaultsBreakingARuleDoNotBlockEdits();
    void valuesInUseFromTheMode();
    void historyGroupsVariantsAndDropsDuplicates();
    void sceneRefJsonKeepsFeatures();
    void sessionSuffix();
    void estimateFromBench();
    void estimateTableIsTheBench();
    void newestRequestWinsInTheResultGap();
    void labelsReadable();
    void mapPainterPaintsWithoutAWidget();
};

void TestRequestModel::rangeOverLimitRefusedAndValueStays()
{
    app::RequestModel m;
    m.setScene(nullptr, {"default", "", {}}, equatorRequest());
    const core::LatLon before = m.request().patch.center;
    QSignalSpy refused(&m, &app::RequestModel::refused);
    QSignalSpy accepted(&m, &app::RequestModel::accepted);
    QVERIFY(!m.setRangeBearing(41.0, 45.0));
    QCOMPARE(refused.count(), 1);
    QCOMPARE(accepted.count(), 0);
    const QString why = refused.first().first().toString();
    QVERIFY2(why.contains("40 nmi") && why.contains("41"), qPrintable(why));
    QCOMPARE(m.request().patch.center.latDeg, before.latDeg); // not moved, not clamped
    QCOMPARE(m.request().patch.center.lonDeg, before.lonDeg);
    // The same rule for a map click and for the ownship dragged away from the patch.
    QVERIFY(!m.setPatchCentre({0.0, 0.7}));      // 0.7 deg of longitude at the equator: 42 nmi
    QVERIFY(!m.setOwnshipPosition({-0.6, 0.0})); // 46 nmi south of the patch
    QCOMPARE(refused.count(), 3);
    QCOMPARE(m.request().patch.ownship.position.latDeg, 0.0);
}

void TestRequestModel::rangeBearingPlacesPatchOnTheGeodesic()
{
    app::RequestModel m;
    m.setScene(nullptr, {"default", "", {}}, equatorRequest());
    QVERIFY(m.setRangeBearing(40.0, 90.0)); // exactly at the limit is allowed
    double s12 = 0, azi1 = 0, azi2 = 0;
    const auto& p = m.request().patch;
    GeographicLib::Geodesic::WGS84().Inverse(0.0, 0.0, p.center.latDeg, p.center.lonDeg, s12, azi1, azi2);
    QVERIFY(std::abs(s12 - 40 * 1852.0) < 1e-3);
    QVERIFY(std::abs(azi1 - 90.0) < 1e-9);
    // On the equator due east: 74080 m over a = 6378137 m is 0.66547 degrees of longitude.
    QVERIFY(std::abs(p.center.lonDeg - 0.665472) < 1e-5);
    QVERIFY(std::abs(m.rangeNmi() - 40.0) < 1e-6);
    QVERIFY(std::abs(m.bearingDeg() - 90.0) < 1e-6);
}

void TestRequestModel::noiseSigmaRangeFromTheCore()
{
    app::RequestModel m;
    m.setScene(nullptr, {"default", "", {}}, equatorRequest());
    QSignalSpy refused(&m, &app::RequestModel::refused);
    QVERIFY(!m.setNoise(300.0, std::nullopt));
    const QString why = refused.first().first().toString();
    QVERIFY2(why.contains("0..255") && why.contains("300") && why.contains("params.noise.sigma"), qPrintable(why));
    QCOMPARE(m.request().params.noise.sigma, -1.0);
    QVERIFY(!m.setNoise(-0.5, std::nullopt));
    QVERIFY(m.setNoise(25.0, 40.0));
    QCOMPARE(m.request().params.noise.sigma, 25.0);
    QCOMPARE(m.request().params.noise.threshold, 40.0);
    QVERIFY(m.setNoise(std::nullopt, std::nullopt)); // back to the mode's values
    QCOMPARE(m.request().params.noise.sigma, -1.0);
    QVERIFY(m.sigmaFromMode());
    QVERIFY(!m.setGain(0.0, 0.0)); // slope 0.01..64
    QVERIFY(m.setGain(2.0, -40.0));
    QVERIFY(!m.setSeed(0) || m.request().seed == 0);
}

void TestRequestModel::gridScaleAndModeChoices()
{
    app::RequestModel m;
    const core::RadarModeTable modes = core::RadarModeTable::loadDefault();
    m.setModeTable(&modes);
    m.setScene(nullptr, {"default", "", {}}, equatorRequest());
    QSignalSpy refused(&m, &app::RequestModel::refused);
    QVERIFY(!m.setGrid(8192));
    QVERIFY2(refused.last().first().toString().contains("4096"), qPrintable(refused.last().first().toString()));
    QVERIFY(!m.setGrid(32));
    QCOMPARE(m.request().patch.grid, 256);
    QVERIFY(m.setGrid(1024));
    QVERIFY(!m.setScale(20.0));
    QVERIFY2(refused.last().first().toString().contains("10"), qPrintable(refused.last().first().toString()));
    QVERIFY(m.setScale(2.6));
    QVERIFY(!m.setMode("bogus"));
    QCOMPARE(m.request().mode, std::string("map"));
    QVERIFY(m.setMode("search"));
    QVERIFY(!m.setAltitude(0.5)); // 1..100000 ft
    QVERIFY(m.setFidelity(core::Fidelity::Reference));
    QCOMPARE(core::requestToJson(m.request())["fidelity"].get<std::string>(), std::string("reference"));
}

void TestRequestModel::ownshipAboveTerrain()
{
    // A 500 m plateau: the ownship at 1000 ft (305 m) is below it, at 2000 ft (610 m) above.
    const std::string dir = test::tempDir("plateau");
    const double gt[6] = {-0.5, 0.01, 0, 0.5, 0, -0.01};
    test::writeRaster(dir + "/plateau.tif", 100, 100, gt, 4326, std::vector<float>(100 * 100, 500.0f));
    auto scene = core::Scene::fromFiles(dir + "/plateau.tif", {});
    core::SnapshotRequest r = equatorRequest();
    r.patch.ownship.altFt = 3000;
    app::RequestModel m;
    m.setScene(scene, {"", dir + "/plateau.tif", {}}, r);
    QSignalSpy refused(&m, &app::RequestModel::refused);
    QVERIFY(!m.setAltitude(1000));
    const QString why = refused.first().first().toString();
    QVERIFY2(why.contains("ownship.altFt") && why.contains("500"), qPrintable(why));
    QCOMPARE(m.request().patch.ownship.altFt, 3000.0);
    QVERIFY(m.setAltitude(2000));
}

void TestRequestModel::sceneDefaultsBreakingARuleDoNotBlockEdits()
{
    core::SnapshotRequest r = equatorRequest();
    r.patch.center = {45 * 1852.0 / 110574.3, 0.0}; // 45 nmi: over the limit
    app::RequestModel m;
    QSignalSpy refused(&m, &app::RequestModel::refused);
    m.setScene(nullptr, {"default", "", {}}, r);
    QCOMPARE(refused.count(), 1);       // told at once
    QVERIFY(m.setAltitude(25000));      // an edit that leaves the problem as it is
    QVERIFY(m.setRangeBearing(20, 0));  // and one that fixes it
    QVERIFY(!m.setRangeBearing(45, 0)); // once fixed, it cannot come back
}

void TestRequestModel::valuesInUseFromTheMode()
{
    // resources/radar_modes.json: map sigma 10, search 16, no threshold (the pipeline's 16).
    app::RequestModel m;
    const core::RadarModeTable modes = core::RadarModeTable::loadDefault();
    m.setModeTable(&modes);
    m.setScene(nullptr, {"default", "", {}}, equatorRequest());
    QCOMPARE(m.sigmaInUse(), 10.0);
    QCOMPARE(m.thresholdInUse(), 16.0);
    QVERIFY(m.setMode("search"));
    QCOMPARE(m.sigmaInUse(), 16.0);
    QVERIFY(m.setNoise(3.0, std::nullopt));
    QCOMPARE(m.sigmaInUse(), 3.0);
    QVERIFY(!m.sigmaFromMode());
    QVERIFY(m.thresholdFromMode());
}

void TestRequestModel::historyGroupsVariantsAndDropsDuplicates()
{
    app::HistoryModel h;
    const QDateTime t0(QDate(2024, 5, 1), QTime(14, 3, 22));
    core::SnapshotRequest a = equatorRequest();
    auto p1 = h.add(fakeSnapshot(a, 10), t0);
    QVERIFY(p1.added);
    QCOMPARE(h.rowCount(), 1);
    // The identical request (the gain is display only) adds nothing.
    core::SnapshotRequest same = a;
    same.params.gain = {2.0, -30};
    auto p2 = h.add(fakeSnapshot(same, 10), t0.addSecs(5));
    QVERIFY(!p2.added);
    QCOMPARE(h.rowCount(), 1);
    QCOMPARE(static_cast<int>(h.entry(0).variants.size()), 1);
    // A noise variant goes under its geometry.
    core::SnapshotRequest noisy = a;
    noisy.params.noise.sigma = 25;
    auto p3 = h.add(fakeSnapshot(noisy, 20), t0.addSecs(10));
    QVERIFY(p3.added);
    QCOMPARE(h.rowCount(), 1);
    QCOMPARE(h.data(h.index(0), app::HistoryModel::VariantCountRole).toInt(), 2);
    QVERIFY(h.variantLabel(0, 0) != h.variantLabel(0, 1));
    // Another altitude is another geometry, and its label says so.
    core::SnapshotRequest high = a;
    high.patch.ownship.altFt = 35000;
    h.add(fakeSnapshot(high, 30), t0.addSecs(20));
    QCOMPARE(h.rowCount(), 2);
    const QString l0 = h.data(h.index(0), Qt::DisplayRole).toString(), l1 = h.data(h.index(1), Qt::DisplayRole).toString();
    QVERIFY2(l0 != l1, qPrintable(l0));
    QVERIFY2(l0.contains("20,000 ft") && l1.contains("35,000 ft"), qPrintable(l0 + " | " + l1));
    QVERIFY2(l0.contains("1.3 nmi") && l0.contains("Ground map"), qPrintable(l0));
    QVERIFY2(l0.contains("14:03:22"), qPrintable(l0)); // the time of the first variant
    QCOMPARE(h.find(noisy).row, 0);
    QCOMPARE(h.find(noisy).variant, 1);
    h.clear();
    QCOMPARE(h.rowCount(), 0);
}

void TestRequestModel::sceneRefJsonKeepsFeatures()
{
    const core::SceneRef ref{"", "/data/monaco/N43E007.hgt.zip", {"/data/monaco/monaco.osm.gz", "/data/roads.gpkg"}};
    const auto back = app::sceneRefFromJson(app::sceneRefToJson(ref));
    QVERIFY(back);
    QVERIFY(*back == ref);
    const auto legacy = app::sceneRefFromJson("/data/scene.json");
    QVERIFY(legacy && legacy->manifest == "/data/scene.json");
    QVERIFY(!app::sceneRefFromJson(""));
}

void TestRequestModel::sessionSuffix()
{
    QCOMPARE(app::withJsonSuffix("/tmp/sess1"), QString("/tmp/sess1.json"));
    QCOMPARE(app::withJsonSuffix("/tmp/sess1.JSON"), QString("/tmp/sess1.JSON"));
    QCOMPARE(app::withJsonSuffix("/tmp/a.b"), QString("/tmp/a.b.json"));
}

void TestRequestModel::estimateFromBench()
{
    core::SnapshotRequest r = equatorRequest();
    r.patch.grid = 4096;
    r.fidelity = core::Fidelity::Reference;
    const auto e = app::SnapshotController::benchEstimate(r);
    QVERIFY(std::abs(e.ms - 3483.6) < 1); // the bench (docs/bench/bench_4096_rows.csv), default scene, 20 nmi
    QVERIFY(std::abs(e.bytes - 4096.0 * 4096 * 233) < 1);
    r.patch.grid = 256;
    r.fidelity = core::Fidelity::Default;
    QVERIFY(std::abs(app::SnapshotController::benchEstimate(r).ms - 3.0) < 0.01);
    r.patch.grid = 512; // between the bench's grids
    const double ms = app::SnapshotController::benchEstimate(r).ms;
    QVERIFY(ms > 3.0 && ms < 21.3);

    // Calibrated by this workstation's full runs: the process's first full run (cold) leaves the
    // bench's figure; the next real snapshot at 512 sets the factor to its own time over the
    // bench's; a late-stage re-run (the plan view reused) leaves it; the other presets stay at
    // the bench.
    app::SnapshotController::resetCalibration();
    QCOMPARE(app::SnapshotController::estimate(r).ms, ms);
    auto scene = core::Scene::loadManifest(core::defaultSceneManifest());
    core::SnapshotPipeline pipe(scene);
    r.patch.center = scene->defaults().patchCenter;
    r.patch.ownship = scene->defaults().ownship;
    const core::Snapshot cold = pipe.run(r);
    app::SnapshotController::recordRun(cold);
    QCOMPARE(app::SnapshotController::calibrationFactor(core::Fidelity::Default), 1.0);
    core::SnapshotRequest again = r;
    again.patch.grid = 511; // a new grid: a full run, not the stage cache's
    const core::Snapshot full = pipe.run(again);
    app::SnapshotController::recordRun(full);
    const double factor = full.totalMs / app::SnapshotController::benchEstimate(again).ms;
    QVERIFY2(std::abs(app::SnapshotController::calibrationFactor(core::Fidelity::Default) - factor) < 1e-9 * factor,
             qPrintable(QString::number(app::SnapshotController::calibrationFactor(core::Fidelity::Default))));
    QVERIFY(std::abs(app::SnapshotController::estimate(again).ms - full.totalMs) < 1e-6 * full.totalMs);
    QCOMPARE(app::SnapshotController::calibrationFactor(core::Fidelity::Reference), 1.0);
    core::SnapshotRequest gain = again;
    gain.params.noise.sigma = 20; // a late-stage change: the plan view is reused
    const core::Snapshot rerun = pipe.run(gain);
    QVERIFY(std::any_of(rerun.timings.begin(), rerun.timings.end(),
                        [](const core::StageTiming& t) { return t.stage == "planView" && t.cached; }));
    app::SnapshotController::recordRun(rerun);
    QVERIFY(std::abs(app::SnapshotController::calibrationFactor(core::Fidelity::Default) - factor) < 1e-9 * factor);
    // A second full run moves the factor a quarter of the way, in logarithms.
    core::Snapshot slow = full;
    slow.totalMs = full.totalMs * 16;
    app::SnapshotController::recordRun(slow);
    QVERIFY(std::abs(app::SnapshotController::calibrationFactor(core::Fidelity::Default) - 2 * factor) < 1e-9 * factor);
    app::SnapshotController::resetCalibration();
    // The progress bar names the stage the pipeline reports, every one of them.
    QCOMPARE(app::SnapshotController::stageLabel("planView"), QString("plan view"));
    QCOMPARE(app::SnapshotController::stageLabel("shadows"), QString("shadows"));
    for (const core::StageTiming& t : full.timings)
        QVERIFY2(!app::SnapshotController::stageLabel(t.stage).contains(QRegularExpression("[A-Z]")), t.stage.c_str());
}

void TestRequestModel::newestRequestWinsInTheResultGap()
{
    // The gap between the worker returning and its result being handled on the GUI thread: a
    // request made there must not start at once, drop the finished result and let an older
    // pending request run last (the window would show stale parameters). Made on purpose
    // here: wait for the pool without handling events, then request.
    auto scene = core::Scene::loadManifest(core::defaultSceneManifest());
    app::SnapshotController c;
    QVERIFY(c.setScene(scene).isEmpty());
    core::SnapshotRequest r;
    r.scene.manifest = "default";
    r.patch.center = scene->defaults().patchCenter;
    r.patch.ownship = scene->defaults().ownship;
    r.patch.grid = 128;
    std::vector<std::shared_ptr<const core::Snapshot>> shown;
    connect(&c, &app::SnapshotController::finished, this, [&](auto s) { shown.push_back(s); });
    for (int round = 0; round < 3; ++round) {
        r.seed = 100 + 3 * round;
        c.request(r); // A: runs
        r.seed += 1;
        c.request(r);                         // B: pending behind A
        app::backgroundPool()->waitForDone(); // A has returned; its result is not handled yet
        QVERIFY(c.busy());                    // until its result is handled
        r.seed += 1;
        c.request(r); // C: the newest, in the gap
        QTRY_VERIFY_WITH_TIMEOUT(!c.busy(), 60000);
        QVERIFY(!shown.empty());
        QCOMPARE(shown.back()->request.seed, r.seed);
    }
}

void TestRequestModel::labelsReadable()
{
    QCOMPARE(app::Labels::fidelity(core::Fidelity::Report1989), QString("1989 report"));
    QCOMPARE(app::Labels::mode("map"), QString("Ground map"));
    QCOMPARE(app::Labels::mode("my_mode"), QString("my_mode"));
    QCOMPARE(app::Labels::layer(app::SarLayer::ShadowMask), QString("Shadow mask"));
    QCOMPARE(app::Labels::nmi(0.65), QString("0.65 nmi"));
    QCOMPARE(app::Labels::feet(15000), QString("15,000 ft"));
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    QCOMPARE(app::Labels::nmi(1.3), QString("1,3 nmi")); // the unit is translated by the .ts, not here
    QCOMPARE(app::Labels::feet(15000), QString("15.000 ft"));
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

void TestRequestModel::mapPainterPaintsWithoutAWidget()
{
    // The viewport is a value: origin at the ownship, 4000 px per degree, 400 x 300 px.
    ui::MapViewport v;
    v.lat0 = 0;
    v.lon0 = 0;
    v.zoom = 4000;
    v.size = QSize(400, 300);
    core::SnapshotRequest r = equatorRequest();
    ui::MapPainter painter;
    painter.setRequest(r.patch, 40);
    painter.setBasemapDim(0);
    // Centre on the ownship: it is drawn at the middle of the image.
    v.centre = QPointF(0, 0);
    QImage img(v.size, QImage::Format_RGB32);
    img.fill(Qt::black);
    {
        QPainter p(&img);
        painter.paint(p, v);
    }
    const QColor mid = img.pixelColor(200, 152);
    QVERIFY2(mid.red() > 200 && mid.green() > 180 && mid.blue() < 80, qPrintable(mid.name())); // the yellow aircraft
    // At 4000 px per degree, 111319 m / 4000 = 27.8 m per pixel: the 1 nmi bar is the longest
    // under a quarter of the width (100 px = 2783 m).
    QCOMPARE(painter.scaleBarNmi(v), 1.0);
    // The ownship at the bottom-left corner (30, 270): the scale bar moves out of its way.
    // x: 200 + (0 - cx) 4000 = 30 -> cx = 170 / 4000; y: 150 - (0 - cy) 4000 = 270 -> cy = 120 / 4000.
    v.centre = QPointF(170.0 / 4000, 120.0 / 4000);
    const QRectF bar = painter.scaleBarRect(v);
    QVERIFY(!bar.adjusted(-10, -10, 10, 10).contains(QPointF(30, 270)));
    QVERIFY(bar.bottom() > 250); // still along the bottom (bottom right)
    QImage img2(v.size, QImage::Format_RGB32);
    QPainter p2(&img2);
    painter.paint(p2, v); // paints without a widget at all
}

QTEST_MAIN(TestRequestModel)
void TestRequestModel::estimateTableIsTheBench()
{
    // SnapshotController's table is a copy of the bench's figures (the installed GUI has no bench
    // files): it must be the latest bench, so re-running the bench without updating it fails here.
    const QString dir = qEnvironmentVariable("SARSNAP_RESOURCES") + "/../docs/bench/";
    const char* presets[4] = {"report1989", "fast", "default", "reference"};
    const core::Fidelity fid[4] = {core::Fidelity::Report1989, core::Fidelity::Fast, core::Fidelity::Default, core::Fidelity::Reference};
    int checked = 0;
    for (const QString& name : {QString("bench_rows.csv"), QString("bench_4096_rows.csv")}) {
        QFile f(dir + name);
        QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(f.fileName()));
        const QStringList head = QString::fromUtf8(f.readLine()).trimmed().split(',');
        const int iScene = head.indexOf("scene"), iPreset = head.indexOf("preset"), iGrid = head.indexOf("grid");
        const int iRange = head.indexOf("range_nmi"), iMs = head.indexOf("total_ms"), iBpp = head.indexOf("bytes_per_pixel");
        QVERIFY(iScene >= 0 && iPreset >= 0 && iGrid >= 0 && iRange >= 0 && iMs >= 0 && iBpp >= 0);
        while (!f.atEnd()) {
            const QStringList v = QString::fromUtf8(f.readLine()).trimmed().split(',');
            if (v.size() < head.size() || v[iScene] != "default" || v[iRange] != "20") continue;
            const int k =
                static_cast<int>(std::find(std::begin(presets), std::end(presets), v[iPreset].toStdString()) - std::begin(presets));
            if (k == 4) continue;
            core::SnapshotRequest r = equatorRequest();
            r.patch.grid = v[iGrid].toInt();
            r.fidelity = fid[k];
            const auto e = app::SnapshotController::benchEstimate(r);
            const double ms = v[iMs].toDouble(), bpp = v[iBpp].toDouble();
            // The table keeps a tenth of a millisecond and whole bytes.
            QVERIFY2(std::abs(e.ms - ms) <= 0.051,
                     qPrintable(QString("%1 %2 %3: table %4 ms, bench %5 ms").arg(name, v[iPreset], v[iGrid]).arg(e.ms).arg(ms)));
            QVERIFY2(std::abs(e.bytes / (double(r.patch.grid) * r.patch.grid) - bpp) <= 0.51,
                     qPrintable(QString("%1 %2 %3: table %4 B/px, bench %5")
                                    .arg(name, v[iPreset], v[iGrid])
                                    .arg(e.bytes / (double(r.patch.grid) * r.patch.grid))
                                    .arg(bpp)));
            ++checked;
        }
    }
    QCOMPARE(checked, 12); // four presets at 256, 1024 and 4096
}

#include "test_requestmodel.moc"
