// Each effect changes the image only where it acts: a far-shore edit only within its
// pixel count behind water-to-land transitions, a brightening edit only beyond leading edges, a
// 1 x N blur kernel edit only along rows within the kernels' reach of an edge of its input, a TLU
// edit only on pixels the shadow leaves lit. The zones are computed here from the plan view's
// layers (not with the stages' own masks), on the default scene and on Monaco (SRTM + OSM: sea,
// harbour, buildings) where ../shared/data is present. Each check is two-sided where the
// arithmetic allows: nothing changes outside the zone, and inside it every pixel whose value
// can change does.
#include "base/Geo.h"
#include "base/Units.h"
#include "sar/SnapshotPipeline.h"
#include "scene/DefaultScene.h"
#include "TestSupport.h"

#include <QFileInfo>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

struct Case {
    std::shared_ptr<const Scene> scene;
    SnapshotRequest request;
};

Case defaultCase()
{
    static std::shared_ptr<const Scene> scene = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest r;
    r.scene.manifest = "default";
    r.patch.center = scene->defaults().patchCenter;
    r.patch.scaleNmi = scene->defaults().scaleNmi;
    r.patch.ownship = scene->defaults().ownship;
    r.patch.grid = 256;
    return {scene, r};
}

/// The output_hashes Monaco request (SRTM + OSM), at 256 px.
Case monacoCase(const QString& data)
{
    static std::shared_ptr<const Scene> scene;
    SceneRef ref{"", (data + "/monaco/N43E007.hgt.zip").toStdString(), {(data + "/monaco/monaco.osm.gz").toStdString()}};
    if (!scene) scene = Scene::load(ref);
    SnapshotRequest r;
    r.scene = ref;
    r.patch.center = {43.737, 7.423};
    r.patch.scaleNmi = 0.65;
    r.patch.grid = 256;
    r.patch.ownship.position = pointAtRangeBearingTo(r.patch.center, nmiToM(12), 0);
    r.patch.ownship.altFt = 8000;
    r.patch.ownship.headingDeg = 60;
    return {scene, r};
}

/// No blur at any squint (so the 8-bit image is the incidence stage's output plus noise).
void noBlur(SnapshotRequest& r)
{
    r.params.blur.narrowBelowDeg = 0;
    r.params.blur.noneAboveDeg = 0;
}

/// Pixels (CV_8U 1) whose |b - a| exceeds tol.
cv::Mat changed(const cv::Mat& a, const cv::Mat& b, double tol)
{
    cv::Mat fa, fb, d;
    a.convertTo(fa, CV_64F);
    b.convertTo(fb, CV_64F);
    cv::absdiff(fa, fb, d);
    cv::Mat m = d > tol;
    return m / 255;
}

/// The report's rule, independently: land pixels up to `pixels` rows beyond (towards row 0, far
/// range) a water pixel whose far neighbour is land, stopping at water. Water: the flag or the
/// pre-shadow reflectivity at most the threshold, or only one of them (`source`).
cv::Mat shoreZone(const PlanView& pv, int threshold, int pixels, WaterSource source = WaterSource::Either)
{
    const int n = pv.water.rows;
    cv::Mat water(n, n, CV_8U);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const bool flag = pv.water.at<std::uint8_t>(r, c) != 0;
            const bool dark = pv.reflectivity.at<float>(r, c) <= threshold + 0.5f;
            water.at<std::uint8_t>(r, c) = source == WaterSource::Flag ? flag : source == WaterSource::Reflectivity ? dark : (flag || dark);
        }
    cv::Mat zone(n, n, CV_8U, cv::Scalar(0));
    for (int c = 0; c < n; ++c)
        for (int r = 1; r < n; ++r) {
            if (!water.at<std::uint8_t>(r, c) || water.at<std::uint8_t>(r - 1, c)) continue;
            for (int k = 1; k <= pixels && r - k >= 0 && !water.at<std::uint8_t>(r - k, c); ++k) zone.at<std::uint8_t>(r - k, c) = 1;
        }
    return zone;
}

/// Pixels up to `pixels` rows beyond (towards far range) a rise of the feature height of at least
/// stepM from one row to the next farther one.
cv::Mat edgeZone(const cv::Mat& height, double stepM, int pixels)
{
    const int n = height.rows;
    cv::Mat zone(n, n, CV_8U, cv::Scalar(0));
    for (int c = 0; c < n; ++c)
        for (int r = 1; r < n; ++r)
            if (height.at<float>(r - 1, c) - height.at<float>(r, c) >= stepM)
                for (int k = 1; k <= pixels && r - k >= 0; ++k) zone.at<std::uint8_t>(r - k, c) = 1;
    return zone;
}

int count(const cv::Mat& m) { return cv::countNonZero(m); }

/// Pixels set in `a` and not in `b`.
cv::Mat minus(const cv::Mat& a, const cv::Mat& b)
{
    cv::Mat nb = 1 - b;
    return a.mul(nb);
}

} // namespace

class TestEffects : public QObject {
    Q_OBJECT
private slots:
    void farShore_data();
    void farShore();
    void farShoreWaterSource_data();
    void farShoreWaterSource();
    void brightening_data();
    void brightening();
    void blurAlongRowsOnly_data();
    void blurAlongRowsOnly();
    void tluChangesLitPixelsOnly_data();
    void tluChangesLitPixelsOnly();

private:
    bool scene(Case& c);
    void addScenes();
};

void TestEffects::addScenes()
{
    QTest::addColumn<QString>("scene");
    QTest::newRow("default") << "default";
    QTest::newRow("monaco") << "monaco";
}

bool TestEffects::scene(Case& c)
{
    QFETCH(QString, scene);
    if (scene == "default") {
        c = defaultCase();
        return true;
    }
    const QString data = sharedDataDir();
    if (data.isEmpty() || !QFileInfo::exists(data + "/monaco/N43E007.hgt.zip")) return false;
    c = monacoCase(data);
    return true;
}

#define SCENE_OR_SKIP(c)                                                                                                                   \
    Case c;                                                                                                                                \
    if (!scene(c)) SARSNAP_SKIP_NO_DATA("monaco/N43E007.hgt.zip");

void TestEffects::farShoreWaterSource_data() { addScenes(); }
void TestEffects::farShoreWaterSource()
{
    // Each water source marks exactly the report's zone computed from its own definition of
    // water (an independent column walk), and the three are not all the same mask.
    SCENE_OR_SKIP(c);
    SnapshotPipeline pipe(c.scene);
    std::map<WaterSource, cv::Mat> masks;
    for (WaterSource s : {WaterSource::Either, WaterSource::Flag, WaterSource::Reflectivity}) {
        SnapshotRequest r = c.request;
        r.params.farShore.pixels = 4;
        // At the report's 0..3 only water is that dark in these scenes and the sources agree; at
        // 60 dark land (asphalt, shadowed slopes' materials) passes the reflectivity test too.
        r.params.farShore.waterThreshold = 60;
        r.params.farShore.waterSource = s;
        const Snapshot snap = pipe.run(r);
        const cv::Mat want = shoreZone(*snap.planView, r.params.farShore.waterThreshold, 4, s);
        const cv::Mat& got = snap.incidence->shoreMask;
        cv::Mat diff;
        cv::bitwise_xor(got != 0, want != 0, diff);
        qInfo("water source %s: %d pixels enhanced, %d differ from the column walk%s", waterSourceName(s).c_str(), count(got), count(diff),
              snap.incidence->farShoreSkipped ? " (stage skipped)" : "");
        QCOMPARE(count(diff), 0);
        masks[s] = got != 0;
        // Round trip of the field through the request JSON.
        QCOMPARE(requestFromJson(requestToJson(r), "round trip").params.farShore.waterSource, s);
    }
    const int flagVsDark = cv::countNonZero(masks[WaterSource::Flag] != masks[WaterSource::Reflectivity]);
    QVERIFY2(flagVsDark > 0, "the flag and the reflectivity test mark the same shore here: the test cannot tell them apart");
}

void TestEffects::farShore_data() { addScenes(); }
void TestEffects::farShore()
{
    SCENE_OR_SKIP(c);
    SnapshotRequest a = c.request;
    noBlur(a);
    a.params.farShore.pixels = 2;
    SnapshotRequest b = a;
    b.params.farShore.pixels = 6;
    SnapshotPipeline pipe(c.scene);
    const Snapshot sa = pipe.run(a);
    const Snapshot sb = pipe.run(b);
    QVERIFY2(sa.planView->anyWater, "the patch needs water for this test");
    const PlanView& pv = *sa.planView;
    const cv::Mat zone6 = shoreZone(pv, a.params.farShore.waterThreshold, 6);
    const cv::Mat zone2 = shoreZone(pv, a.params.farShore.waterThreshold, 2);
    const cv::Mat acts = minus(zone6, zone2); // rows 3..6 behind a transition
    QVERIFY(count(acts) > 50);
    // Nothing changes outside: in the incidence stage's output, and in the 8-bit image.
    const cv::Mat incChange = changed(sa.incidence->image, sb.incidence->image, 1e-4);
    const cv::Mat imgChange = changed(sa.image, sb.image, 0);
    const int outsideInc = count(minus(incChange, acts)), outsideImg = count(minus(imgChange, acts));
    qInfo("far shore 2 -> 6 px: %d pixels in the zone, %d changed in the incidence image (%d outside), %d in the 8-bit image (%d outside)",
          count(acts), count(incChange), outsideInc, count(imgChange), outsideImg);
    QCOMPARE(outsideInc, 0);
    QCOMPARE(outsideImg, 0);
    // Inside, every pixel that can change does (not already 0, not saturated by both).
    int mustChange = 0, missed = 0;
    for (int r = 0; r < acts.rows; ++r)
        for (int col = 0; col < acts.cols; ++col) {
            const float va = sa.incidence->image.at<float>(r, col);
            // Fully lit only: under a partial shadow a saturated value would look unsaturated.
            if (!acts.at<std::uint8_t>(r, col) || sa.shadows->smoothed.at<float>(r, col) < 1.0f || va <= 0.01f || va * 2 >= 255.0f)
                continue;
            ++mustChange;
            missed += !incChange.at<std::uint8_t>(r, col);
        }
    QVERIFY(mustChange > 20);
    QCOMPARE(missed, 0);
    // The pipeline re-ran from incidence on only.
    for (const StageTiming& t : sb.timings)
        if (t.stage == "geometry" || t.stage == "planView" || t.stage == "shadows") QVERIFY2(t.cached, t.stage.c_str());
}

void TestEffects::brightening_data() { addScenes(); }
void TestEffects::brightening()
{
    SCENE_OR_SKIP(c);
    SnapshotRequest a = c.request;
    noBlur(a);
    a.params.farShore.enabled = false; // its gain would otherwise mask a pixel's brightening at 255
    a.params.brightening.pixels = 1;
    SnapshotRequest b = a;
    b.params.brightening.pixels = 4;
    SnapshotPipeline pipe(c.scene);
    const Snapshot sa = pipe.run(a);
    const Snapshot sb = pipe.run(b);
    QVERIFY2(sa.planView->any3d, "the patch needs 3-D features for this test");
    const double step = a.params.brightening.stepM;
    const cv::Mat acts = minus(edgeZone(sa.planView->height, step, 4), edgeZone(sa.planView->height, step, 1));
    QVERIFY(count(acts) > 50);
    const cv::Mat incChange = changed(sa.incidence->image, sb.incidence->image, 1e-4);
    const cv::Mat imgChange = changed(sa.image, sb.image, 0);
    const int outsideInc = count(minus(incChange, acts)), outsideImg = count(minus(imgChange, acts));
    qInfo("brightening 1 -> 4 px: %d pixels beyond leading edges, %d changed in the incidence image (%d outside), %d in the image (%d "
          "outside)",
          count(acts), count(incChange), outsideInc, count(imgChange), outsideImg);
    QCOMPARE(outsideInc, 0);
    QCOMPARE(outsideImg, 0);
    int mustChange = 0, missed = 0;
    const float gain = static_cast<float>(1 << a.params.brightening.shift);
    for (int r = 0; r < acts.rows; ++r)
        for (int col = 0; col < acts.cols; ++col) {
            const float va = sa.incidence->image.at<float>(r, col);
            if (!acts.at<std::uint8_t>(r, col) || sa.shadows->smoothed.at<float>(r, col) < 1.0f || va <= 0.01f || va * gain >= 255.0f)
                continue;
            ++mustChange;
            missed += !incChange.at<std::uint8_t>(r, col);
        }
    QVERIFY(mustChange > 20);
    QCOMPARE(missed, 0);
}

void TestEffects::blurAlongRowsOnly_data() { addScenes(); }
void TestEffects::blurAlongRowsOnly()
{
    SCENE_OR_SKIP(c);
    // The small (1 x N) kernel at every squint; 1 x 4 box against 1 x 6 box.
    SnapshotRequest a = c.request;
    a.params.blur.narrowBelowDeg = 0;
    a.params.blur.noneAboveDeg = 90;
    SnapshotRequest b = a;
    b.params.blur.smallCols = 6;
    b.params.blur.smallKernel.assign(6, 1.0 / 6.0);
    SnapshotPipeline pipe(c.scene);
    const Snapshot sa = pipe.run(a);
    const Snapshot sb = pipe.run(b);
    QCOMPARE(sa.blur, BlurChoice::Small);
    QCOMPARE(sb.blur, BlurChoice::Small);
    // The blur's input (the incidence stage's image) is the same for both.
    const cv::Mat& in = sa.incidence->image;
    QCOMPARE(count(changed(in, sb.incidence->image, 0)), 0);
    // A pixel can change only if its input row is not constant over the kernels' columns: with
    // OpenCV's centred anchor, 1 x 4 reads c-2..c+1 and 1 x 6 reads c-3..c+2 (border replicated,
    // i.e. clamped columns). Rows above and below must not matter.
    const int n = in.rows;
    cv::Mat reach(n, n, CV_8U, cv::Scalar(0)), vertical(n, n, CV_8U, cv::Scalar(0));
    for (int r = 0; r < n; ++r)
        for (int col = 0; col < n; ++col) {
            const float v0 = in.at<float>(r, std::clamp(col - 3, 0, n - 1));
            bool flat = true;
            for (int k = -3; k <= 2 && flat; ++k) flat = in.at<float>(r, std::clamp(col + k, 0, n - 1)) == v0;
            reach.at<std::uint8_t>(r, col) = !flat;
            // Flat along the row but not along the column: a 2-D or vertical kernel would change it.
            if (flat && r > 0 && r < n - 1 && (in.at<float>(r - 1, col) != v0 || in.at<float>(r + 1, col) != v0))
                vertical.at<std::uint8_t>(r, col) = 1;
        }
    const cv::Mat pre = changed(sa.prenoise, sb.prenoise, 1e-3);
    const cv::Mat img = changed(sa.image, sb.image, 0);
    qInfo("blur 1x4 -> 1x6: %d pixels near row edges, %d flat along rows with a vertical edge; %d changed in prenoise "
          "(%d outside), %d in the image (%d outside)",
          count(reach), count(vertical), count(pre), count(minus(pre, reach)), count(img), count(minus(img, reach)));
    QCOMPARE(count(minus(pre, reach)), 0);
    // The change itself is a function of the row alone: (1 x 6 box - 1 x 4 box) correlated along
    // the row with OpenCV's anchor (kernel width / 2). A kernel acting across rows would miss it.
    double worst = 0;
    for (int r = 0; r < n; ++r)
        for (int col = 0; col < n; ++col) {
            double predicted = 0;
            for (int k = 0; k < 6; ++k) predicted += in.at<float>(r, std::clamp(col + k - 3, 0, n - 1)) / 6.0;
            for (int k = 0; k < 4; ++k) predicted -= in.at<float>(r, std::clamp(col + k - 2, 0, n - 1)) / 4.0;
            worst = std::max(worst, std::abs(predicted - (sb.prenoise.at<float>(r, col) - sa.prenoise.at<float>(r, col))));
        }
    qInfo("largest error of the row-only prediction of the change: %.2e grey levels (tolerance 1e-3)", worst);
    QVERIFY(worst < 1e-3);
    QCOMPARE(count(minus(img, reach)), 0);
    QVERIFY(count(pre) > count(reach) / 4); // and the change happens
}

void TestEffects::tluChangesLitPixelsOnly_data() { addScenes(); }
void TestEffects::tluChangesLitPixelsOnly()
{
    SCENE_OR_SKIP(c);
    SnapshotRequest a = c.request;
    noBlur(a);
    SnapshotRequest b = a;
    for (double& v : b.params.incidence.tlu) v *= 0.8; // every entry but TLU(0) = 0 changes
    SnapshotPipeline pipe(c.scene);
    const Snapshot sa = pipe.run(a);
    const Snapshot sb = pipe.run(b);
    const cv::Mat& smooth = sa.shadows->smoothed;
    cv::Mat shadowed = smooth <= 0.0f;
    shadowed /= 255;
    QVERIFY2(count(shadowed) > 100, "the patch needs radar shadow for this test");
    const cv::Mat incChange = changed(sa.incidence->image, sb.incidence->image, 1e-4);
    const cv::Mat imgChange = changed(sa.image, sb.image, 0);
    const int inShadowInc = count(incChange.mul(shadowed)), inShadowImg = count(imgChange.mul(shadowed));
    qInfo("TLU x0.8: %d fully shadowed pixels; %d changed in the incidence image (%d in shadow), %d in the image (%d in shadow)",
          count(shadowed), count(incChange), inShadowInc, count(imgChange), inShadowImg);
    QCOMPARE(inShadowInc, 0);
    QCOMPARE(inShadowImg, 0);
    // Lit pixels with reflectivity and a non-zero TLU value change (unless clipped at 255 both ways).
    int mustChange = 0, missed = 0;
    for (int r = 0; r < smooth.rows; ++r)
        for (int col = 0; col < smooth.cols; ++col) {
            if (smooth.at<float>(r, col) < 1.0f) continue;
            const float va = sa.incidence->image.at<float>(r, col), vb = sb.incidence->image.at<float>(r, col);
            const float ri = sa.planView->reflectivity.at<float>(r, col);
            const double dot = a.params.incidence.k2 * sa.incidence->iDotN.at<float>(r, col);
            if (ri <= 0.5f || dot <= 0.05 || va >= 254.0f || vb >= 254.0f) continue;
            ++mustChange;
            missed += !incChange.at<std::uint8_t>(r, col);
        }
    QVERIFY(mustChange > 1000);
    QCOMPARE(missed, 0);
}

SARSNAP_TEST_MAIN(TestEffects, QCoreApplication)
#include "test_effects.moc"
