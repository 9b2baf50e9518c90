// The request field table (sar/RequestFields.h) walked field by field: every field round-trips
// the request JSON, a choice outside its names is refused naming the field, the stage cache key
// of a field's stage changes with it while the keys of the stages before it do not, and the
// declared stage is early enough: a warm pipeline that re-runs only from that stage gives the
// same image as a fresh one. (Numeric ranges through the JSON: test_request_validation.)
#include "TestSupport.h"

#include "base/Error.h"
#include "sar/RequestFields.h"
#include "sar/RequestValidation.h"
#include "sar/SnapshotPipeline.h"
#include "scene/DefaultScene.h"
#include "scene/Scene.h"

#include <QTest>

#include <opencv2/core.hpp>

#include <cmath>
#include <map>

using namespace sarsnap::core;

namespace {

/// A valid request on the default scene, small enough to run many times.
SnapshotRequest baseRequest(const Scene& scene)
{
    SnapshotRequest r;
    r.scene.manifest = defaultSceneManifest();
    r.patch.center = scene.defaults().patchCenter;
    r.patch.ownship = scene.defaults().ownship;
    r.patch.grid = 96;
    r.seed = 3;
    return r;
}

/// A valid value other than the current one, for every field type (Text and Object fields by
/// example: a new field of those types needs its example here, or the test fails).
bool changeField(const RequestField& f, SnapshotRequest& r)
{
    const double v = f.isScalar() ? f.number(r) : 0;
    switch (f.type) {
    case FieldType::Boolean: f.setNumber(r, v != 0 ? 0 : 1); return true;
    case FieldType::Choice: f.setNumber(r, std::fmod(v + 1, static_cast<double>(f.choices.size()))); return true;
    case FieldType::Integer:
    case FieldType::Number: {
        // A small step inside the range (a mid-range value would break rules tying fields together,
        // such as the range limit or the intrapatch grid against the grid).
        const double step = f.type == FieldType::Integer ? 1 : std::max(f.step, (f.max - f.min) * 1e-3);
        f.setNumber(r, v + step <= f.max ? v + step : v - step);
        return f.number(r) != v;
    }
    case FieldType::NumberList: {
        Json j = f.toJson(r);
        if (j.empty()) return false;
        j[0] = j[0].get<double>() * 0.5 + 0.01;
        f.fromJson(JsonField(j, "test", f.path), r);
        return true;
    }
    case FieldType::Text:
    case FieldType::Object: break;
    }
    static const std::map<std::string, Json> examples = {
        {"scene", Json{{"dem", "dem.tif"}, {"features", {"a.geojson"}}}},
        {"mode", "search"},
        {"sensors", "sar,ir"},
        {"environment.time", "2026-12-24T03:00Z"},
        {"environment.thermal",
         Json::parse(
             R"({"asphalt": {"albedo": 0.2, "emissivity": 0.95, "conductivityWmK": 0.75, "heatCapacityMJm3K": 1.94, "evaporativeFraction": 0.0}})")},
        {"preset", "report 1989"},
        {"radarModes", Json{{"search", {{"sigma", 11.0}, {"threshold", 20.0}}}}},
    };
    const auto e = examples.find(f.path);
    if (e == examples.end()) return false;
    f.fromJson(JsonField(e->second, "test", f.path), r);
    return true;
}

} // namespace

class TestRequestFields : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void pathsAreUniqueAndDescribed();
    void everyFieldRoundTripsJson();
    void choicesOutsideTheirNamesAreRefused();
    void stageKeysFollowTheDeclaredStage();
    void aWarmPipelineMatchesAFreshOneAfterEachEdit();

private:
    std::shared_ptr<const Scene> scene_;
};

void TestRequestFields::initTestCase() { scene_ = Scene::loadManifest(defaultSceneManifest()); }

void TestRequestFields::pathsAreUniqueAndDescribed()
{
    std::map<std::string, int> seen;
    for (const RequestField& f : requestFields()) {
        QVERIFY2(++seen[f.path] == 1, f.path.c_str());
        QVERIFY2(!f.description.empty(), f.path.c_str());
        QVERIFY2(f.toJson && f.fromJson, f.path.c_str());
        QVERIFY2(f.isScalar() == static_cast<bool>(f.setNumber), f.path.c_str());
        if (f.isNumeric()) QVERIFY2(f.min < f.max && f.step > 0, f.path.c_str());
    }
    // The JSON a default request writes holds every field that is not optional, and nothing else.
    const Json j = requestToJson(SnapshotRequest{});
    std::size_t leaves = 0;
    for (const RequestField& f : requestFields()) {
        if (f.optional) continue;
        QVERIFY2(j.contains(f.pointer()), f.path.c_str());
        ++leaves;
    }
    const Json flat = j.flatten();
    std::size_t flatLeaves = 0;
    for (auto it = flat.begin(); it != flat.end(); ++it) {
        const std::string key = it.key();
        bool underField = false;
        for (const RequestField& f : requestFields())
            if (key == f.pointer().to_string() || key.starts_with(f.pointer().to_string() + "/")) underField = true;
        QVERIFY2(underField, key.c_str());
        ++flatLeaves;
    }
    QVERIFY(leaves >= 60 && flatLeaves >= leaves);
}

void TestRequestFields::everyFieldRoundTripsJson()
{
    for (const RequestField& f : requestFields()) {
        SnapshotRequest r = baseRequest(*scene_);
        const Json before = f.toJson(r);
        QVERIFY2(changeField(f, r), qPrintable(QString("no example value for %1: add one to changeField").arg(f.path.c_str())));
        const Json changed = f.toJson(r);
        QVERIFY2(changed != before, f.path.c_str());
        // Through the text of a request file, as a saved session takes it.
        const Json text = Json::parse(requestToJson(r).dump(2));
        const SnapshotRequest back = requestFromJson(text, "roundtrip.json");
        QVERIFY2(f.toJson(back) == changed,
                 qPrintable(QString("%1: wrote %2, read %3").arg(f.path.c_str(), changed.dump().c_str(), f.toJson(back).dump().c_str())));
        QVERIFY2(requestToJson(back) == requestToJson(r), f.path.c_str());
    }
}

void TestRequestFields::choicesOutsideTheirNamesAreRefused()
{
    int choices = 0;
    for (const RequestField& f : requestFields()) {
        if (f.type != FieldType::Choice) continue;
        ++choices;
        Json j = requestToJson(baseRequest(*scene_));
        j[f.pointer()] = "no-such-" + f.choices.front();
        try {
            requestFromJson(j, "bad.json");
            QFAIL(qPrintable(QString("%1: an unknown name was accepted").arg(f.path.c_str())));
        } catch (const InputError& e) {
            const QString m = e.what();
            QVERIFY2(m.contains(QString::fromStdString(f.path)) && m.contains(QString::fromStdString(f.choices.back())), qPrintable(m));
        }
        // An editor cannot set a value outside the names either.
        SnapshotRequest r = baseRequest(*scene_);
        const double v = f.number(r);
        f.setNumber(r, static_cast<double>(f.choices.size()));
        f.setNumber(r, -1);
        QCOMPARE(f.number(r), v);
    }
    QVERIFY(choices >= 5);
}

void TestRequestFields::stageKeysFollowTheDeclaredStage()
{
    const Stage sarStages[] = {Stage::Geometry,  Stage::TerrainMesh, Stage::PlanView, Stage::Shadows,
                               Stage::Incidence, Stage::Blur,        Stage::Noise};
    for (const RequestField& f : requestFields()) {
        for (Correlation c : {Correlation::HighDensity, Correlation::Correlated}) {
            SnapshotRequest r = baseRequest(*scene_);
            r.correlation = c;
            SnapshotRequest e = r;
            if (!changeField(f, e) || f.path == "correlation") continue;
            for (Stage s : sarStages) {
                const bool differs = stageKey(r, s) != stageKey(e, s);
                // A mesh field reaches the later keys only when the plan view samples the mesh.
                const bool feeds = f.stage <= s && f.stage < Stage::Display &&
                                   (f.stage != Stage::TerrainMesh || c == Correlation::Correlated || s == Stage::TerrainMesh);
                QVERIFY2(differs == feeds,
                         qPrintable(QString("%1 at stage %2 (%3)").arg(f.path.c_str(), stageName(s), correlationName(c))));
            }
        }
    }
}

void TestRequestFields::aWarmPipelineMatchesAFreshOneAfterEachEdit()
{
    // If a field were declared in a stage later than the first one that reads it, the warm
    // pipeline would reuse that stage's stale output and the images would differ.
    const RadarModeTable modes = RadarModeTable::loadDefault();
    const SnapshotRequest base = baseRequest(*scene_);
    SnapshotPipeline warm(scene_);
    int compared = 0;
    for (const RequestField& f : requestFields()) {
        if (f.stage >= Stage::Display || f.path == "scene" || f.path == "mode") continue;
        SnapshotRequest e = base;
        if (!changeField(f, e) || !requestProblems(e, &modes).empty()) continue;
        if (f.path == "radarModes") e.mode = "search"; // the edit applies to the request's mode
        try {
            validateAgainstScene(e.patch, *scene_);
        } catch (const InputError&) {
            continue;
        }
        warm.run(base);
        const Snapshot w = warm.run(e);
        SnapshotPipeline freshPipe(scene_);
        const Snapshot fresh = freshPipe.run(e);
        QVERIFY2(cv::norm(w.image, fresh.image, cv::NORM_INF) == 0, f.path.c_str());
        QVERIFY2(cv::norm(w.noisy, fresh.noisy, cv::NORM_INF) == 0, f.path.c_str());
        ++compared;
    }
    qInfo("%d fields edited on a warm pipeline, each image equal to a fresh run's", compared);
    QVERIFY(compared >= 40);
}

QTEST_GUILESS_MAIN(TestRequestFields)
#include "test_request_fields.moc"
