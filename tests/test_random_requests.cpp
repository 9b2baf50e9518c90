// The pipeline soak without the GUI: thousands of random requests (random patch,
// ownship, grid, preset, radar mode and effect parameters drawn across each field's whole range)
// on the default scene and on São Tomé's DTED, through one pipeline per scene so the stage cache
// is exercised too. Every snapshot must have finite layers and an 8-bit image of the grid's size;
// every refusal must be an InputError that names a request field. SARSNAP_SOAK_REQUESTS sets
// the count per scene (default 5000: 10,000 in all).
#include "TestSupport.h"

#include "base/Error.h"
#include "base/Random.h"
#include "base/Units.h"
#include "sar/RequestValidation.h"
#include "sar/SnapshotPipeline.h"
#include "scene/Scene.h"

#include <QElapsedTimer>
#include <QTest>

#include <cmath>
#include <map>

using namespace sarsnap::core;

namespace {

/// Draws a value of a field: mostly inside its range, sometimes its special value or just outside.
double draw(SplitMix64& rng, const RequestField& f)
{
    const double u = rng.uniform();
    if (f.special && u < 0.1) return *f.special;
    double v = f.min + rng.uniform() * (f.max - f.min);
    if (u > 0.97) v = f.max + 1 + rng.uniform() * 10; // outside: must be refused by name
    return f.type == FieldType::Integer ? std::floor(v) : v;
}

SnapshotRequest randomRequest(SplitMix64& rng, const Scene& scene, const std::vector<std::string>& modes)
{
    SnapshotRequest r;
    const auto b = scene.dems().front()->boundsWgs84();
    r.patch.center = {b[1] + (0.1 + 0.8 * rng.uniform()) * (b[3] - b[1]), b[0] + (0.1 + 0.8 * rng.uniform()) * (b[2] - b[0])};
    const double scales[] = {0.65, 1.3, 2.6};
    r.patch.scaleNmi = scales[rng.next() % 3];
    r.patch.grid = 64 + static_cast<int>(rng.next() % 97); // 64..160: many requests, every grid parity
    const double rangeNmi = rng.uniform() < 0.03 ? 40 + rng.uniform() * 5 : rng.uniform() * 40;
    r.patch.ownship.position = pointAtRangeBearingTo(r.patch.center, nmiToM(rangeNmi), rng.uniform() * 360);
    r.patch.ownship.altFt = 300 + rng.uniform() * 45000;
    r.patch.ownship.headingDeg = rng.uniform() * 360;
    r.fidelity = static_cast<Fidelity>(rng.next() % 4);
    applyFidelity(r.fidelity, r.params);
    r.mode = modes[rng.next() % modes.size()];
    r.seed = rng.next() >> 11; // a JSON number holds seeds up to 2^53 exactly (the seed field's range)
    SnapshotParams& p = r.params;
    auto pick = [&](const char* field, auto& target, double chance = 0.3) {
        if (rng.uniform() < chance) target = static_cast<std::decay_t<decltype(target)>>(draw(rng, requestField(field)));
    };
    pick("params.incidence.k1", p.incidence.k1);
    pick("params.incidence.k2", p.incidence.k2);
    pick("params.brightening.stepM", p.brightening.stepM);
    pick("params.brightening.pixels", p.brightening.pixels);
    pick("params.brightening.shift", p.brightening.shift);
    pick("params.farShore.waterThreshold", p.farShore.waterThreshold);
    pick("params.farShore.pixels", p.farShore.pixels);
    pick("params.farShore.shift", p.farShore.shift);
    pick("params.blur.narrowBelowDeg", p.blur.narrowBelowDeg);
    pick("params.blur.noneAboveDeg", p.blur.noneAboveDeg);
    pick("params.noise.sigma", p.noise.sigma);
    pick("params.noise.threshold", p.noise.threshold);
    pick("params.gain.slope", p.gain.slope);
    pick("params.gain.intercept", p.gain.intercept);
    pick("params.shadow.kFactor", p.shadow.kFactor, 0.1);
    pick("params.shadow.raySamplesPerPost", p.shadow.raySamplesPerPost, 0.05);
    if (rng.uniform() < 0.1) p.shadow.curvature = !p.shadow.curvature;
    if (rng.uniform() < 0.1) p.incidence.collimated = true;
    if (rng.uniform() < 0.1) { // a random TLU
        p.incidence.tlu.resize(2 + rng.next() % 40);
        for (double& t : p.incidence.tlu) t = rng.uniform() * 4;
    }
    if (rng.uniform() < 0.1) { // a random small-blur kernel, rows x cols up to 9 x 15
        p.blur.smallRows = 1 + static_cast<int>(rng.next() % 9);
        p.blur.smallCols = 1 + static_cast<int>(rng.next() % 15);
        p.blur.smallKernel.resize(static_cast<std::size_t>(p.blur.smallRows) * p.blur.smallCols);
        for (double& k : p.blur.smallKernel) k = rng.uniform();
    }
    return r;
}

bool allFinite(const cv::Mat& m)
{
    if (m.empty()) return true;
    cv::Mat f;
    m.convertTo(f, CV_64F);
    return cv::checkRange(f);
}

void soak(const std::shared_ptr<Scene>& scene, std::uint64_t seed)
{
    const int n = qEnvironmentVariableIsSet("SARSNAP_SOAK_REQUESTS") ? qEnvironmentVariableIntValue("SARSNAP_SOAK_REQUESTS") : 5000;
    std::vector<std::string> modes;
    const RadarModeTable table = RadarModeTable::loadDefault();
    for (const auto& [name, m] : table.modes()) modes.push_back(name);
    SplitMix64 rng(seed);
    SnapshotPipeline pipe(scene);
    std::map<std::string, int> refusedBy;
    int ok = 0;
    QElapsedTimer t;
    t.start();
    for (int i = 0; i < n; ++i) {
        const SnapshotRequest r = randomRequest(rng, *scene, modes);
        try {
            const Snapshot s = pipe.run(r);
            QVERIFY2(s.image.type() == CV_8U && s.image.rows == r.patch.grid && s.image.cols == r.patch.grid,
                     qPrintable(QString::number(i)));
            for (const cv::Mat* m : {&s.planView->elevation, &s.planView->height, &s.planView->reflectivity, &s.incidence->iDotN,
                                     &s.incidence->image, &s.prenoise, &s.noisy})
                QVERIFY2(allFinite(*m),
                         qPrintable(
                             QString("request %1: a layer is not finite: %2").arg(i).arg(QString::fromStdString(requestToJson(r).dump()))));
            ++ok;
        } catch (const InputError& e) {
            const std::string m = e.what();
            // A clear refusal names the request field (or the patch lying off the DEM).
            QVERIFY2(m.rfind("request: ", 0) == 0, m.c_str());
            refusedBy[m.substr(9, m.find(':', 9) - 9)]++;
        }
    }
    QString why;
    for (const auto& [field, count] : refusedBy) why += QString(" %1 x%2").arg(QString::fromStdString(field)).arg(count);
    qInfo("%s: %d requests in %.1f s: %d snapshots, refused:%s", scene->name().c_str(), n, t.elapsed() / 1000.0, ok, qPrintable(why));
    QVERIFY2(ok > n / 4, "most random requests should run"); // the generator must exercise the pipeline
}

} // namespace

class TestRandomRequests : public QObject {
    Q_OBJECT
private slots:
    void defaultScene() { soak(Scene::load(SceneRef{"default", "", {}}), 20261213); }
    void saoTome()
    {
        SARSNAP_REQUIRE_DATA("sao_tome/n00_e006_3arc_v2.dt1");
        soak(Scene::fromFiles((dataDir_ + "/sao_tome/n00_e006_3arc_v2.dt1").toStdString(), {}), 7);
    }
};

SARSNAP_TEST_MAIN(TestRandomRequests, QCoreApplication)
#include "test_random_requests.moc"
