// One validation of the whole request before any stage (sar/RequestValidation.h): every field of
// the table exists in the request JSON and holds its default in range; a value just outside each
// field's range is refused naming the field, the value and the range; the hand-found
// cases (1e308 sigma, negative k1, empty TLU, a million-pixel kernel at broadside, 1e6 ray samples
// per post) are refused before any stage runs; nothing is clamped silently.
#include "PipelineFixtures.h"
#include "TestSupport.h"

#include "base/Error.h"
#include "sar/RadarModes.h"
#include "sar/RequestValidation.h"
#include "sar/SnapshotPipeline.h"
#include "sar/SnapshotRequest.h"
#include "scene/Scene.h"

#include <QTest>

#include <atomic>
#include <cmath>
#include <limits>

using namespace sarsnap::core;
using sarsnap::test::analyticRequest;

namespace {

/// The JSON pointer of a request field ("params.noise.sigma" -> "/params/noise/sigma"; the patch
/// and ownship groups are written as they are in the request JSON).
nlohmann::json::json_pointer pointerOf(const std::string& field)
{
    std::string p = "/" + field;
    for (char& ch : p)
        if (ch == '.') ch = '/';
    return nlohmann::json::json_pointer(p);
}

/// A request that passes: the default scene's request at 10 nmi.
SnapshotRequest validRequest() { return analyticRequest({47.3, -40.0}, 10, 60, 15000, 1.3, 256); }

bool anyMentions(const std::vector<std::string>& problems, const std::string& what)
{
    for (const auto& p : problems)
        if (p.find(what) != std::string::npos) return true;
    return false;
}

QString joined(const std::vector<std::string>& problems)
{
    QString s;
    for (const auto& p : problems) s += QString::fromStdString(p) + "\n";
    return s;
}

/// Whether the request JSON `j` is refused naming `field`: by the reader (which refuses numbers
/// that are not whole for integer fields, naming the field's last part) or by the validation.
bool refusedNaming(const nlohmann::json& j, const std::string& field)
{
    try {
        return anyMentions(requestProblems(requestFromJson(j, "test.json")), "request: " + field);
    } catch (const InputError& e) {
        return std::string(e.what()).find(field.substr(field.rfind('.') + 1)) != std::string::npos;
    }
}

/// Records what the pipeline reported: a stage that ran reports its name.
class Recorder : public Progress {
public:
    void update(double) const override {}
    bool isCancelRequested() const override { return false; }
    void stage(const char*) const override { ++stages; }
    mutable std::atomic<int> stages{0};
};

} // namespace

class TestRequestValidation : public QObject {
    Q_OBJECT
private slots:
    void tableMatchesTheRequestSchema();
    void presetsAndDefaultsAreValid();
    void eachFieldJustOutsideItsRangeIsRefused();
    void casesFoundByHandAreRefused();
    void kernelsAndTluAreChecked();
    void refusedBeforeAnyStageRuns();
    void everyProblemIsListed();
    void rangesReadAsTheUserSeesThem();
    void misspeltFieldsAreRefused();
};

void TestRequestValidation::tableMatchesTheRequestSchema()
{
    // Every field of the table is a number in the request JSON the CLI and the session file use,
    // and the default request's value is allowed: a typo in the table, or a default outside its
    // own range, fails here.
    const nlohmann::json j = requestToJson(SnapshotRequest{});
    QVERIFY(requestFields().size() >= 30);
    for (const RequestField& r : requestFields()) {
        if (!r.isNumeric()) continue;
        const auto ptr = pointerOf(r.path);
        QVERIFY2(j.contains(ptr), r.path.c_str());
        QVERIFY2(j.at(ptr).is_number(), r.path.c_str());
        QVERIFY2(r.min < r.max, r.path.c_str());
        QVERIFY2(inRange(r, j.at(ptr).get<double>()), r.path.c_str());
    }
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, requestField("params.noise.sigmaa"));
}

void TestRequestValidation::presetsAndDefaultsAreValid()
{
    const RadarModeTable modes = RadarModeTable::loadDefault();
    for (Fidelity f : {Fidelity::Report1989, Fidelity::Fast, Fidelity::Default, Fidelity::Reference}) {
        SnapshotRequest r = validRequest();
        r.fidelity = f;
        applyFidelity(f, r.params);
        const auto problems = requestProblems(r, &modes);
        QVERIFY2(problems.empty(), qPrintable(joined(problems)));
    }
    for (const auto& [name, mode] : modes.modes()) {
        SnapshotRequest r = validRequest();
        r.mode = name;
        QVERIFY2(requestProblems(r, &modes).empty(), name.c_str());
    }
}

void TestRequestValidation::eachFieldJustOutsideItsRangeIsRefused()
{
    // Through the JSON, as a user's request file would say it: max + 1 (or + 0.5 for whole
    // numbers, which is also not whole) and min - 1 where that is not the special value. Each must
    // be refused naming the field; the bounds themselves must not.
    for (const RequestField& r : requestFields()) {
        if (!r.isNumeric()) continue;
        const double outside[] = {
            r.max + ((r.type == FieldType::Integer) ? std::max(1.0, std::abs(r.max) * 1e-9) : std::max(1.0, std::abs(r.max) * 0.01)),
            r.min - ((r.type == FieldType::Integer) ? 1 : std::max(1.0, std::abs(r.min) * 0.01)), 1e308, -1e308};
        for (double v : outside) {
            if (r.special && v == *r.special) continue;
            nlohmann::json j = requestToJson(validRequest());
            j[pointerOf(r.path)] = v;
            QVERIFY2(refusedNaming(j, r.path), qPrintable(QString("%1 = %2 accepted").arg(r.path.c_str()).arg(v)));
        }
        // The bounds themselves are allowed (but where another rule ties the field to the grid).
        for (double v : {r.min, r.max}) {
            if (r.path == "params.shadow.intrapatchGrid" && v > 256) continue; // finer than the grid
            nlohmann::json j = requestToJson(validRequest());
            j[pointerOf(r.path)] = v;
            QVERIFY2(!refusedNaming(j, r.path), qPrintable(QString("%1 = %2 refused").arg(r.path.c_str()).arg(v)));
        }
        if (r.type == FieldType::Integer) {
            nlohmann::json j = requestToJson(validRequest());
            j[pointerOf(r.path)] = r.min + 0.5; // not whole: never truncated silently
            QVERIFY2(refusedNaming(j, r.path), r.path.c_str());
        }
    }
}

void TestRequestValidation::casesFoundByHandAreRefused()
{
    // Values found by hand that must be refused rather than make an image.
    struct Case {
        const char* field;
        std::function<void(SnapshotRequest&)> edit;
    };
    const double huge = 1e308;
    const std::vector<Case> cases = {
        {"params.noise.sigma", [&](SnapshotRequest& r) { r.params.noise.sigma = huge; }},
        {"params.incidence.k1", [](SnapshotRequest& r) { r.params.incidence.k1 = -5; }},
        {"params.incidence.tlu", [](SnapshotRequest& r) { r.params.incidence.tlu = {}; }},
        {"params.incidence.tlu[3]", [&](SnapshotRequest& r) { r.params.incidence.tlu[3] = huge; }},
        {"params.incidence.tlu[0]", [&](SnapshotRequest& r) { r.params.incidence.tlu[0] = -huge; }},
        {"params.blur.largeRows",
         [](SnapshotRequest& r) { // at broadside, where the large kernel is never used
             r.params.blur.largeRows = r.params.blur.largeCols = 1000000;
             r.params.blur.largeKernel.assign(1, 1.0);
         }},
        {"params.blur.largeKernel[5]", [&](SnapshotRequest& r) { r.params.blur.largeKernel[5] = huge; }},
        {"params.gain.slope", [&](SnapshotRequest& r) { r.params.gain.slope = huge; }},
        {"params.gain.intercept", [&](SnapshotRequest& r) { r.params.gain.intercept = -huge; }},
        {"params.shadow.raySamplesPerPost", [](SnapshotRequest& r) { r.params.shadow.raySamplesPerPost = 1e6; }},
        {"params.shadow.raySamplesPerPost", [&](SnapshotRequest& r) { r.params.shadow.raySamplesPerPost = huge; }},
        {"params.planView.supersample", [](SnapshotRequest& r) { r.params.planView.supersample = 16; }},
        {"params.planView.supersample", [](SnapshotRequest& r) { r.params.planView.supersample = 0; }},
        {"params.shadow.intrapatchGrid", [](SnapshotRequest& r) { r.params.shadow.intrapatchGrid = 512; }}, // > grid 256
        {"params.brightening.shift", [](SnapshotRequest& r) { r.params.brightening.shift = 9; }},
        {"params.noise.threshold", [](SnapshotRequest& r) { r.params.noise.threshold = -0.5; }},
        {"params.blur", [](SnapshotRequest& r) { r.params.blur.narrowBelowDeg = 70; }}, // above noneAboveDeg 60
        {"ownship.altFt", [](SnapshotRequest& r) { r.patch.ownship.altFt = std::numeric_limits<double>::quiet_NaN(); }},
        {"range",
         [](SnapshotRequest& r) {
             r = analyticRequest({47.3, -40.0}, 41, 60, 15000, 1.3, 256);
         }},
        {"mode", [](SnapshotRequest& r) { r.mode = "warp"; }},
    };
    const RadarModeTable modes = RadarModeTable::loadDefault();
    for (const Case& c : cases) {
        SnapshotRequest r = validRequest();
        r.patch.ownship.headingDeg = 150; // broadside to the bearing 60: no blur stage runs
        c.edit(r);
        const auto problems = requestProblems(r, &modes);
        QVERIFY2(anyMentions(problems, std::string("request: ") + c.field), qPrintable(QString(c.field) + ":\n" + joined(problems)));
        // Huge values are printed as numbers a person can read, not 300 digits.
        for (const auto& p : problems) QVERIFY2(p.size() < 400, p.c_str());
    }
}

void TestRequestValidation::kernelsAndTluAreChecked()
{
    SnapshotRequest r = validRequest();
    r.params.shadow.smoothRows = 2;
    r.params.shadow.smoothCols = 2; // 4 weights needed, 9 given
    auto p = requestProblems(r);
    QVERIFY2(anyMentions(p, "params.shadow.smoothKernel: needs rows x cols = 2 x 2 = 4 weights, got 9"), qPrintable(joined(p)));
    r = validRequest();
    r.params.blur.smallKernel = {1, -1, 1, -1}; // sums to zero: no normalisation possible
    p = requestProblems(r);
    QVERIFY2(anyMentions(p, "params.blur.smallKernel: weights sum to 0"), qPrintable(joined(p)));
    r = validRequest();
    r.params.blur.smallKernel = {-1, -1, -1, -1}; // a negative sum would invert the image
    QVERIFY(anyMentions(requestProblems(r), "params.blur.smallKernel"));
    r = validRequest();
    r.params.incidence.tlu = {0.5};
    QVERIFY(anyMentions(requestProblems(r), "params.incidence.tlu: has 1 entries; a TLU needs 2..1024"));
    r.params.incidence.tlu = std::vector<double>(1025, 0.5);
    QVERIFY(anyMentions(requestProblems(r), "params.incidence.tlu: has 1025 entries"));
    r.params.incidence.tlu = {0, 4, 0}; // the bounds themselves are allowed
    QVERIFY(requestProblems(r).empty());
    r.params.blur.largeRows = 9;
    r.params.blur.largeCols = 15;
    r.params.blur.largeKernel.assign(9 * 15, 1.0); // the editor's largest kernel
    QVERIFY2(requestProblems(r).empty(), qPrintable(joined(requestProblems(r))));
}

void TestRequestValidation::refusedBeforeAnyStageRuns()
{
    // A bad brightening shift is refused before the plan view and shadows run.
    const auto scene = Scene::load(SceneRef{"default", "", {}});
    SnapshotRequest r;
    r.patch.center = scene->defaults().patchCenter;
    r.patch.ownship = scene->defaults().ownship;
    r.patch.grid = 128;
    r.params.brightening.shift = 12;
    SnapshotPipeline pipe(scene);
    Recorder rec;
    try {
        pipe.run(r, &rec);
        QFAIL("a shift of 12 was accepted");
    } catch (const InputError& e) {
        QVERIFY2(std::string(e.what()).find("params.brightening.shift: 12 is not allowed: must be 0..8") != std::string::npos, e.what());
    }
    QCOMPARE(rec.stages.load(), 0);
    // 1e6 ray samples per post: refused at once instead of running for minutes.
    r.params.brightening.shift = 1;
    r.params.shadow.raySamplesPerPost = 1e6;
    QVERIFY_THROWS_EXCEPTION(InputError, pipe.run(r, &rec));
    QCOMPARE(rec.stages.load(), 0);
    // The same request, valid, runs every stage.
    r.params.shadow.raySamplesPerPost = 1;
    pipe.run(r, &rec);
    QVERIFY(rec.stages.load() >= 5);
}

void TestRequestValidation::everyProblemIsListed()
{
    SnapshotRequest r = validRequest();
    r.params.incidence.k1 = -5;
    r.params.noise.sigma = 1e308;
    r.patch.grid = 5000;
    const auto problems = requestProblems(r);
    QCOMPARE(problems.size(), std::size_t(3));
    try {
        validateRequest(r);
        QFAIL("accepted");
    } catch (const InputError& e) {
        const std::string m = e.what();
        for (const char* f : {"params.incidence.k1", "params.noise.sigma", "patch.grid"}) QVERIFY2(m.find(f) != std::string::npos, f);
    }
}

void TestRequestValidation::rangesReadAsTheUserSeesThem()
{
    QCOMPARE(describeRange(requestField("params.noise.sigma")), std::string("0..255 grey levels, or -1 (the radar mode's value)"));
    QCOMPARE(describeRange(requestField("patch.grid")), std::string("64..4096 px (whole numbers)"));
    SnapshotRequest r = validRequest();
    r.params.noise.sigma = 1e308;
    QCOMPARE(requestProblems(r).front(),
             std::string("request: params.noise.sigma: 1e+308 is not allowed: must be 0..255 grey levels, or -1 (the radar mode's value)"));
    const RequestField& g = requestField("patch.grid");
    QVERIFY(inRange(g, 64) && inRange(g, 4096) && !inRange(g, 63) && !inRange(g, 100.5));
    QVERIFY(!inRange(requestField("params.noise.sigma"), std::numeric_limits<double>::infinity()));
}

void TestRequestValidation::misspeltFieldsAreRefused()
{
    // A typo must be refused, not ignored (the request would run with the default value).
    struct Case {
        const char* json;
        const char* mustSay;
    };
    const Case cases[] = {
        {R"({"params":{"nosie":{"sigma":3}}})", "q.json: params.nosie: unknown field (did you mean 'noise'?)"},
        {R"({"patch":{"grdi":256}})", "q.json: patch.grdi: unknown field (did you mean 'grid'?)"},
        // Two swapped letters are one edit: "seed", not "mode" (found by a new user).
        {R"({"sede":3})", "q.json: sede: unknown field (did you mean 'seed'?)"},
        {R"({"params":{"blur":{"largeKernal":[1]}}})", "params.blur.largeKernal: unknown field (did you mean 'largeKernel'?)"},
        {R"({"ownship":{"altitude":5000}})", "ownship.altitude: unknown field; known here: altFt, headingDeg, lat, lon"},
        {R"({"scene":{"dem":"a.tif","feature":["b.osm"]}})", "scene.feature: unknown field (did you mean 'features'?)"},
        {R"({"sead":3})", "sead: unknown field (did you mean 'seed'?)"},
    };
    for (const Case& c : cases) {
        try {
            requestFromJson(nlohmann::json::parse(c.json), "q.json");
            QFAIL(c.json);
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).find(c.mustSay) != std::string::npos, e.what());
        }
    }
    // Notes are the user's: "comment" and keys starting with "_" are allowed anywhere.
    const SnapshotRequest r =
        requestFromJson(nlohmann::json::parse(R"({"comment":"x","params":{"_why":"y","noise":{"sigma":3}}})"), "q.json");
    QCOMPARE(r.params.noise.sigma, 3.0);
    // Everything requestToJson writes reads back (the session file and --save-request).
    SnapshotRequest full = validRequest();
    full.scene.dem = "a.tif";
    full.scene.features = {"b.osm"};
    QCOMPARE(requestToJson(requestFromJson(requestToJson(full), "round.json")).dump(), requestToJson(full).dump());
}

QTEST_GUILESS_MAIN(TestRequestValidation)
#include "test_request_validation.moc"
