// The workstation as the instructor and the trainee use it, in a real
// window under Xvfb: map clicks and range/bearing edits, the 40 nmi refusal in a fixed message
// line, snapshots off the GUI thread with cancellation that shows at once and names the stage,
// the operator's gain (right = brighter) never re-simulating, noise re-runs (the trainee view,
// a window of its own, is test_trainee_lock's), images tied to their settings (caption,
// stale, recall), the history strip, a scene change clearing the old image, the fallback at a
// bad start, recent scenes with their feature files, sessions with .json, the German UI, and the
// The documentation's screenshots. Expectations are typed or derived independently (GeographicLib, the
// projection's definition, the LUT's formula with typed numbers), never with the widget's own
// functions; waits are on signals and QTRY_*, never fixed sleeps.
#include "base/Units.h"
#include "FileDialogs.h"
#include "MainWindow.h"
#include "MapView.h"
#include "LinkedViews.h"
#include "panels/CorrelationPanel.h"
#include "panels/HistoryPanel.h"
#include "panels/RequestPanel.h"
#include "panels/SarPanel.h"
#include "RequestModel.h"
#include "sar/SnapshotRequest.h"
#include "SarView.h"
#include "GainHistogram.h"
#include "scene/Scene.h"
#include "Settings.h"
#include "SnapshotController.h"
#include "TestSupport.h"
#include "WindowFixture.h"

#include <GeographicLib/Geodesic.hpp>
#include <gdal_priv.h>

#include <array>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QStatusBar>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSplitter>
#include <QTest>
#include <QTimer>
#include <QTranslator>

#include <nlohmann/json.hpp>

using namespace sarsnap;
using test::kLoadMs;
using test::windowWithDefaultScene;

namespace {

bool snapshot(app::MainWindow& w)
{
    QSignalSpy shown(&w, &app::MainWindow::snapshotShown);
    w.requestSnapshot();
    return shown.wait(kLoadMs);
}

/// Answers the next message box with `button` once it is shown (its text into `text`, if given).
void answerNextMessageBox(QMessageBox::StandardButton button, QString* text = nullptr)
{
    auto* timer = new QTimer;
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, [timer, button, text] {
        for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* box = qobject_cast<QMessageBox*>(top); box && box->isVisible()) {
                timer->stop();
                timer->deleteLater();
                if (text) *text = box->text();
                box->button(button)->click();
                return;
            }
    });
    timer->start();
}

/// Every action reachable from the menu bar that is visible and enabled, with its menu path.
void usableActions(QMenu* menu, const QString& path, QStringList& out)
{
    for (QAction* a : menu->actions()) {
        if (a->isSeparator() || !a->isVisible() || !a->isEnabled()) continue;
        if (a->menu()) usableActions(a->menu(), path + "/" + a->text(), out);
        else out << path + "/" + a->text();
    }
}

QStringList usableMenuActions(app::MainWindow& w)
{
    QStringList out;
    for (QAction* top : w.menuBar()->actions())
        if (top->isVisible() && top->isEnabled() && top->menu()) usableActions(top->menu(), top->text(), out);
    return out;
}

void hover(QWidget* w, QPoint at)
{
    QMouseEvent move(QEvent::MouseMove, QPointF(at), w->mapToGlobal(QPointF(at)), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(w, &move);
}

double meanGrey(const QImage& img)
{
    double sum = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) sum += qGray(img.pixel(x, y));
    return sum / (double(img.width()) * img.height());
}

/// build/tests/tmp/screenshots, emptied once per run (tempDir empties it on every call).
QString screenshotDir()
{
    static const QString dir = QString::fromStdString(sarsnap::test::tempDir("screenshots"));
    return dir;
}

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void mapClickPlacesPatchAndRangeBearingMovesIt();
    void rangeOverLimitIsRefusedInAFixedPlace();
    void snapshotOffTheGuiThread();
    void cancelShowsAtOnceAndProgressNamesTheStage();
    void secondRequestCancelsFirst();
    void gainRightIsBrighterAndNeverResimulates();
    void noiseShowsValueInUseAndRerunsOnlyNoise();
    void exportWritesTheSensorViewsOnTheSarGrid();
    void captionStaleAndRecallRestoreTheRequest();
    void historyLabelsDifferAndDuplicatesAreNotAdded();
    void sceneChangeClearsTheOldImage();
    void badManifestAtStartFallsBackToDefaultScene();
    void missingModeTableDoesNotStopTheWindow();
    void recentScenesReopenDemWithFeatures();
    void sessionSaveAddsJsonAndLoadFindsIt();
    void splitterAndHistoryRemembered();
    void germanTranslation();
    void messagesClearOnTheNextSuccess();
    void editsKeepPatchAndOwnshipOnTheMap();
    void openDemChecksTheDemBeforeAskingForFeatures();
    void ringLabelsClearThePatch();
    void screenshotsForReadme();
};

void TestMainWindow::initTestCase()
{
    QApplication::setOrganizationName("sarsnap-test");
    QApplication::setApplicationName("sarsnap-test");
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

void TestMainWindow::init() { QSettings().clear(); }

void TestMainWindow::cleanup() { QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); }

void TestMainWindow::mapClickPlacesPatchAndRangeBearingMovesIt()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    ui::MapView* map = w->requestPanel()->mapView();
    const ui::MapViewport v = map->viewport();
    const core::LatLon own = w->currentRequest().patch.ownship.position;
    // Click straight right of the ownship symbol, 80 px: in the equirectangular view (x scaled
    // by cos lat0) that is the ownship's latitude, 80 / (zoom cos lat0) degrees east.
    const QPointF ownPx = map->toScreen(own);
    const QPoint click = (ownPx + QPointF(80, 0)).toPoint();
    const double dx = click.x() - ownPx.x();
    QTest::mouseClick(map, Qt::LeftButton, {}, click);
    const auto& req = w->currentRequest();
    QVERIFY(std::abs(req.patch.center.latDeg - own.latDeg) < 1.0 / v.zoom);
    const double expectedLon = own.lonDeg + dx / (v.zoom * std::cos(v.lat0 * M_PI / 180));
    QVERIFY2(std::abs(req.patch.center.lonDeg - expectedLon) < 1e-9, qPrintable(QString::number(req.patch.center.lonDeg - expectedLon)));
    // The range and bearing boxes show the geodesic (GeographicLib as the oracle).
    double s12 = 0, azi1 = 0, azi2 = 0;
    GeographicLib::Geodesic::WGS84().Inverse(own.latDeg, own.lonDeg, req.patch.center.latDeg, req.patch.center.lonDeg, s12, azi1, azi2);
    QVERIFY(std::abs(w->requestPanel()->rangeSpin()->value() - s12 / 1852.0) < 0.006);
    QVERIFY(std::abs(w->requestPanel()->bearingSpin()->value() - std::fmod(azi1 + 360, 360)) < 0.06);
    // Editing range and bearing moves the patch on the map.
    w->requestPanel()->bearingSpin()->setValue(90.0);
    w->requestPanel()->rangeSpin()->setValue(12.0);
    const auto& r2 = w->currentRequest().patch;
    GeographicLib::Geodesic::WGS84().Inverse(own.latDeg, own.lonDeg, r2.center.latDeg, r2.center.lonDeg, s12, azi1, azi2);
    QVERIFY(std::abs(s12 - 12 * 1852.0) < 1e-3);
    QVERIFY(std::abs(azi1 - 90.0) < 1e-6);
    QCOMPARE(map->request().center.latDeg, r2.center.latDeg); // the map draws the request
}

void TestMainWindow::rangeOverLimitIsRefusedInAFixedPlace()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QApplication::sendPostedEvents();
    const QSize mapBefore = w->requestPanel()->mapView()->size();
    const core::LatLon before = w->currentRequest().patch.center;
    QLabel* msg = w->requestPanel()->messageLabel();
    w->requestPanel()->rangeSpin()->setValue(41.0);
    QVERIFY2(msg->text().contains("41") && msg->text().contains("40 nmi"), qPrintable(msg->text()));
    QVERIFY(msg->isVisible());
    QCOMPARE(w->currentRequest().patch.center.latDeg, before.latDeg); // not moved, not clamped
    QVERIFY(w->requestPanel()->rangeSpin()->value() < 40.0);          // the box shows what stands
    QApplication::sendPostedEvents();
    QCOMPARE(w->requestPanel()->mapView()->size(), mapBefore); // the message did not resize the map
    // An accepted change clears the refusal.
    w->requestPanel()->rangeSpin()->setValue(20.0);
    QVERIFY(msg->text().isEmpty());
}

void TestMainWindow::snapshotOffTheGuiThread()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    // The GUI thread's event loop runs while the snapshot is being made: a timer on it fires
    // while the controller is busy. Run on the GUI thread, the snapshot would be made inside
    // the request and no tick could see the controller busy. How free the thread was (ticks
    // against the 10 ms a tick takes) is printed, not asserted: a ratio of wall-clock figures
    // measures the machine's load as much as the code.
    int ticks = 0, busyTicks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, [&] {
        ++ticks;
        if (w->controller()->busy()) ++busyTicks;
    });
    tick.start(10);
    QElapsedTimer t;
    t.start();
    QVERIFY(snapshot(*w));
    const qint64 ms = t.elapsed();
    qInfo("snapshot shown after %lld ms, %d timer ticks meanwhile (%d while busy; %lld expected of a free thread)", ms, ticks, busyTicks,
          ms / 10);
    QVERIFY2(busyTicks >= 1, "the GUI thread's event loop did not run while the snapshot was made");
    QVERIFY(w->currentSnapshot());
    QVERIFY(w->sarPanel()->sarView()->hasImage());
    QCOMPARE(w->historyPanel()->model()->rowCount(), 1);
}

void TestMainWindow::cancelShowsAtOnceAndProgressNamesTheStage()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(snapshot(*w));
    const auto first = w->currentSnapshot();
    // A slow request: 4096 with the reference preset (seconds), estimated in
    // seconds and flagged as heavy (over 3 s) before it starts.
    w->requestPanel()->gridCombo()->setCurrentIndex(w->requestPanel()->gridCombo()->findData(4096));
    w->requestPanel()->fidelityCombo()->setCurrentIndex(w->requestPanel()->fidelityCombo()->findData("reference"));
    const QLabel* estimate = w->requestPanel()->estimateLabel();
    QVERIFY2(estimate->text().contains(" s, ") && estimate->styleSheet().contains("bold"), qPrintable(estimate->text()));
    QSignalSpy cancelled(w->controller(), &app::SnapshotController::cancelled);
    QTest::mouseClick(w->requestPanel()->requestButton(), Qt::LeftButton);
    QTRY_VERIFY(w->controller()->busy());
    // The progress names the stage running (plan view first, shadows after 30 %).
    QProgressBar* bar = w->requestPanel()->progressBar();
    QTRY_VERIFY_WITH_TIMEOUT(bar->text().contains("plan view") || bar->text().contains("shadows"), 10000);
    QPushButton* cancel = w->requestPanel()->cancelButton();
    QVERIFY(cancel->isEnabled());
    // "At once": the click itself shows it, before the event loop runs again (no wait for the
    // worker, no timer). Checked without a clock: a bound in milliseconds fails under load and
    // says nothing on a fast machine.
    QTest::mouseClick(cancel, Qt::LeftButton);
    QCOMPARE(cancel->text(), QString("Cancelling…"));
    QVERIFY(bar->text().contains("Cancelling"));
    QVERIFY(cancelled.wait(60000));
    QCOMPARE(w->currentSnapshot(), first); // the previous image stays
    QTRY_COMPARE(cancel->text(), QString("Cancel"));
}

void TestMainWindow::secondRequestCancelsFirst()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    core::SnapshotRequest heavy = w->currentRequest();
    heavy.patch.grid = 4096;
    heavy.fidelity = core::Fidelity::Reference;
    heavy.params = core::paramsFor(core::Fidelity::Reference);
    QSignalSpy cancelled(w->controller(), &app::SnapshotController::cancelled);
    w->controller()->request(heavy);
    QTRY_VERIFY(w->controller()->busy());
    QSignalSpy shown(w.get(), &app::MainWindow::snapshotShown);
    w->requestSnapshot(); // the window's own request: grid 256
    QVERIFY(shown.wait(kLoadMs));
    QVERIFY(cancelled.count() >= 1);
    QCOMPARE(w->currentSnapshot()->geometry->grid(), w->currentRequest().patch.grid);
}

void TestMainWindow::gainRightIsBrighterAndNeverResimulates()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(snapshot(*w));
    app::SarPanel* sar = w->sarPanel();
    const int runs = w->controller()->runsCompleted();
    const cv::Mat img = w->currentSnapshot()->image.clone();
    const double before = meanGrey(sar->sarView()->displayed());
    // Slider right by 40: every pixel 40 grey levels brighter, up to white (slope 1).
    QSlider* gain = sar->gainSlider();
    QCOMPARE(gain->value(), 0);
    gain->setValue(40);
    QCOMPARE(sar->gainValue()->text(), QString("+40"));
    const QImage shown = sar->sarView()->displayed();
    for (int r = 0; r < img.rows; r += 13)
        for (int c = 0; c < img.cols; c += 11) QCOMPARE(qGray(shown.pixel(c, r)), std::min(255, img.at<std::uint8_t>(r, c) + 40));
    QVERIFY(meanGrey(shown) > before);
    // Slope 2 at gain +40: out = 2 (in + 40), clipped.
    sar->slopeSpin()->setValue(2.0);
    const QImage twice = sar->sarView()->displayed();
    for (int r = 0; r < img.rows; r += 17)
        for (int c = 0; c < img.cols; c += 7) QCOMPARE(qGray(twice.pixel(c, r)), std::min(255, 2 * (img.at<std::uint8_t>(r, c) + 40)));
    // Left is darker; reset gives the image as simulated.
    gain->setValue(-60);
    QVERIFY(meanGrey(sar->sarView()->displayed()) < before);
    QVERIFY(sar->gainReset()->isEnabled());
    QTest::mouseClick(sar->gainReset(), Qt::LeftButton);
    QCOMPARE(gain->value(), 0);
    QCOMPARE(sar->slopeSpin()->value(), 1.0);
    QCOMPARE(sar->gainValue()->text(), QString("0"));
    const QImage reset = sar->sarView()->displayed();
    for (int r = 0; r < img.rows; r += 19)
        for (int c = 0; c < img.cols; c += 5) QCOMPARE(qGray(reset.pixel(c, r)), int(img.at<std::uint8_t>(r, c)));
    // The histogram counts every pixel of the image.
    double total = 0;
    for (double h : sar->histogram()->histogram()) total += h;
    QCOMPARE(total, double(img.rows) * img.cols);
    // Fine in the middle, coarse at the ends: positions up to 64 are grey levels one for one,
    // beyond that 3 levels a position, up to +-255 at the ends; about a pixel a position.
    gain->setValue(64);
    QCOMPARE(sar->gainValue()->text(), QString("+64"));
    gain->setValue(100);
    QCOMPARE(sar->gainValue()->text(), QString("+172"));
    QCOMPARE(sar->operatorGain(), 172);
    gain->setValue(gain->maximum());
    QCOMPARE(sar->gainValue()->text(), QString("+255"));
    gain->setValue(gain->minimum());
    QCOMPARE(sar->operatorGain(), -255);
    QCOMPARE(w->currentRequest().params.gain.intercept, 255.0);
    QApplication::sendPostedEvents();
    QVERIFY2(gain->width() >= gain->maximum() - gain->minimum(), qPrintable(QString::number(gain->width())));
    // A gain from the model (a session) is shown as it is, not rounded to a position.
    QVERIFY(w->model()->setGain(1.0, -101.0));
    QCOMPARE(sar->gainValue()->text(), QString("+101"));
    QCOMPARE(gain->value(), 77);
    QTest::mouseClick(sar->gainReset(), Qt::LeftButton);
    QCOMPARE(w->controller()->runsCompleted(), runs); // no new simulation
    QVERIFY(!sar->stale());                           // the gain does not make the image stale
}

void TestMainWindow::noiseShowsValueInUseAndRerunsOnlyNoise()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(snapshot(*w));
    app::SarPanel* sar = w->sarPanel();
    // The map mode's sigma (resources/radar_modes.json: 10) is shown, not -1, marked "from mode".
    QVERIFY(sar->sigmaFromMode()->isChecked());
    QCOMPARE(sar->sigmaSpin()->value(), 10.0);
    QVERIFY(!sar->sigmaSpin()->isEnabled());
    QCOMPARE(sar->thresholdSpin()->value(), 16.0);
    // Mode names are readable.
    QCOMPARE(sar->modeCombo()->currentText(), QString("Ground map"));
    QSignalSpy again(w.get(), &app::MainWindow::snapshotShown);
    sar->sigmaFromMode()->setChecked(false);
    QVERIFY(sar->sigmaSpin()->isEnabled());
    QVERIFY(again.wait(60000) || !again.isEmpty());
    again.clear();
    sar->sigmaSpin()->setValue(25.0);
    QVERIFY(again.wait(60000));
    for (const auto& t : w->currentSnapshot()->timings) QVERIFY2(t.stage == "noise" ? !t.cached : t.cached, t.stage.c_str());
    QCOMPARE(w->currentSnapshot()->sigma, 25.0);
    QCOMPARE(w->currentRequest().params.noise.sigma, 25.0);
}

void TestMainWindow::exportWritesTheSensorViewsOnTheSarGrid()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(snapshot(*w));
    const QString dir = QString::fromStdString(test::tempDir("mainwindow_export_sensors"));
    // Before the visual and IR views exist, the export is the SAR's files alone.
    QVERIFY(w->exportSnapshot(dir + "/sar_only"));
    QVERIFY(QFile::exists(dir + "/sar_only.tif"));
    QVERIFY(!QFile::exists(dir + "/sar_only_visual.tif"));
    // With them on screen, they join the same set, on the SAR's georeference.
    QSignalSpy updated(w->correlationPanel(), &app::CorrelationPanel::viewsUpdated);
    w->views()->setCurrentWidget(w->correlationPanel());
    QVERIFY(updated.wait(60000));
    QVERIFY(w->exportSnapshot(dir + "/all.png"));
    for (const char* f : {"all.png", "all.tif", "all.json", "all_visual.png", "all_visual.tif", "all_ir.tif", "all_ir.png"})
        QVERIFY2(QFile::exists(dir + "/" + f), f);
    auto geo = [](const QString& path, int& bands) {
        GDALDatasetUniquePtr ds(GDALDataset::Open(path.toUtf8().constData(), GDAL_OF_RASTER | GDAL_OF_READONLY));
        std::array<double, 6> gt{};
        bands = 0;
        if (!ds) return gt;
        ds->GetGeoTransform(gt.data());
        bands = ds->GetRasterCount();
        return gt;
    };
    int sarBands = 0, visBands = 0, irBands = 0;
    const auto sarGt = geo(dir + "/all.tif", sarBands), visGt = geo(dir + "/all_visual.tif", visBands),
               irGt = geo(dir + "/all_ir.tif", irBands);
    QCOMPARE(visBands, 3);
    QCOMPARE(irBands, 2);
    for (int i = 0; i < 6; ++i) {
        QCOMPARE(visGt[i], sarGt[i]);
        QCOMPARE(irGt[i], sarGt[i]);
    }
}

void TestMainWindow::captionStaleAndRecallRestoreTheRequest()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    app::RequestPanel* rp = w->requestPanel();
    app::SarPanel* sar = w->sarPanel();
    // Entry #1: 2.6 nmi, 15,000 ft, heading 330.
    rp->scaleCombo()->setCurrentIndex(rp->scaleCombo()->findData(2.6));
    rp->altitudeSpin()->setValue(15000);
    rp->headingSpin()->setValue(330);
    QVERIFY(snapshot(*w));
    const QString caption = sar->caption()->text();
    for (const char* part : {"default scene", "2.6 nmi", "15,000 ft", "heading 330", "Default preset", "Ground map", "range"})
        QVERIFY2(caption.contains(part), qPrintable(caption));
    QVERIFY(!sar->stale());
    QVERIFY(!sar->staleLabel()->isVisible());
    // Entry #2: 1.3 nmi, 40,000 ft, heading 60.
    rp->scaleCombo()->setCurrentIndex(rp->scaleCombo()->findData(1.3));
    QVERIFY(sar->stale()); // changed after the image
    QVERIFY(sar->staleLabel()->isVisible());
    // The banner is one short line that fits its box; what to do is in its tooltip.
    QApplication::sendPostedEvents();
    QLabel* staleMark = sar->staleLabel();
    QCOMPARE(staleMark->text(), QString("Stale — request changed"));
    QVERIFY(!staleMark->wordWrap());
    QVERIFY2(
        staleMark->contentsRect().width() >= staleMark->fontMetrics().horizontalAdvance(staleMark->text()),
        qPrintable(
            QString("%1 < %2").arg(staleMark->contentsRect().width()).arg(staleMark->fontMetrics().horizontalAdvance(staleMark->text()))));
    QVERIFY(staleMark->contentsRect().height() >= staleMark->fontMetrics().height());
    QVERIFY(staleMark->toolTip().contains("F5"));
    QVERIFY(sar->grab().toImage().save(screenshotDir() + "/stale.png")); // to look at
    QVERIFY(sar->sarView()->stale());
    rp->altitudeSpin()->setValue(40000);
    rp->headingSpin()->setValue(60);
    QVERIFY(snapshot(*w));
    QVERIFY(!sar->stale());
    // Dragging the ownship on the map makes the image stale at once.
    ui::MapView* map = rp->mapView();
    const QPoint own = map->toScreen(w->currentRequest().patch.ownship.position).toPoint();
    QTest::mousePress(map, Qt::LeftButton, {}, own);
    QMouseEvent drag(QEvent::MouseMove, QPointF(own + QPoint(6, 4)), map->mapToGlobal(QPointF(own + QPoint(6, 4))), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(map, &drag);
    QTest::mouseRelease(map, Qt::LeftButton, {}, own + QPoint(6, 4));
    QVERIFY(sar->stale());
    QVERIFY(sar->staleLabel()->isVisible());
    // Recall entry #1: its request goes back into the panel and the map.
    QListView* list = w->historyPanel()->list();
    QCOMPARE(list->model()->rowCount(), 2);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualRect(list->model()->index(0, 0)).center());
    const auto& r = w->currentRequest();
    QCOMPARE(r.patch.scaleNmi, 2.6);
    QCOMPARE(r.patch.ownship.altFt, 15000.0);
    QCOMPARE(r.patch.ownship.headingDeg, 330.0);
    QCOMPARE(rp->altitudeSpin()->value(), 15000.0);
    QCOMPARE(rp->headingSpin()->value(), 330.0);
    QCOMPARE(rp->scaleCombo()->currentData().toDouble(), 2.6);
    QCOMPARE(map->request().ownship.altFt, 15000.0);
    QCOMPARE(w->currentSnapshot()->request.patch.ownship.altFt, 15000.0);
    QVERIFY(!sar->stale());
    QVERIFY(sar->caption()->text().contains("15,000 ft"));
}

void TestMainWindow::historyLabelsDifferAndDuplicatesAreNotAdded()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    auto* model = w->historyPanel()->model();
    QVERIFY(snapshot(*w));
    QCOMPARE(model->rowCount(), 1);
    QVERIFY(snapshot(*w)); // the identical request
    QCOMPARE(model->rowCount(), 1);
    QCOMPARE(model->data(model->index(0), app::HistoryModel::VariantCountRole).toInt(), 1);
    // A noise variant goes under its geometry.
    w->model()->setSeed(7);
    QVERIFY(snapshot(*w));
    QCOMPARE(model->rowCount(), 1);
    QCOMPARE(model->data(model->index(0), app::HistoryModel::VariantCountRole).toInt(), 2);
    QVERIFY(w->historyPanel()->variantCombo()->isEnabled());
    // Another altitude: a new entry, labelled differently.
    w->requestPanel()->altitudeSpin()->setValue(25000);
    QVERIFY(snapshot(*w));
    QCOMPARE(model->rowCount(), 2);
    const QString a = model->data(model->index(0), Qt::DisplayRole).toString();
    const QString b = model->data(model->index(1), Qt::DisplayRole).toString();
    QVERIFY2(a != b && b.contains("25,000 ft") && a.contains("nmi") && a.contains("Ground map"), qPrintable(a + " | " + b));
    QVERIFY(QRegularExpression("\\d\\d:\\d\\d:\\d\\d").match(a).hasMatch()); // the time
    // The strip is thin and can be hidden.
    QVERIFY(w->historyDock()->height() < 160);
    w->historyDock()->toggleViewAction()->trigger();
    QVERIFY(!w->historyDock()->isVisible());
}

void TestMainWindow::sceneChangeClearsTheOldImage()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(snapshot(*w));
    // A second scene: a small generated DEM (a 300 m plateau).
    const std::string dir = test::tempDir("gui_plateau");
    const double gt[6] = {7.0, 0.002, 0, 44.0, 0, -0.002};
    std::vector<float> v(400 * 400);
    for (int r = 0; r < 400; ++r)
        for (int c = 0; c < 400; ++c) v[r * 400 + c] = 300.0f + 200.0f * std::sin(r / 40.0) * std::cos(c / 30.0);
    test::writeRaster(dir + "/hills.tif", 400, 400, gt, 4326, v);
    // The cursor readout under the map shows the old scene's position until the scene goes.
    ui::MapView* map = w->requestPanel()->mapView();
    hover(map, map->rect().center());
    QVERIFY(!w->requestPanel()->cursorLabel()->text().isEmpty());
    QSignalSpy loaded(w.get(), &app::MainWindow::sceneLoaded);
    w->openScene(core::SceneRef{"", dir + "/hills.tif", {}});
    QVERIFY(loaded.wait(kLoadMs));
    QCOMPARE(w->requestPanel()->cursorLabel()->text(), QString());
    QVERIFY(!w->currentSnapshot());
    QVERIFY(!w->sarPanel()->sarView()->hasImage());
    QCOMPARE(w->historyPanel()->model()->rowCount(), 0);
    QVERIFY(!w->sarPanel()->stale());
    QCOMPARE(w->currentRequest().scene.dem, dir + "/hills.tif");
}

void TestMainWindow::badManifestAtStartFallsBackToDefaultScene()
{
    const QString bad = QString::fromStdString(test::tempDir("gui_bad")) + "/broken.json";
    {
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"name\": \"broken\", \"dems\": [\"missing.dt1\"]}");
    }
    app::MainWindow w;
    w.resize(1600, 1000);
    w.show();
    QVERIFY(!w.requestPanel()->isEnabled()); // no dead screen with fields at their minimums
    QVERIFY(!w.requestAction()->isEnabled());
    QSignalSpy failed(&w, &app::MainWindow::sceneFailed);
    QSignalSpy loaded(&w, &app::MainWindow::sceneLoaded);
    w.openScene(bad);
    QVERIFY(loaded.wait(kLoadMs));
    QCOMPARE(failed.count(), 1);
    QVERIFY(w.scene());
    QCOMPARE(w.currentRequest().scene.manifest, std::string("default"));
    QLabel* msg = w.requestPanel()->messageLabel();
    QVERIFY(msg->isVisible());
    QVERIFY2(msg->text().contains("broken.json") && msg->text().contains("default scene"), qPrintable(msg->text()));
    QVERIFY(w.requestPanel()->isEnabled());
    for (QWidget* top : QApplication::topLevelWidgets()) QVERIFY(!qobject_cast<QMessageBox*>(top) || !top->isVisible());
}

void TestMainWindow::missingModeTableDoesNotStopTheWindow()
{
    // A table that cannot be read: the window opens, says so, and still loads a scene.
    app::MainWindow w(nullptr, QString::fromStdString(test::tempDir("no_modes")) + "/radar_modes.json");
    w.show();
    QVERIFY2(w.requestPanel()->messageLabel()->text().contains("radar mode table"), qPrintable(w.requestPanel()->messageLabel()->text()));
    QSignalSpy loaded(&w, &app::MainWindow::sceneLoaded);
    w.openScene("default");
    QVERIFY(loaded.wait(kLoadMs));
    QVERIFY(w.requestPanel()->messageLabel()->text().contains("radar mode table"));
}

void TestMainWindow::recentScenesReopenDemWithFeatures()
{
    SARSNAP_REQUIRE_DATA("monaco");
    const std::string dem = (dataDir_ + "/monaco/N43E007.hgt.zip").toStdString();
    const std::string osm = (dataDir_ + "/monaco/monaco.osm.gz").toStdString();
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QSignalSpy loaded(w.get(), &app::MainWindow::sceneLoaded);
    w->openScene(core::SceneRef{"", dem, {osm}});
    QVERIFY(loaded.wait(kLoadMs));
    const std::size_t features = w->scene()->features().size();
    QVERIFY(features > 0);
    // Back to the default scene, then Recent scenes: the DEM comes back with its features.
    w->openScene("default");
    QVERIFY(loaded.wait(kLoadMs));
    QList<QAction*> recent = w->recentMenu()->actions();
    QVERIFY(!recent.isEmpty());
    QVERIFY2(recent.front()->text().contains("N43E007.hgt.zip"), qPrintable(recent.front()->text()));
    recent.front()->trigger();
    QVERIFY(loaded.wait(kLoadMs));
    QCOMPARE(w->currentRequest().scene.dem, dem);
    QCOMPARE(w->currentRequest().scene.features, std::vector<std::string>{osm});
    QCOMPARE(w->scene()->features().size(), features);
}

void TestMainWindow::sessionSaveAddsJsonAndLoadFindsIt()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    w->requestPanel()->bearingSpin()->setValue(45.0);
    w->requestPanel()->rangeSpin()->setValue(18.5);
    QVERIFY(w->model()->setNoise(7.0, std::nullopt));
    const std::string before = core::requestToJson(w->currentRequest()).dump();
    const QString dir = QString::fromStdString(test::tempDir("gui_session"));
    QVERIFY(w->saveSession(dir + "/sess1"));
    QVERIFY(QFileInfo::exists(dir + "/sess1.json"));
    QVERIFY(!QFileInfo::exists(dir + "/sess1"));
    QCOMPARE(QFileInfo(app::lastFolder(app::FileKind::Session)).canonicalFilePath(), QFileInfo(dir).canonicalFilePath());
    QCOMPARE(app::lastFolder(app::FileKind::Export), QDir::homePath()); // each kind its own folder
    w->requestPanel()->rangeSpin()->setValue(5.0);
    QSignalSpy loaded(w.get(), &app::MainWindow::sceneLoaded);
    QVERIFY(w->loadSession(dir + "/sess1.json"));
    if (loaded.isEmpty()) QVERIFY(loaded.wait(60000));
    QCOMPARE(core::requestToJson(w->currentRequest()).dump(), before);
    // The session file is the CLI's request schema.
    QCOMPARE(core::requestToJson(core::readRequestFile((dir + "/sess1.json").toStdString())).dump(), before);
    // Settings: closing stores the request and the window state.
    w->close();
    QSettings s;
    QVERIFY(!s.value(app::settings::kGeometry).toByteArray().isEmpty());
    QCOMPARE(nlohmann::json::parse(s.value(app::settings::kLastRequest).toString().toStdString()).dump(),
             nlohmann::json::parse(before).dump());
}

void TestMainWindow::splitterAndHistoryRemembered()
{
    QList<int> sizes;
    {
        auto w = windowWithDefaultScene();
        QVERIFY(w);
        QApplication::sendPostedEvents();
        // The map gets a fair share of the window, not a third of it.
        QVERIFY2(w->requestPanel()->mapView()->width() > 600, qPrintable(QString::number(w->requestPanel()->mapView()->width())));
        QVERIFY(w->requestPanel()->mapView()->height() > 450);
        w->splitter()->setSizes({900, 700});
        sizes = w->splitter()->sizes();
        w->historyDock()->hide();
        w->close();
    }
    app::MainWindow again;
    again.show();
    QApplication::sendPostedEvents();
    QCOMPARE(again.splitter()->sizes(), sizes);
    QVERIFY(!again.historyDock()->isVisible());
}

void TestMainWindow::germanTranslation()
{
    static QTranslator de; // outlives a failed check (removed at the end)
    QVERIFY(de.load(":/i18n/sarsnap_de.qm"));
    QApplication::installTranslator(&de);
    struct Remove {
        ~Remove() { QApplication::removeTranslator(&de); }
    } remove;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    {
        auto w = windowWithDefaultScene();
        QVERIFY(w);
        QStringList menus;
        for (QAction* a : w->menuBar()->actions()) menus << a->text();
        QVERIFY2(menus.contains("&Datei") && menus.contains("&Ansicht"), qPrintable(menus.join(",")));
        QCOMPARE(w->requestAction()->text(), QString("Aufnahme &anfordern"));
        // Presets and modes by readable German names (the values in files stay English).
        QStringList presets, modes;
        for (int i = 0; i < w->requestPanel()->fidelityCombo()->count(); ++i) presets << w->requestPanel()->fidelityCombo()->itemText(i);
        for (int i = 0; i < w->sarPanel()->modeCombo()->count(); ++i) modes << w->sarPanel()->modeCombo()->itemText(i);
        QVERIFY2(presets.contains("Bericht 1989") && presets.contains("Schnell") && presets.contains("Referenz (langsam)"),
                 qPrintable(presets.join(",")));
        QVERIFY2(modes.contains("Bodenkarte") && modes.contains("Suche") && !modes.contains("map"), qPrintable(modes.join(",")));
        QCOMPARE(w->requestPanel()->fidelityCombo()->currentData().toString(), QString("default"));
        // German decimals: "10,00 NM", not "10.00 nmi".
        w->requestPanel()->rangeSpin()->setValue(12.5);
        const QString range = w->requestPanel()->rangeSpin()->text();
        QVERIFY2(range.contains("12,50") && range.contains("NM"), qPrintable(range));
        QVERIFY(snapshot(*w));
        const QString caption = w->sarPanel()->caption()->text();
        QVERIFY2(caption.contains("Standardszene") && caption.contains("12,5") && caption.contains("Bodenkarte"), qPrintable(caption));
        w->requestPanel()->rangeSpin()->setValue(41.0);
        QVERIFY2(w->requestPanel()->messageLabel()->text().startsWith("Nicht übernommen"),
                 qPrintable(w->requestPanel()->messageLabel()->text()));
        QCOMPARE(w->sarPanel()->sigmaFromMode()->text(), QString("vom Modus"));
    }
}

void TestMainWindow::messagesClearOnTheNextSuccess()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QLabel* msg = w->requestPanel()->messageLabel();
    // A refusal goes at the next successful action: a session save.
    w->requestPanel()->rangeSpin()->setValue(45.0);
    QVERIFY2(msg->text().contains("45") && msg->text().contains("40 nmi"), qPrintable(msg->text()));
    const QString dir = QString::fromStdString(test::tempDir("gui_messages"));
    QVERIFY(w->saveSession(dir + "/s"));
    QCOMPARE(msg->text(), QString());
    // A failed scene open: the message names the file, the status bar says the scene stays.
    const QString notes = dir + "/notes.hgt";
    {
        QFile f(notes);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("shopping list\n");
    }
    QSignalSpy failed(w.get(), &app::MainWindow::sceneFailed);
    answerNextMessageBox(QMessageBox::Ok);
    w->openScene(core::SceneRef{"", notes.toStdString(), {}});
    QVERIFY(failed.wait(kLoadMs));
    QTRY_VERIFY(msg->text().contains("notes.hgt"));
    QVERIFY2(w->statusBar()->currentMessage().contains("stays loaded") && w->statusBar()->currentMessage().contains("default scene"),
             qPrintable(w->statusBar()->currentMessage()));
    QCOMPARE(w->currentRequest().scene.manifest, std::string("default"));
    QCOMPARE(w->requestPanel()->messageKind(), app::RequestPanel::MessageKind::Error);
    // ... and goes at the next successful snapshot.
    QVERIFY(snapshot(*w));
    QCOMPARE(msg->text(), QString());
    QCOMPARE(w->requestPanel()->messageKind(), app::RequestPanel::MessageKind::Info);
    // An error again, then an accepted edit clears it too.
    w->requestPanel()->rangeSpin()->setValue(45.0);
    QVERIFY(!msg->text().isEmpty());
    w->requestPanel()->altitudeSpin()->setValue(w->requestPanel()->altitudeSpin()->value() + 1000);
    QCOMPARE(msg->text(), QString());
}

void TestMainWindow::editsKeepPatchAndOwnshipOnTheMap()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QApplication::sendPostedEvents();
    app::RequestPanel* rp = w->requestPanel();
    ui::MapView* map = rp->mapView();
    const auto visible = [map](core::LatLon p) { return QRectF(map->rect()).contains(map->toScreen(p)); };
    // Zoomed in on the aircraft: the operator's zoom stays while nothing moves out of it.
    const core::LatLon own = w->currentRequest().patch.ownship.position;
    map->zoomBy(16.0, map->toScreen(own));
    const double zoomed = map->zoom();
    rp->altitudeSpin()->setValue(rp->altitudeSpin()->value() + 1000);
    QCOMPARE(map->zoom(), zoomed);
    // Typing a patch position far from the view: the map re-frames, both are in view.
    rp->bearingSpin()->setValue(200.0);
    rp->rangeSpin()->setValue(30.0);
    QVERIFY(std::abs(w->model()->rangeNmi() - 30.0) < 1e-6);
    QVERIFY(visible(w->currentRequest().patch.center));
    QVERIFY(visible(w->currentRequest().patch.ownship.position));
    // Typed latitude and longitude, likewise.
    map->zoomBy(16.0, map->toScreen(own));
    const core::LatLon c = w->currentRequest().patch.center;
    rp->latitudeSpin()->setValue(c.latDeg + 0.2);
    QVERIFY(std::abs(w->currentRequest().patch.center.latDeg - (c.latDeg + 0.2)) < 1e-5); // the box has 5 decimals
    QVERIFY(visible(w->currentRequest().patch.center));
    QVERIFY(visible(own));
}

void TestMainWindow::openDemChecksTheDemBeforeAskingForFeatures()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    const QString dir = QString::fromStdString(test::tempDir("gui_opendem"));
    const QString notes = dir + "/notes.hgt";
    {
        QFile f(notes);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not elevation data\n");
    }
    QCOMPARE(app::demFileProblem(dir + "/missing.dt1"), dir + "/missing.dt1 does not exist.");
    QVERIFY(app::demFileProblem(notes).contains("is not a DEM"));
    // A GeoTIFF made here passes the check (GDAL then opens it).
    const double gt[6] = {7.0, 0.002, 0, 44.0, 0, -0.002};
    const std::string sub = test::tempDir("gui_opendem_tif");
    test::writeRaster(sub + "/flat.tif", 50, 50, gt, 4326, std::vector<float>(2500, 100.0f));
    const QString tif = QString::fromStdString(sub + "/flat.tif");
    QCOMPARE(app::demFileProblem(tif), QString());
    // File > Open DEM with the text file: refused before any feature dialog.
    // The dialogs by their titles: the DEM dialog gets `choose` typed as a full path (once per
    // dialog: a repeated selectFile restarts the dialog's directory loading), the feature dialog
    // is cancelled (no feature files).
    QStringList dialogs, dialogFolders;
    QString warned;
    QString choose = notes;
    QTimer driver;
    driver.setInterval(20);
    connect(&driver, &QTimer::timeout, [&] {
        for (QWidget* top : QApplication::topLevelWidgets()) {
            if (!top->isVisible()) continue;
            if (auto* fd = qobject_cast<QFileDialog*>(top)) {
                if (fd->property("driven").toBool()) return;
                fd->setProperty("driven", true);
                dialogs << fd->windowTitle();
                dialogFolders << QFileInfo(fd->directory().absolutePath()).canonicalFilePath();
                if (fd->windowTitle() == "Open DEM") {
                    auto* edit = fd->findChild<QLineEdit*>("fileNameEdit");
                    QVERIFY(edit);
                    edit->setText(choose);
                    QMetaObject::invokeMethod(fd, "accept", Qt::QueuedConnection);
                } else {
                    QMetaObject::invokeMethod(fd, "reject", Qt::QueuedConnection);
                }
                return;
            }
            if (auto* box = qobject_cast<QMessageBox*>(top)) {
                warned = box->text();
                box->button(QMessageBox::Ok)->click();
                return;
            }
        }
    });
    driver.start();
    QAction* openDem = nullptr;
    for (QAction* a : w->fileMenu()->actions())
        if (a->text() == "Open &DEM…") openDem = a;
    QVERIFY(openDem);
    openDem->trigger();
    QCOMPARE(dialogs, QStringList{"Open DEM"});
    QVERIFY2(warned.contains("notes.hgt"), qPrintable(warned));
    QVERIFY(w->requestPanel()->messageLabel()->text().contains("notes.hgt"));
    // A real DEM: the feature dialog follows and opens in the DEM's folder.
    dialogs.clear();
    dialogFolders.clear();
    choose = tif;
    QSignalSpy loaded(w.get(), &app::MainWindow::sceneLoaded);
    openDem->trigger();
    QCOMPARE(dialogs, (QStringList{"Open DEM", "Feature files (optional)"}));
    QCOMPARE(dialogFolders.at(1), QFileInfo(QString::fromStdString(sub)).canonicalFilePath());
    QVERIFY(loaded.wait(kLoadMs));
    QCOMPARE(w->currentRequest().scene.dem, sub + "/flat.tif");
    driver.stop();
}

void TestMainWindow::ringLabelsClearThePatch()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    app::RequestPanel* rp = w->requestPanel();
    // The patch straight north at 10 nmi: where a range ring's label would sit on it.
    rp->bearingSpin()->setValue(0.0);
    rp->rangeSpin()->setValue(10.0);
    ui::MapView* map = rp->mapView();
    map->frameRequest();
    QApplication::sendPostedEvents();
    const ui::MapViewport v = map->viewport();
    QFont bold = map->font();
    bold.setBold(true);
    const QRectF patch = map->painter().footprint(v).boundingRect();
    QVERIFY(!patch.isEmpty());
    const QPointF own = map->toScreen(w->currentRequest().patch.ownship.position);
    for (double nmi : {10.0, 20.0, 30.0, 40.0}) {
        const QRectF label = map->painter().ringLabelRect(v, nmi, bold);
        QVERIFY2(!label.intersects(patch), qPrintable(QString::number(nmi)));
        QVERIFY(!label.contains(own));
    }
    // The label stays on its ring: its anchor is 10 nmi from the aircraft (GeographicLib).
    const QRectF ten = map->painter().ringLabelRect(v, 10.0, bold);
    const core::LatLon at = map->toLatLon(QPointF(ten.left() - 4, ten.top() + QFontMetricsF(bold).ascent() + 4));
    const core::LatLon o = w->currentRequest().patch.ownship.position;
    double s12 = 0, azi1 = 0, azi2 = 0;
    GeographicLib::Geodesic::WGS84().Inverse(o.latDeg, o.lonDeg, at.latDeg, at.lonDeg, s12, azi1, azi2);
    QVERIFY2(std::abs(s12 / 1852.0 - 10.0) < 0.1, qPrintable(QString::number(s12 / 1852.0)));
}

void TestMainWindow::screenshotsForReadme()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(snapshot(*w));
    w->requestPanel()->rangeSpin()->setValue(14.0); // a second entry in the history strip
    QVERIFY(snapshot(*w));
    QApplication::sendPostedEvents();
    QTRY_VERIFY(w->sarPanel()->sarView()->isVisible());
    // The SAR view's surround is neutral grey, not the black of radar shadow.
    const QImage sar = w->sarPanel()->sarView()->grab().toImage();
    QCOMPARE(sar.pixelColor(3, 3), ui::SarView::surroundColour());
    const QImage shot = w->grab().toImage();
    QSet<QRgb> colours;
    for (int y = 0; y < shot.height(); y += 7)
        for (int x = 0; x < shot.width(); x += 7) colours.insert(shot.pixel(x, y));
    QVERIFY2(colours.size() > 100, qPrintable(QString::number(colours.size())));
    QVERIFY(shot.save(screenshotDir() + "/mainwindow.png"));
    // The trainee view (its own window) has its screenshots from test_trainee_lock.
    // A real scene with OpenStreetMap features (light hillshade, many features), when present.
    const QString data = test::sharedDataDir();
    if (!data.isEmpty() && QFileInfo::exists(data + "/monaco/N43E007.hgt.zip")) {
        QSignalSpy loaded(w.get(), &app::MainWindow::sceneLoaded);
        w->openScene(
            core::SceneRef{"", (data + "/monaco/N43E007.hgt.zip").toStdString(), {(data + "/monaco/monaco.osm.gz").toStdString()}});
        QVERIFY(loaded.wait(kLoadMs));
        QVERIFY(w->model()->setPatchCentre({43.7365, 7.4210})); // Monaco harbour, 24 nmi from the ownship
        w->requestPanel()->mapView()->frameRequest();
        QVERIFY(snapshot(*w));
        QApplication::sendPostedEvents();
        QVERIFY(w->grab().toImage().save(screenshotDir() + "/monaco.png"));
    } else {
        qInfo("%s: no Monaco screenshot", qPrintable(test::noDataMessage("monaco/N43E007.hgt.zip")));
    }
}

SARSNAP_TEST_MAIN(TestMainWindow, QApplication)
#include "test_mainwindow.moc"
