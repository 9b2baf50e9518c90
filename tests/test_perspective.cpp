// The out-the-window view (widgets/PerspectiveView: VTK 9.1 rendering in a Qt 6 QOpenGLWidget), in
// a real window under Xvfb with Mesa: the view is hosted by the OpenGL widget; its grabbed frame
// agrees with what sarsnap-cli render (VTK's offscreen window) writes for the same camera and with
// the read-back path in this process; depth order is right (where a ray cast over the mesh says the
// terrain hides the patch outline it is hidden, where it says it is seen it is drawn; buildings
// cover the terrain behind them); the grabbed image differs from the bare sky where the terrain is;
// the patch centre and corners project through VTK's camera to where our own camera model puts
// them (within 2 px), also after an orbit, and the patch's near edge is drawn there; the polygon
// budget holds in what VTK draws; the panel rebuilds on a new budget and its button returns the
// camera to the ownship; sarsnap-cli render writes the same view offscreen, and says what it needs
// without a display.
#include "TestSupport.h"

#include "OtwScene.h"
#include "PerspectiveView.h"
#include "PerspectiveViewGl.h"
#include "RequestModel.h"
#include "panels/PerspectivePanel.h"
#include "patch/TerrainMesh.h"
#include "scene/DefaultScene.h"

#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QPushButton>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QtTest>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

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

/// Mean absolute difference per channel (R, G, B) of two images of one size, grey levels.
std::array<double, 3> meanAbsDiff(const QImage& a0, const QImage& b0)
{
    const QImage a = a0.convertToFormat(QImage::Format_RGB888), b = b0.convertToFormat(QImage::Format_RGB888);
    std::array<double, 3> sum{0, 0, 0};
    for (int y = 0; y < a.height(); ++y) {
        const uchar* pa = a.constScanLine(y);
        const uchar* pb = b.constScanLine(y);
        for (int x = 0; x < 3 * a.width(); ++x) sum[x % 3] += std::abs(int(pa[x]) - int(pb[x]));
    }
    for (double& v : sum) v /= double(a.width()) * a.height();
    return sum;
}

/// The least height (metres) of the straight line from `eye` to `p` above the mesh surface (with
/// the view's curvature drop), over the part of the line from the eye to `upTo` of the way: an
/// oracle for what the terrain hides that does not use OpenGL at all.
double clearanceM(const ui::OtwScene& s, const TerrainMesh& m, const std::array<double, 3>& eye, const std::array<double, 3>& p,
                  double upTo)
{
    double least = 1e300;
    const int steps = 4000;
    const double half = m.halfSideM();
    for (int i = 1; i < steps; ++i) {
        const double t = upTo * i / steps;
        const double x = eye[0] + t * (p[0] - eye[0]), y = eye[1] + t * (p[1] - eye[1]), z = eye[2] + t * (p[2] - eye[2]);
        if (std::abs(x) >= half || std::abs(y) >= half) continue;
        least = std::min(least, z - s.world(x, y, m.elevationAt(x, y))[2]);
    }
    return least;
}

double loadAverage()
{
    std::ifstream f("/proc/loadavg");
    double l = -1;
    f >> l;
    return l;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

} // namespace

class TestPerspective : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void rendersTerrainAndProjects();
    void glAgreesWithOffscreen();
    void depthOrder();
    void readbackFallback();
    void panelBudgetAndOwnship();
    void cliRender();
    void frameRate();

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
    // Under Xvfb with Mesa the OpenGL widget hosts VTK (not the read-back fallback).
    QVERIFY2(view.hosting() == ui::PerspectiveView::Hosting::OpenGLWidget, qPrintable(view.hostingDescription()));
    view.setScene(in);
    QTRY_VERIFY(view.glWidget()->initialised());
    qInfo("%s", qPrintable(view.hostingDescription()));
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

void TestPerspective::glAgreesWithOffscreen()
{
    // The same camera (the ownship's), size and multisampling in three ways: the OpenGL widget's
    // framebuffer, the read-back path in this process, and sarsnap-cli render (another process,
    // VTK's offscreen window). The drape is left out as `--drape none` does.
    const SnapshotRequest req = defaultRequest(*scene_);
    const PatchGeometry g(req.patch, req.limits);
    auto mesh = std::make_shared<const TerrainMesh>(buildTerrainMesh(*scene_, g, kAvtsPolygonBudget));
    const ui::OtwInputs in = ui::prepareOtw(*scene_, g, mesh);
    const QSize size(640, 400);

    ui::PerspectiveView gl(nullptr, ui::PerspectiveView::Hosting::OpenGLWidget);
    gl.resize(size);
    gl.show();
    QVERIFY(QTest::qWaitForWindowExposed(&gl));
    gl.setScene(in);
    gl.setMultiSamples(qEnvironmentVariableIsSet("OTW_SAMPLES") ? qEnvironmentVariableIntValue("OTW_SAMPLES") : 4);
    const QImage a = gl.grabView();
    QCOMPARE(a.size(), size);

    ui::PerspectiveView rb(nullptr, ui::PerspectiveView::Hosting::Readback);
    rb.resize(size);
    rb.show();
    QVERIFY(QTest::qWaitForWindowExposed(&rb));
    rb.setScene(in);
    rb.setMultiSamples(4);
    const QImage b = rb.grabView();
    QCOMPARE(b.size(), size);

    const QString dir = QString::fromStdString(test::tempDir("otw_agree"));
    QProcess p;
    p.start(qEnvironmentVariable("SARSNAP_CLI"),
            {"render", "--scene", "default", "--size", "640x400", "--drape", "none", "--out", dir + "/cli_otw.png"});
    QVERIFY(p.waitForFinished(300000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    const QImage c(dir + "/cli_otw.png");
    QCOMPARE(c.size(), size);

    const QString shots = QString(SARSNAP_TEST_TMP) + "/screenshots_otw";
    QDir().mkpath(shots);
    QVERIFY(a.save(shots + "/gl_widget.png"));
    QVERIFY(b.save(shots + "/readback.png"));
    QVERIFY(c.save(shots + "/cli.png"));

    // The pictures agree: mean absolute difference below 2 grey levels in every channel (the same
    // Mesa and VTK draw them; a missing depth test, wrong texture unit or a black frame gives tens).
    const auto ac = meanAbsDiff(a, c), ab = meanAbsDiff(a, b), bc = meanAbsDiff(b, c);
    qInfo("mean |difference| per channel (R, G, B): widget vs cli %.3f %.3f %.3f; widget vs read-back %.3f %.3f %.3f; "
          "read-back vs cli %.3f %.3f %.3f",
          ac[0], ac[1], ac[2], ab[0], ab[1], ab[2], bc[0], bc[1], bc[2]);
    for (int k = 0; k < 3; ++k) {
        QVERIFY2(ac[k] < 2.0, qPrintable(QString("widget vs cli, channel %1: %2").arg(k).arg(ac[k])));
        QVERIFY2(ab[k] < 2.0, qPrintable(QString("widget vs read-back, channel %1: %2").arg(k).arg(ab[k])));
    }
    // And it is a picture: the ground is not the sky and not black.
    QImage dark(size, QImage::Format_RGB888);
    dark.fill(Qt::black);
    const auto fromBlack = meanAbsDiff(a, dark);
    QVERIFY(fromBlack[0] > 40 && fromBlack[1] > 40 && fromBlack[2] > 40);
}

void TestPerspective::depthOrder()
{
    const SnapshotRequest req = defaultRequest(*scene_);
    const PatchGeometry g(req.patch, req.limits);
    auto mesh = std::make_shared<const TerrainMesh>(buildTerrainMesh(*scene_, g, kAvtsPolygonBudget));
    const ui::OtwInputs in = ui::prepareOtw(*scene_, g, mesh);
    ui::PerspectiveView view(nullptr, ui::PerspectiveView::Hosting::OpenGLWidget);
    view.resize(960, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setScene(in);
    ui::OtwScene& s = view.otwScene();
    // Low over the terrain the hills hide more: 20 degrees down from the ownship's line, as a
    // pilot descending would see it (orbit keeps the patch centre in the middle).
    view.orbit(0, -6);
    const QImage shot = view.grabView().convertToFormat(QImage::Format_RGB32);
    const int w = shot.width(), h = shot.height();
    vtkRenderer* ren = s.renderer();
    double eyeD[3];
    ren->GetActiveCamera()->GetPosition(eyeD);
    const std::array<double, 3> eye{eyeD[0], eyeD[1], eyeD[2]};

    // The patch outline, sampled along its four edges: hidden where the ray cast says the terrain
    // stands 30 m above the line of sight, drawn where the line clears it by 30 m.
    const double ph = 0.5 * mesh->patchSideM;
    const double cx[5] = {-ph, ph, ph, -ph, -ph}, cy[5] = {ph, ph, -ph, -ph, ph};
    int hidden = 0, seen = 0, hiddenOk = 0, seenOk = 0;
    for (int e = 0; e < 4; ++e)
        for (int k = 2; k < 127; k += 3) {
            const double t = k / 128.0;
            const double x = cx[e] + t * (cx[e + 1] - cx[e]), y = cy[e] + t * (cy[e + 1] - cy[e]);
            const auto p = s.world(x, y, mesh->elevationAt(x, y) + 4.0);
            const QPointF sp = vtkProject(ren, p, h);
            if (sp.x() < 3 || sp.y() < 3 || sp.x() > w - 4 || sp.y() > h - 4) continue;
            const double c = clearanceM(s, *mesh, eye, p, 0.97);
            auto isEdge = [&](const QColor& q) {
                return e == 0 ? (q.red() > 170 && q.green() < 100 && q.blue() < 100) : (q.red() > 190 && q.green() > 160 && q.blue() < 100);
            };
            auto near = [&](int r) {
                for (int dy = -r; dy <= r; ++dy)
                    for (int dx = -r; dx <= r; ++dx)
                        if (isEdge(shot.pixelColor(int(std::lround(sp.x())) + dx, int(std::lround(sp.y())) + dy))) return true;
                return false;
            };
            if (c < -30) {
                ++hidden;
                hiddenOk += !near(1);
            } else if (c > 30) {
                ++seen;
                seenOk += near(2);
            }
        }
    qInfo("outline: %d of %d points the ray cast hides are hidden, %d of %d it sees are drawn", hiddenOk, hidden, seenOk, seen);
    const QString shots = QString(SARSNAP_TEST_TMP) + "/screenshots_otw";
    QDir().mkpath(shots);
    QVERIFY(shot.save(shots + "/depth_low.png"));
    QVERIFY2(hidden >= 5 && seen >= 20, "the view should have both hidden and seen outline points");
    QVERIFY(hiddenOk >= 0.95 * hidden);
    QVERIFY(seenOk >= 0.95 * seen);

    // Buildings in front of the terrain: at the middle of each roof the ray cast sees, the frame
    // changes when the buildings are hidden (the roof covered the ground behind it).
    s.setBuildingsVisible(false);
    const QImage bare = view.grabView().convertToFormat(QImage::Format_RGB32);
    s.setBuildingsVisible(true);
    int roofs = 0, covered = 0;
    for (const auto& b : in.buildings) {
        double mx = 0, my = 0;
        for (const auto& q : b.ring) mx += q[0], my += q[1];
        mx /= b.ring.size();
        my /= b.ring.size();
        double area = 0;
        for (std::size_t i = 0; i < b.ring.size(); ++i) {
            const auto& u = b.ring[i];
            const auto& v = b.ring[(i + 1) % b.ring.size()];
            area += u[0] * v[1] - v[0] * u[1];
        }
        if (std::abs(area) / 2 < 3000) continue; // large roofs: several pixels wide from 30 km
        const auto p = s.world(mx, my, b.roofM);
        const QPointF sp = vtkProject(ren, p, h);
        if (sp.x() < 1 || sp.y() < 1 || sp.x() > w - 2 || sp.y() > h - 2) continue;
        if (clearanceM(s, *mesh, eye, p, 0.99) < 5) continue;
        ++roofs;
        // A roof seen from 9 degrees above the horizon at 30 km is a pixel or two tall: any pixel
        // of the 3 x 3 around its middle.
        bool differs = false;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const QPoint q = sp.toPoint() + QPoint(dx, dy);
                const QColor q1 = shot.pixelColor(q), q0 = bare.pixelColor(q);
                differs |= std::abs(q1.red() - q0.red()) + std::abs(q1.green() - q0.green()) + std::abs(q1.blue() - q0.blue()) > 20;
            }
        covered += differs;
    }
    qInfo("buildings: %d of %d large roofs in view cover the terrain behind them", covered, roofs);
    QVERIFY(roofs >= 8);
    QVERIFY(covered >= 0.9 * roofs);
}

void TestPerspective::readbackFallback()
{
    // The fallback (no OpenGL widget) draws the same scene through VTK's offscreen window and says so.
    const SnapshotRequest req = defaultRequest(*scene_);
    const PatchGeometry g(req.patch, req.limits);
    auto mesh = std::make_shared<const TerrainMesh>(buildTerrainMesh(*scene_, g, 500));
    ui::PerspectiveView view(nullptr, ui::PerspectiveView::Hosting::Readback);
    QVERIFY(view.glWidget() == nullptr);
    QVERIFY(view.hostingDescription().contains("read back"));
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setScene(ui::prepareOtw(*scene_, g, mesh));
    const QImage shot = view.grabView();
    QCOMPARE(shot.size(), QSize(400, 300));
    const QColor top = shot.pixelColor(200, 2), bottom = shot.pixelColor(200, 297);
    QVERIFY(std::abs(top.blue() - bottom.blue()) + std::abs(top.red() - bottom.red()) > 40);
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
    // The documentation's picture of the tab (the patch draped with its plan-view materials).
    const QString shots = QString(SARSNAP_TEST_TMP) + "/screenshots_otw";
    QDir().mkpath(shots);
    QTest::qWait(200); // the status line's new height is laid out (a posted layout request)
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

void TestPerspective::frameRate()
{
    // A benchmark, not a check: frames a second orbiting 0.25 degrees a frame at 1280 x 800, the
    // OpenGL widget against the read-back path (render offscreen, read the pixels, paint them) in
    // this process, each drawn to the (Xvfb) screen, and VTK's offscreen window alone (what
    // sarsnap-cli render --bench measures). SARSNAP_OTW_BENCH_FRAMES (default 8),
    // SARSNAP_OTW_BENCH_RUNS (1) and SARSNAP_OTW_BENCH_BUDGETS (4000; e.g. 4000,1000000) set it up.
    const int frames = qEnvironmentVariableIsSet("SARSNAP_OTW_BENCH_FRAMES") ? qEnvironmentVariableIntValue("SARSNAP_OTW_BENCH_FRAMES") : 8;
    const int runs = std::max(1, qEnvironmentVariableIntValue("SARSNAP_OTW_BENCH_RUNS"));
    QStringList budgets = qEnvironmentVariable("SARSNAP_OTW_BENCH_BUDGETS", "4000").split(',');
    const QSize size(1280, 800);
    const SnapshotRequest req = defaultRequest(*scene_);
    const PatchGeometry g(req.patch, req.limits);
    qInfo("| polygons | terrain triangles | MSAA | widget fps | read-back fps | offscreen only fps | load average |");
    for (const QString& bs : budgets) {
        const int budget = bs.toInt();
        auto mesh = std::make_shared<const TerrainMesh>(buildTerrainMesh(*scene_, g, budget));
        const ui::OtwInputs in = ui::prepareOtw(*scene_, g, mesh);
        ui::PerspectiveView gl(nullptr, ui::PerspectiveView::Hosting::OpenGLWidget);
        gl.resize(size);
        gl.show();
        QVERIFY(QTest::qWaitForWindowExposed(&gl));
        gl.setScene(in);
        ui::PerspectiveView rb(nullptr, ui::PerspectiveView::Hosting::Readback);
        rb.resize(size);
        rb.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rb));
        rb.setScene(in);
        ui::OtwScene off;
        off.build(in);
        int swapped = 0;
        connect(gl.glWidget(), &QOpenGLWidget::frameSwapped, this, [&swapped] { ++swapped; });
        for (int samples : {0, 4}) {
            gl.setMultiSamples(samples);
            rb.setMultiSamples(samples);
            ui::OffscreenWindow ow(off, size.width(), size.height(), samples);
            auto time = [&](const std::function<void()>& frame) {
                std::vector<double> fps;
                frame(); // the first frame uploads buffers and textures
                for (int r = 0; r < runs; ++r) {
                    const auto t0 = std::chrono::steady_clock::now();
                    for (int f = 0; f < frames; ++f) frame();
                    fps.push_back(frames / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
                }
                return median(fps);
            };
            const double fGl = time([&] {
                // A frame is done when Qt has composed the window and swapped (paintGL ran).
                const int before = swapped;
                gl.orbit(0.25, 0);
                QElapsedTimer t;
                t.start();
                while (swapped == before && t.elapsed() < 10000) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
            });
            // SARSNAP_OTW_BENCH_ONLY_GL: the widget alone (for a profile of its frames).
            if (qEnvironmentVariableIsSet("SARSNAP_OTW_BENCH_ONLY_GL")) {
                qInfo("| %d | %ld | %d | %.1f | - | - | %.1f |", budget, gl.otwScene().terrainTriangles(), samples, fGl, loadAverage());
                continue;
            }
            const double fRb = time([&] {
                rb.orbit(0.25, 0);
                rb.repaint();
            });
            const double fOff = time([&] {
                off.orbit(0.25, 0);
                ow.renderFrame();
            });
            qInfo("| %d | %ld | %d | %.1f | %.1f | %.1f | %.1f |", budget, gl.otwScene().terrainTriangles(), samples, fGl, fRb, fOff,
                  loadAverage());
        }
    }
}

int main(int argc, char** argv)
{
    // As the application does (app/main.cpp): the view's OpenGL format for every window.
    QSurfaceFormat::setDefaultFormat(ui::PerspectiveViewGl::surfaceFormat());
    QApplication app(argc, argv);
    TestPerspective t;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&t, argc, argv);
}
#include "test_perspective.moc"
