// The correlation panel in a real window: SAR, visual and IR of the default scene's
// default snapshot side by side; the linked cursor maps a ground point to the same pixel in each
// view and back; moving the mouse over one view puts the crosshair and the readout on that
// ground point; the time-of-day slider recomputes visual and IR off the GUI thread with the
// thermal tables reused; palette and flip modes; the documentation's screenshot.
#include "LinkedViews.h"
#include "panels/CorrelationPanel.h"
#include "RequestModel.h"
#include "sar/SnapshotPipeline.h"
#include "scene/DefaultScene.h"
#include "scene/Scene.h"
#include "TestSupport.h"

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include <cmath>

using namespace sarsnap;

class TestCorrelation : public QObject {
    Q_OBJECT
private slots:
    void panelOnTheDefaultScene();
};

void TestCorrelation::panelOnTheDefaultScene()
{
    auto scene = core::Scene::loadManifest(core::defaultSceneManifest());
    app::RequestModel model;
    core::SnapshotRequest req;
    req.scene.manifest = "default";
    req.patch.center = scene->defaults().patchCenter;
    req.patch.ownship = scene->defaults().ownship;
    req.patch.grid = 512;
    model.setScene(scene, req.scene, req);
    core::SnapshotPipeline pipe(scene);
    auto snap = std::make_shared<const core::Snapshot>(pipe.run(req));

    app::CorrelationPanel panel(&model);
    panel.resize(1500, 720);
    QSignalSpy updated(&panel, &app::CorrelationPanel::viewsUpdated);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.showSnapshot(snap);
    QTRY_VERIFY_WITH_TIMEOUT(updated.count() >= 1, 60000);
    QVERIFY(panel.sensorViews());
    QCOMPARE(panel.sensorViews()->planView, snap->planView); // the SAR's own plan view
    QCOMPARE(panel.sensorViews()->visual.rows, 512);

    // Linked cursor: a ground point (a pixel centre of the patch) to each view's widget point
    // and back to the same image point, so the same pixel of each image.
    ui::LinkedViews* v = panel.views();
    const core::LatLon ground = snap->geometry->pixelToLatLon(200.5, 300.5);
    double row = 0, col = 0;
    snap->geometry->latLonToPixel(ground, row, col);
    for (int view = 0; view < 3; ++view) {
        QPointF w;
        QVERIFY(v->imageToWidget(view, QPointF(col, row), w));
        int back = -1;
        QPointF p;
        QVERIFY(v->widgetToImage(w, back, p));
        QCOMPARE(back, view);
        QVERIFY2(std::abs(p.x() - col) < 1e-6 && std::abs(p.y() - row) < 1e-6, qPrintable(QString("view %1").arg(view)));
    }
    // Moving the mouse over the visual view puts the cursor on that ground point in all three.
    QPointF w;
    QVERIFY(v->imageToWidget(1, QPointF(col, row), w));
    QSignalSpy moved(v, &ui::LinkedViews::cursorMoved);
    QTest::mouseMove(v, w.toPoint());
    QTRY_VERIFY(moved.count() >= 1);
    QVERIFY(v->hasCursor());
    QVERIFY(std::abs(v->cursorPoint().x() - col) < 1.0 && std::abs(v->cursorPoint().y() - row) < 1.0);
    for (int view = 0; view < 3; ++view) {
        QPointF c;
        QVERIFY(v->imageToWidget(view, v->cursorPoint(), c));
        QVERIFY(QRectF(v->viewRects()[view]).contains(c)); // the crosshair is drawn inside each view
    }
    QVERIFY2(panel.readout()->text().contains("lat"), qPrintable(panel.readout()->text()));
    QVERIFY(panel.readout()->text().contains(" K "));

    // Zoom and pan are shared: one transform for every view.
    v->setZoom(3, QPointF(col, row));
    QPointF a, b;
    v->imageToWidget(0, QPointF(col, row), a);
    v->imageToWidget(2, QPointF(col, row), b);
    QVERIFY(std::abs((a - v->viewRects()[0].center()).manhattanLength()) < 1e-6);
    QVERIFY(std::abs((b - v->viewRects()[2].center()).manhattanLength()) < 1e-6);
    v->resetView();

    // Time of day: the slider recomputes visual and IR (thermal tables reused).
    const cv::Mat before = panel.sensorViews()->surfaceK.clone();
    const int n = updated.count();
    panel.setMinutesOfDay(6 * 60);
    QTRY_VERIFY_WITH_TIMEOUT(updated.count() > n, 60000);
    QVERIFY(cv::mean(panel.sensorViews()->surfaceK)[0] < cv::mean(before)[0]); // 06:00 is cooler than 14:00
    bool reused = false;
    for (const auto& t : panel.sensorViews()->timings)
        if (t.stage == "thermalTables") reused = t.cached;
    QVERIFY(reused);

    // Black-hot inverts the IR display; a single view flips.
    panel.paletteBox()->setCurrentIndex(1);
    panel.modeBox()->setCurrentIndex(3);
    QCOMPARE(v->mode(), ui::LinkedViews::Mode::Single);
    QCOMPARE(v->single(), 2);
    panel.modeBox()->setCurrentIndex(4);
    QCOMPARE(v->mode(), ui::LinkedViews::Mode::Swipe);

    // The documentation's screenshot: side by side at 10:00, white-hot, cursor on the town.
    panel.paletteBox()->setCurrentIndex(0);
    panel.modeBox()->setCurrentIndex(0);
    const int m = updated.count();
    panel.setMinutesOfDay(10 * 60);
    QTRY_VERIFY_WITH_TIMEOUT(updated.count() > m, 60000);
    v->setCursorPoint(QPointF(300.5, 200.5));
    const QString dir = QString::fromStdString(test::tempDir("screenshots_correlation"));
    QVERIFY(panel.grab().toImage().save(dir + "/correlation.png"));
}

QTEST_MAIN(TestCorrelation)
#include "test_correlation.moc"
