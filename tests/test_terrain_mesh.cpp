// The visual database's terrain mesh (patch/TerrainMesh) and the report's correlated vs
// high-density modes: the polygon budget holds; the mesh is a crack-free triangulation of its
// square; its surface, evaluated by descending the bisection tree, equals an independent
// brute-force evaluation on its triangle list; a plane is meshed exactly; the reported error
// against the DEM is what an independent recount gives; in correlated mode the SAR elevation layer
// equals the mesh surface at the pixel centres within 0.01 m and SAR-only features are left out;
// high-density mode is the snapshot as it always was; the request fields are validated.
#include "PipelineFixtures.h"
#include "TestSupport.h"

#include "base/Error.h"
#include "base/JsonUtil.h"
#include "output/SnapshotWriter.h"
#include "patch/TerrainMesh.h"
#include "sar/RequestValidation.h"
#include "sar/SnapshotPipeline.h"
#include "scene/DefaultScene.h"

#include <QFileInfo>
#include <QtTest>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>

using namespace sarsnap;
using namespace sarsnap::core;

namespace {

/// The mesh surface from its triangle list alone: a bucket grid over the square, the triangle that
/// holds the point, barycentric weights on its three vertices. Shares nothing with
/// TerrainMesh::elevationAt (which descends the bisection tree on the post grid).
class BruteSurface {
public:
    explicit BruteSurface(const TerrainMesh& m) : m_(m), half_(m.halfSideM())
    {
        buckets_.resize(kB * kB);
        for (std::size_t t = 0; t < m.triangles.size(); ++t) {
            double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
            for (int k = 0; k < 3; ++k) {
                const auto& v = m.vertices[m.triangles[t][k]];
                x0 = std::min<double>(x0, v[0]);
                x1 = std::max<double>(x1, v[0]);
                y0 = std::min<double>(y0, v[1]);
                y1 = std::max<double>(y1, v[1]);
            }
            for (int j = bucket(y0); j <= bucket(y1); ++j)
                for (int i = bucket(x0); i <= bucket(x1); ++i) buckets_[j * kB + i].push_back(static_cast<int>(t));
        }
    }
    /// NaN when no triangle holds the point.
    double at(double x, double y) const
    {
        for (int t : buckets_[bucket(y) * kB + bucket(x)]) {
            const auto& a = m_.vertices[m_.triangles[t][0]];
            const auto& b = m_.vertices[m_.triangles[t][1]];
            const auto& c = m_.vertices[m_.triangles[t][2]];
            const double det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
            const double wb = ((x - a[0]) * (c[1] - a[1]) - (y - a[1]) * (c[0] - a[0])) / det;
            const double wc = ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])) / det;
            const double wa = 1 - wb - wc;
            constexpr double eps = -1e-6;
            if (wa >= eps && wb >= eps && wc >= eps) return wa * a[2] + wb * b[2] + wc * c[2];
        }
        return std::nan("");
    }

private:
    static constexpr int kB = 256;
    int bucket(double v) const { return std::clamp(static_cast<int>((v + half_) / (2 * half_) * kB), 0, kB - 1); }
    const TerrainMesh& m_;
    double half_;
    std::vector<std::vector<int>> buckets_;
};

std::shared_ptr<Scene> hillScene(const std::string& dir, double lat, double lon)
{
    // Rolling hills of several wavelengths over +-0.6 degrees at 3": a terrain to decimate.
    const std::string dem = test::writeDemFunction(dir + "/hills.tif", lat, lon, 0.6, 1.0 / 1200, [&](double la, double lo) {
        const double a = (la - lat) * 111e3, b = (lo - lon) * 111e3;
        return 300 + 200 * std::sin(a / 7000) * std::cos(b / 5000) + 40 * std::sin((a + 2 * b) / 900) + 8 * std::cos(b / 230);
    });
    return Scene::fromFiles(dem, {});
}

SnapshotRequest defaultRequest(const Scene& scene, int grid)
{
    SnapshotRequest r;
    r.scene = {"default", "", {}};
    const SceneDefaults& d = scene.defaults();
    r.patch.center = d.patchCenter;
    r.patch.scaleNmi = d.scaleNmi;
    r.patch.grid = grid;
    r.patch.ownship = d.ownship;
    return r;
}

} // namespace

class TestTerrainMesh : public QObject {
    Q_OBJECT
private slots:
    void budgetHoldsAndMeshIsCrackFree();
    void surfaceMatchesBruteForce();
    void planeIsExact();
    void correlatedElevationIsTheMesh();
    void highDensityIsUnchanged();
    void sarOnlyFeaturesLeftOutWhenCorrelated();
    void requestFields();
};

void TestTerrainMesh::budgetHoldsAndMeshIsCrackFree()
{
    const std::string dir = test::tempDir("mesh_budget");
    const auto scene = hillScene(dir, 10.0, 20.0);
    const auto req = test::analyticRequest({10.0, 20.0}, 12, 30, 12000, 2.6, 256);
    const PatchGeometry g(req.patch);
    double lastMax = 1e300;
    for (int budget : {2, 100, 4000, 50000, 1000000}) {
        const auto t0 = std::chrono::steady_clock::now();
        const TerrainMesh m = buildTerrainMesh(*scene, g, budget);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        qInfo("budget %7d: %7zu triangles, %7zu vertices, error max %.3f m RMS %.3f m (patch %.3f / %.3f m), built in %.0f ms", budget,
              m.triangles.size(), m.vertices.size(), m.maxErrorM, m.rmsErrorM, m.patchMaxErrorM, m.patchRmsErrorM, ms);
        QVERIFY2(static_cast<long>(m.triangles.size()) <= budget, qPrintable(QString("budget %1 exceeded").arg(budget)));
        QVERIFY(m.triangles.size() >= 2);
        // More triangles never fit the DEM worse (the threshold only falls).
        QVERIFY(m.maxErrorM <= lastMax + 1e-9);
        lastMax = m.maxErrorM;

        // A triangulation of the square without cracks: every triangle counter-clockwise, areas
        // summing to the square, every edge inside the square shared by exactly two triangles and
        // every edge on its rim by one (a T-junction would leave an edge used once inside).
        const double half = m.halfSideM();
        double area = 0;
        std::map<std::pair<int, int>, int> edges;
        for (const auto& t : m.triangles) {
            const auto& a = m.vertices[t[0]];
            const auto& b = m.vertices[t[1]];
            const auto& c = m.vertices[t[2]];
            const double twice = (double(b[0]) - a[0]) * (double(c[1]) - a[1]) - (double(b[1]) - a[1]) * (double(c[0]) - a[0]);
            QVERIFY(twice > 0);
            area += twice / 2;
            for (int k = 0; k < 3; ++k) {
                const int p = t[k], q = t[(k + 1) % 3];
                ++edges[{std::min(p, q), std::max(p, q)}];
            }
        }
        QVERIFY(std::abs(area - 4 * half * half) < 1e-6 * 4 * half * half);
        for (const auto& [e, n] : edges) {
            const auto& p = m.vertexPost[e.first];
            const auto& q = m.vertexPost[e.second];
            const int last = m.gridSize - 1;
            const bool rim = (p[0] == q[0] && (p[0] == 0 || p[0] == last)) || (p[1] == q[1] && (p[1] == 0 || p[1] == last));
            QCOMPARE(n, rim ? 1 : 2);
        }
    }
}

void TestTerrainMesh::surfaceMatchesBruteForce()
{
    const std::string dir = test::tempDir("mesh_surface");
    const auto scene = hillScene(dir, -35.0, 140.0);
    const auto req = test::analyticRequest({-35.0, 140.0}, 20, 200, 15000, 1.3, 256);
    const PatchGeometry g(req.patch);
    const TerrainMesh m = buildTerrainMesh(*scene, g, 4000);
    const BruteSurface brute(m);
    // At the vertices the surface is the DEM sample; between them both evaluations agree.
    for (std::size_t i = 0; i < m.vertices.size(); i += 7)
        QVERIFY(std::abs(m.elevationAt(m.vertices[i][0], m.vertices[i][1]) - m.vertices[i][2]) < 1e-3);
    const double half = m.halfSideM();
    double worst = 0;
    for (int k = 0; k < 20000; ++k) {
        // A deterministic scatter over the square.
        const double x = (std::fmod(k * 0.6180339887, 1.0) * 2 - 1) * half * 0.999;
        const double y = (std::fmod(k * 0.7548776662, 1.0) * 2 - 1) * half * 0.999;
        const double b = brute.at(x, y);
        QVERIFY2(std::isfinite(b), "a point of the square lies in no triangle");
        worst = std::max(worst, std::abs(b - m.elevationAt(x, y)));
    }
    qInfo("tree descent vs brute force over 20,000 points: max %.2e m", worst);
    QVERIFY(worst < 1e-3);

    // The reported error against the DEM, recounted at every post with the brute-force surface.
    double maxErr = 0;
    const double h = 0.5 * (m.gridSize - 1);
    for (int r = 0; r < m.gridSize; r += 3)
        for (int c = 0; c < m.gridSize; c += 3) {
            const double x = (c - h) * m.postSpacingM, y = (h - r) * m.postSpacingM;
            maxErr = std::max(maxErr, std::abs(brute.at(x, y) - m.posts[static_cast<std::size_t>(r) * m.gridSize + c]));
        }
    qInfo("reported max error %.3f m, recounted on every third post %.3f m", m.maxErrorM, maxErr);
    QVERIFY(maxErr <= m.maxErrorM + 1e-3);
    QVERIFY(maxErr > 0.5 * m.maxErrorM); // a third of the posts sees most of the worst error on smooth hills
}

void TestTerrainMesh::planeIsExact()
{
    // A tilted plane needs no more than its two triangles: the error stays at the DEM's
    // interpolation and projection level (millimetres), whatever the budget.
    const std::string dir = test::tempDir("mesh_plane");
    const double lat = 45, lon = 5;
    const std::string dem = test::writeDemFunction(dir + "/plane.tif", lat, lon, 0.5, 1.0 / 1200, [&](double la, double lo) {
        return 500 + 0.01 * (la - lat) * 111e3 + 0.02 * (lo - lon) * 78.8e3;
    });
    const auto scene = Scene::fromFiles(dem, {});
    const auto req = test::analyticRequest({lat, lon}, 10, 0, 10000, 1.3, 256);
    const TerrainMesh m = buildTerrainMesh(*scene, PatchGeometry(req.patch), 4000);
    qInfo("plane: %zu triangles, max error %.4f m", m.triangles.size(), m.maxErrorM);
    QVERIFY(m.maxErrorM < 0.05);
}

void TestTerrainMesh::correlatedElevationIsTheMesh()
{
    const auto scene = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest req = defaultRequest(*scene, 256);
    req.correlation = Correlation::Correlated;
    SnapshotPipeline pipeline(scene);
    const Snapshot s = pipeline.run(req);
    QVERIFY(s.mesh);
    QVERIFY(static_cast<int>(s.mesh->triangles.size()) <= req.polygons);
    const BruteSurface brute(*s.mesh);
    const PatchGeometry& g = *s.geometry;
    double worst = 0;
    for (int r = 0; r < g.grid(); ++r)
        for (int c = 0; c < g.grid(); ++c) {
            double x = 0, y = 0;
            g.pixelToXY(r + 0.5, c + 0.5, x, y);
            worst = std::max(worst, std::abs(s.planView->elevation.at<float>(r, c) - brute.at(x, y)));
        }
    qInfo("correlated elevation layer vs the mesh surface at the pixel centres: max %.4f m", worst);
    QVERIFY(worst < 0.01);

    // The snapshot's JSON records the mode, the budget and the mesh the radar saw.
    const Json j = snapshotSummary(s);
    QCOMPARE(QString::fromStdString(j["request"]["correlation"].get<std::string>()), QString("correlated"));
    QCOMPARE(j["request"]["polygons"].get<int>(), 4000);
    QCOMPARE(j["correlation"]["mesh"]["triangles"].get<std::size_t>(), s.mesh->triangles.size());

    // Against the high-density snapshot: the terrain differs by the mesh's error, and so the image.
    SnapshotRequest hd = req;
    hd.correlation = Correlation::HighDensity;
    SnapshotPipeline p2(scene);
    const Snapshot h = p2.run(hd);
    QVERIFY(!h.mesh);
    cv::Mat d;
    cv::absdiff(h.planView->elevation, s.planView->elevation, d);
    double dmax = 0;
    cv::minMaxLoc(d, nullptr, &dmax);
    cv::Mat ia, ib, di;
    h.image.convertTo(ia, CV_32F);
    s.image.convertTo(ib, CV_32F);
    cv::absdiff(ia, ib, di);
    qInfo("high-density vs correlated (4000 polygons): elevation max %.2f m (mesh error in the patch %.2f m at its posts), "
          "image RMS %.2f grey levels",
          dmax, s.mesh->patchMaxErrorM, std::sqrt(cv::mean(di.mul(di))[0]));
    QVERIFY(dmax > 0.1);
    QVERIFY(cv::countNonZero(di) > 0);
}

void TestTerrainMesh::highDensityIsUnchanged()
{
    // The default request and the same request saying "high-density" and a budget make the same
    // bytes (the golden hashes hold the default's against the record; this holds the fields).
    const auto scene = Scene::loadManifest(defaultSceneManifest());
    const SnapshotRequest a = defaultRequest(*scene, 128);
    SnapshotRequest b = a;
    b.correlation = Correlation::HighDensity;
    b.polygons = 123456;
    SnapshotPipeline p1(scene), p2(scene);
    const Snapshot sa = p1.run(a), sb = p2.run(b);
    QCOMPARE(cv::countNonZero(sa.image != sb.image), 0);
    cv::Mat d;
    cv::absdiff(sa.planView->elevation, sb.planView->elevation, d);
    QCOMPARE(cv::countNonZero(d), 0);
}

void TestTerrainMesh::sarOnlyFeaturesLeftOutWhenCorrelated()
{
    const std::string dir = test::tempDir("mesh_saronly");
    const double lat = 0.5, lon = 0.5;
    test::writeDemFunction(dir + "/flat.tif", lat, lon, 0.5, 1.0 / 1200, [](double, double) { return 100.0; });
    test::writeGeoJson(dir + "/visual.geojson",
                       {test::boxFeature(lat - 0.002, lon - 0.006, lat + 0.002, lon - 0.002, R"({"building":"yes","height":"30"})")});
    test::writeGeoJson(dir + "/sar.geojson",
                       {test::boxFeature(lat - 0.002, lon + 0.002, lat + 0.002, lon + 0.006, R"({"building":"yes","height":"20"})")});
    {
        std::ofstream m(dir + "/scene.json");
        m << R"({"name":"sar-only","dems":[{"path":"flat.tif"}],"features":[{"path":"visual.geojson"},{"path":"sar.geojson","sarOnly":true}]})";
    }
    const auto scene = Scene::loadManifest(dir + "/scene.json");
    SnapshotRequest req = test::analyticRequest({lat, lon}, 10, 0, 10000, 1.3, 256);
    SnapshotPipeline p(scene);
    const Snapshot hd = p.run(req);
    req.correlation = Correlation::Correlated;
    const Snapshot co = p.run(req);
    auto heightAt = [](const Snapshot& s, double la, double lo) {
        double r = 0, c = 0;
        s.geometry->latLonToPixel({la, lo}, r, c);
        return s.planView->height.at<float>(static_cast<int>(r), static_cast<int>(c));
    };
    QCOMPARE(heightAt(hd, lat, lon - 0.004), 30.0f);
    QCOMPARE(heightAt(hd, lat, lon + 0.004), 20.0f);
    QCOMPARE(heightAt(co, lat, lon - 0.004), 30.0f);
    QCOMPARE(heightAt(co, lat, lon + 0.004), 0.0f); // SAR-only: not in the visual database
    // Flat terrain: the mesh is the DEM, so the correlated elevation is the same 100 m.
    double lo = 0, hi = 0;
    cv::minMaxLoc(co.planView->elevation, &lo, &hi);
    QVERIFY(std::abs(lo - 100) < 0.01 && std::abs(hi - 100) < 0.01);
}

void TestTerrainMesh::requestFields()
{
    SnapshotRequest r;
    QCOMPARE(r.correlation, Correlation::HighDensity);
    QCOMPARE(r.polygons, kAvtsPolygonBudget);
    r.patch = test::analyticRequest({10, 10}, 10, 0, 10000, 1.3, 256).patch;
    r.correlation = Correlation::Correlated;
    r.polygons = 250000;
    const SnapshotRequest back = requestFromJson(requestToJson(r), "round-trip");
    QCOMPARE(back.correlation, Correlation::Correlated);
    QCOMPARE(back.polygons, 250000);
    QVERIFY(requestProblems(back).empty());

    for (int bad : {1, 0, -5, 1000001}) {
        SnapshotRequest q = r;
        q.polygons = bad;
        const auto problems = requestProblems(q);
        QCOMPARE(problems.size(), std::size_t(1));
        QVERIFY2(QString::fromStdString(problems[0]).contains("polygons") &&
                     QString::fromStdString(problems[0]).contains("2..1000000 triangles"),
                 problems[0].c_str());
    }
    Json j = requestToJson(r);
    j["correlation"] = "visual";
    try {
        requestFromJson(j, "req.json");
        QFAIL("an unknown correlation mode was accepted");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("correlation") && QString(e.what()).contains("high-density"), e.what());
    }
    j = requestToJson(r);
    j["polygons"] = 12.5;
    QVERIFY_THROWS_EXCEPTION(InputError, requestFromJson(j, "req.json"));
    QVERIFY(requestField("polygons").max == kMaxPolygonBudget);
}

QTEST_GUILESS_MAIN(TestTerrainMesh)
#include "test_terrain_mesh.moc"
