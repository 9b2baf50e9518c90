// The out-the-window view (widgets/PerspectiveView: VTK 9.1 shown in a Qt 6 widget), in a real
// window under Xvfb with Mesa: the grabbed image differs from the bare sky where the terrain is;
// the patch centre and corners project through VTK's camera to where our own camera model puts
// them (within 2 px), also after an orbit, and the patch's near edge is drawn there; the polygon
// budget holds in what VTK draws; the panel rebuilds on a new budget and its button returns the
// camera to the ownship; sarsnap-cli render writes the same view offscreen, and says what it needs
// without a display.
#include "TestSupport.h"

#include "OtwScene.h"
#include "PerspectiveView.h"
#include "RequestModel.h"
#include "panels/PerspectivePanel.h"
#include "patch/TerrainMesh.h"
#include "scene/DefaultScene.h"

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QPushButton>
#include <QSpinBox>
#include <QtTest>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <cmath>

using namespace sarsnap;
using namespace sarsnap::core;

namespace {

SnapshotRequest defaultRequest(const Scene& scene)
{
    SnapshotRequest r;
    r.scene = {"default", "", {}};
    const SceneDefaults& d = scene.defaults();
    r.patch.center = d.patchCenter;
    r.patch.scaleNmi = d.scaleNmi;
    r.patch.grid = d.grid;
    r.patch.ownship = d.ownship;
    return r;
}

/// Display position (pixels from the top-left) of a world point through VTK's own camera.
QPointF vtkProject(vtkRenderer* ren, const std::array<double, 3>& p, int heightPx)
{
    ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
    ren->WorldToDisplay();
    double d[3];
    ren->GetDisplayPoint(d);
    return {d[0], heightPx - d[1]};
}

int differingPixels(const QImage& a, const QImage& b, int threshold = 12)
{
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
            if (std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) + std::abs(p.blue() - q.blue()) > threshold) ++n;
        }
    return n;
}

} // namespace

class TestPerspective : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void rendersTerrainAndProjects();
    void panelBudgetAndOwnship();
    void cliRender();

private:
    std::shared_ptr<Scene> scene_;
};

void TestPerspective::initTestCase()
{
    test::installGdalErrorHandler();
    scene_ = Scene::loadManifest(defaultSceneManifest());
}

void TestPerspective::rendersTerrainAndProjects()
{
    const SnapshotRequest req = defaultRequest(*scene_);
    const PatchGeometry g(req.patch, req.limits);
    auto mesh = std::make_shared<const TerrainMesh>(buildTerrainMesh(*scene_, g, kAvtsPolygonBudget));
    const ui::OtwInputs in = ui::prepareOtw(*scene_, g, mesh);

    ui::PerspectiveView view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setScene(in);
    // The budget holds in what VTK draws: the terrain is the mesh, no more.
    QCOMPARE(view.otwScene().terrainTriangles(), static_cast<long>(mesh->triangles.size()));
    QVERIFY(view.otwScene().terrainTriangles() <= kAvtsPolygonBudget);
    QVERIFY(view.otwScene().buildings() > 500); // the default town

    const QImage shot = view.grabView().convertToFormat(QImage::Format_RGB32);
    view.otwScene().setContentVisible(false);
    const QImage sky = view.grabView().convertToFormat(QImage::Format_RGB32);
    view.otwScene().setContentVisible(true);
    QCOMPARE(shot.size(), sky.size());
    const int w = shot.width(), h = shot.height();
    const double differ = static_cast<double>(differingPixels(shot, sky)) / (w * h);
    qInfo("view %dx%d: %.1f %% of the pixels differ from the bare sky", w, h, 100 * differ);
    // From 15,000 ft looking down at the patch most of the view is ground (and sea).
    // Our own folder: test_mainwindow empties tmp/screenshots when it starts (CTest runs us in parallel).
    const QString shots = QString(SARSNAP_TEST_TMP) + "/screenshots_otw";
    QDir().mkpath(shots);
    QVERIFY(shot.save(shots + "/perspective.png"));
    QVERIFY(differ > 0.5);

    // Projection: VTK's camera against our own model, centre and corners, within 2 px.
    vtkRenderer* ren = view.otwScene().renderer();
    ui::CameraModel model = view.otwScene().ownshipCamera();
    auto check = [&](const char* what) {
        std::vector<std::array<double, 3>> pts = {view.otwScene().patchCentre()};
        for (const auto& c : view.otwScene().patchCorners()) pts.push_back(c);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            double sx = 0, sy = 0;
            QVERIFY(model.project(pts[i], w, h, sx, sy));
            const QPointF v = vtkProject(ren, pts[i], h);
            qInfo("%s point %zu: model (%.2f, %.2f), VTK (%.2f, %.2f)", what, i, sx, sy, v.x(), v.y());
            QVERIFY(std::abs(sx - v.x()) <= 2 && std::abs(sy - v.y()) <= 2);
            QVERIFY(sx >= 0 && sx < w && sy >= 0 && sy < h); // the patch is in view
        }
    };
    check("ownship view");
    // The patch centre is where the model says in the image, and it is not sky there.
    {
        double sx = 0, sy = 0;
        model.project(view.otwScene().patchCentre(), w, h, sx, sy);
        QVERIFY(std::abs(sx - w / 2.0) < 1 && std::abs(sy - h / 2.0) < 1);
        QVERIFY(shot.pixel(int(sx), int(sy)) != sky.pixel(int(sx), int(sy)));
    }
    // The near edge (yellow) is drawn within 2 px of where the model puts its middle.
    {
        const auto corners = view.otwScene().patchCorners();
        const std::array<double, 3> mid{(corners[2][0] + corners[3][0]) / 2, (corners[2][1] + corners[3][1]) / 2,
                                        std::max(corners[2][2], corners[3][2])};
        const auto m3 = view.otwScene().world(mid[0], mid[1], mesh->elevationAt(mid[0], mid[1]) + 4.0);
        double sx = 0, sy = 0;
        QVERIFY(model.project(m3, w, h, sx, sy));
        bool found = false;
        for (int dy = -2; dy <= 2 && !found; ++dy)
            for (int dx = -2; dx <= 2 && !found; ++dx) {
                const QColor c = shot.pixelColor(int(std::lround(sx)) + dx, int(std::lround(sy)) + dy);
                found = c.red() > 200 && c.green() > 170 && c.blue() < 90;
            }
        QVERIFY2(found, qPrintable(QString("no outline pixel near (%1, %2)").arg(sx).arg(sy)));
    }

    // Orbit 30 degrees about the view-up axis through the patch centre, predicted by the model.
    {
        vtkCamera* cam = ren->GetActiveCamera();
        double up[3];
        cam->GetViewUp(up);
        view.orbit(30, 0);
        const double a = 30 * 3.14159265358979323846 / 180;
        const std::array<double, 3> t = model.target;
        std::array<double, 3> v{model.eye[0] - t[0], model.eye[1] - t[1], model.eye[2] - t[2]};
        // Rodrigues' rotation of v about the unit axis `up`.
        const double k[3] = {up[0], up[1], up[2]};
        const double kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
        const double cx = k[1] * v[2] - k[2] * v[1], cy = k[2] * v[0] - k[0] * v[2], cz = k[0] * v[1] - k[1] * v[0];
        model.eye = {t[0] + v[0] * std::cos(a) + cx * std::sin(a) + k[0] * kv * (1 - std::cos(a)),
                     t[1] + v[1] * std::cos(a) + cy * std::sin(a) + k[1] * kv * (1 - std::cos(a)),
                     t[2] + v[2] * std::cos(a) + cz * std::sin(a) + k[2] * kv * (1 - std::cos(a))};
        model.up = {up[0], up[1], up[2]};
        const QImage orbited = view.grabView();
        QVERIFY(!orbited.isNull());
        check("orbited 30 deg");
        view.returnToOwnship();
        double p[3];
        cam->GetPosition(p);
        const auto own = view.otwScene().ownshipCamera().eye;
        QVERIFY(std::hypot(p[0] - own[0], p[1] - own[1], p[2] - own[2]) < 1e-6 * std::hypot(own[0], own[1], own[2]) + 1e-3);
    }
}

void TestPerspective::panelBudgetAndOwnship()
{
    app::RequestModel model;
    const SnapshotRequest req = defaultRequest(*scene_);
    model.setScene(scene_, req.scene, req);
    app::PerspectivePanel panel(&model);
    panel.resize(900, 650);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QTRY_VERIFY_WITH_TIMEOUT(panel.view()->hasScene() && !panel.busy(), 120000);
    QCOMPARE(panel.polygonsBox()->value(), kAvtsPolygonBudget);
    QVERIFY(panel.view()->otwScene().terrainTriangles() <= kAvtsPolygonBudget);
    // The README's picture of the tab (the patch draped with its plan-view materials).
    const QString shots = QString(SARSNAP_TEST_TMP) + "/screenshots_otw";
    QDir().mkpath(shots);
    QVERIFY(panel.grab().save(shots + "/perspective_panel.png"));

    // A new budget from the panel goes into the request and the view is rebuilt under it.
    panel.polygonsBox()->setValue(500);
    QCOMPARE(model.request().polygons, 500);
    QTRY_VERIFY_WITH_TIMEOUT(!panel.busy() && panel.view()->otwScene().mesh() && panel.view()->otwScene().mesh()->budget == 500, 120000);
    QVERIFY(panel.view()->otwScene().terrainTriangles() <= 500);
    QVERIFY(panel.view()->otwScene().terrainTriangles() > 100);
    // The correlation mode is a request field too.
    panel.correlationBox()->setCurrentIndex(1);
    QCOMPARE(model.request().correlation, Correlation::Correlated);

    // Orbit away with the mouse, then the button returns to the ownship.
    ui::PerspectiveView* v = panel.view();
    const auto own = v->otwScene().ownshipCamera().eye;
    QTest::mousePress(v, Qt::LeftButton, {}, QPoint(400, 300));
    QMouseEvent move(QEvent::MouseMove, QPointF(520, 260), v->mapToGlobal(QPointF(520, 260)), Qt::NoButton, Qt::LeftButton, {});
    QCoreApplication::sendEvent(v, &move);
    QTest::mouseRelease(v, Qt::LeftButton, {}, QPoint(520, 260));
    double p[3];
    v->otwScene().renderer()->GetActiveCamera()->GetPosition(p);
    QVERIFY(std::hypot(p[0] - own[0], p[1] - own[1], p[2] - own[2]) > 1000);
    QTest::mouseClick(panel.ownshipButton(), Qt::LeftButton);
    v->otwScene().renderer()->GetActiveCamera()->GetPosition(p);
    QVERIFY(std::hypot(p[0] - own[0], p[1] - own[1], p[2] - own[2]) < 1.0);
}

void TestPerspective::cliRender()
{
    const QString cli = qEnvironmentVariable("SARSNAP_CLI");
    QVERIFY(QFileInfo::exists(cli));
    const QString dir = QString::fromStdString(test::tempDir("cli_render"));
    QProcess p;
    p.start(cli, {"render", "--scene", "default", "--size", "640x400", "--out", dir + "/d_otw.png"});
    QVERIFY(p.waitForFinished(300000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    qInfo("%s", qPrintable(out.trimmed()));
    QVERIFY(out.contains("terrain triangles (budget 4000)"));
    QImage img(dir + "/d_otw.png");
    QCOMPARE(img.size(), QSize(640, 400));
    // Ground below the horizon, sky above: the bottom row is not the sky's colour of the top row.
    const QColor top = img.pixelColor(320, 2), bottom = img.pixelColor(320, 397);
    QVERIFY(std::abs(top.blue() - bottom.blue()) + std::abs(top.red() - bottom.red()) > 40);

    // snapshot takes the two request fields too, and its JSON records them and the mesh.
    QProcess sn;
    sn.start(cli, {"snapshot", "--scene", "default", "--grid", "128", "--correlation", "correlated", "--polygons", "800", "--out",
                   dir + "/corr"});
    QVERIFY(sn.waitForFinished(300000));
    QVERIFY2(sn.exitCode() == 0, sn.readAllStandardError().constData());
    QFile js(dir + "/corr.json");
    QVERIFY(js.open(QIODevice::ReadOnly));
    const QByteArray json = js.readAll();
    QVERIFY(json.contains("\"correlation\": \"correlated\"") || json.contains("\"correlation\":\"correlated\""));
    QVERIFY(json.contains("\"polygons\": 800") || json.contains("\"polygons\":800"));
    QVERIFY(json.contains("\"mesh\""));
    QProcess bad;
    bad.start(cli, {"snapshot", "--scene", "default", "--correlation", "visual", "--out", dir + "/bad"});
    QVERIFY(bad.waitForFinished(300000));
    QCOMPARE(bad.exitCode(), 1);
    QVERIFY(QString::fromUtf8(bad.readAllStandardError()).contains("--correlation"));

    // Without a display: a clear error, a non-zero exit, no file.
    QProcess q;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    q.setProcessEnvironment(env);
    q.start(cli, {"render", "--scene", "default", "--out", dir + "/nodisplay_otw.png"});
    QVERIFY(q.waitForFinished(300000));
    QCOMPARE(q.exitCode(), 1);
    QVERIFY(QString::fromUtf8(q.readAllStandardError()).contains("xvfb-run"));
    QVERIFY(!QFileInfo::exists(dir + "/nodisplay_otw.png"));
    // A bad budget is refused naming the field and the range.
    QProcess r;
    r.start(cli, {"render", "--scene", "default", "--polygons", "2000000", "--out", dir + "/bad_otw.png"});
    QVERIFY(r.waitForFinished(300000));
    QCOMPARE(r.exitCode(), 1);
    QVERIFY(QString::fromUtf8(r.readAllStandardError()).contains("polygons: 2000000 is not allowed: must be 2..1000000 triangles"));
}

QTEST_MAIN(TestPerspective)
#include "test_perspective.moc"
