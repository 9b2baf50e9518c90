// Radar coverage and the navigation-update exercise in the real window under Xvfb: the coverage overlay follows the ownship (recomputed
// off the GUI thread) with the shadow prediction beside Request; the exercise tab driven as the
// instructor and a scripted trainee use it (record the request as a trial, mark a target with a
// click on the map, start the trial in the trainee view (its own window), click the answer on
// the image there, confirm, leave with the instructor's PIN):
// the reported error equals the geodesic distance (GeographicLib) between the clicked ground
// point and the target within half a pixel; the trainee sees no target position and no truth;
// the trial saved to a file and rendered by sarsnap-cli gives the image bytes the trainee saw.
// Screenshots for docs/images/: coverage.png, exercise_trainee.png, exercise_score.png.
#include "CoverageController.h"
#include "ExerciseController.h"
#include "InstructorPin.h"
#include "MainWindow.h"
#include "MapView.h"
#include "TargetImageView.h"
#include "TestSupport.h"
#include "TraineeDialogs.h"
#include "TraineeView.h"
#include "WindowFixture.h"
#include "exercise/ExerciseResults.h"
#include "output/SnapshotWriter.h"
#include "panels/ExercisePanel.h"
#include "panels/RequestPanel.h"
#include "panels/TrialAnswerView.h"
#include "patch/PatchGeometry.h"
#include "RequestModel.h"
#include "exercise/Exercise.h"
#include "scene/Scene.h"

#include <GeographicLib/Geodesic.hpp>
#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineF>
#include <QLineEdit>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>

using namespace sarsnap;
using test::kLoadMs;
using test::windowWithDefaultScene;

namespace {

QString screenshotDir()
{
    static const QString dir = QString::fromStdString(sarsnap::test::tempDir("screenshots_exercise"));
    return dir;
}

app::ExercisePanel* exercisePanel(app::MainWindow& w) { return w.findChild<app::ExercisePanel*>(); }

void showTab(app::MainWindow& w, QWidget* page)
{
    for (auto* tabs : w.findChildren<QTabWidget*>())
        if (tabs->indexOf(page) >= 0) tabs->setCurrentWidget(page);
}

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestExerciseGui : public QObject {
    Q_OBJECT
private slots:
    void coverageFollowsTheOwnship();
    void scriptedTrainee();
    void marksSnapToFeatures();
};

void TestExerciseGui::coverageFollowsTheOwnship()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    auto* cov = w->findChild<app::CoverageController*>();
    QVERIFY(cov);
    QTRY_VERIFY_WITH_TIMEOUT(!cov->busy() && cov->last().coverage, kLoadMs);
    const auto own = w->currentRequest().patch.ownship;
    QCOMPARE(cov->last().coverage->request.ownship.latDeg, own.position.latDeg);
    QVERIFY2(cov->predictionLabel()->text().contains("shadow"), qPrintable(cov->predictionLabel()->text()));
    // The prediction is the snapshot's own shadow stage at 128 pixels: compare with the shadow
    // fraction the predictor returns for the same request directly.
    const auto direct = app::predictPatch(*w->findChild<app::RequestModel*>()->scene(), w->currentRequest());
    QCOMPARE(cov->last().patchShadowFraction, direct.patchShadowFraction);
    // Lower the aircraft: the coverage is recomputed for the new altitude (the GUI keeps running).
    const int before = cov->jobsFinished();
    w->requestPanel()->altitudeSpin()->setValue(3000);
    QTRY_VERIFY_WITH_TIMEOUT(
        cov->jobsFinished() > before && !cov->busy() && cov->last().coverage && cov->last().coverage->request.altFt == 3000, kLoadMs);
    // Lower means less seen (same ground, same radius).
    QVERIFY(cov->last().coverage->seenFraction > 0);
    // The documentation's picture: low over the sea, where the ridges hide whole valleys; the map zoomed
    // out to the 40-nmi ring.
    auto* map = w->requestPanel()->mapView();
    map->frameRequest();
    map->zoomBy(0.45, QPointF(map->width() / 2.0, map->height() / 2.0));
    w->requestPanel()->altitudeSpin()->setValue(2500);
    QTRY_VERIFY_WITH_TIMEOUT(!cov->busy() && cov->last().coverage && cov->last().coverage->request.altFt == 2500, kLoadMs);
    QVERIFY(cov->last().coverage->seenFraction < 1.0);
    QApplication::sendPostedEvents();
    QVERIFY(w->grab().toImage().save(screenshotDir() + "/coverage.png"));
}

void TestExerciseGui::scriptedTrainee()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    auto* panel = exercisePanel(*w);
    QVERIFY(panel);
    showTab(*w, panel);
    auto* ctl = panel->controller();
    const QString dir = QString::fromStdString(sarsnap::test::tempDir("exercise_gui"));
    QFile::remove(dir + "/ex.results.csv");
    QFile::remove(dir + "/ex.results.jsonl");

    // Instructor: record the current request, mark a target by clicking the map at a point inside
    // the patch (a quarter of the way from the centre to the far-right corner).
    panel->trialNameEdit()->setText("town");
    QTest::mouseClick(panel->recordButton(), Qt::LeftButton);
    QCOMPARE(ctl->exercise().trials.size(), std::size_t(1));
    QVERIFY(panel->markOnMapCheck()->isChecked());
    const core::SnapshotRequest req = w->currentRequest();
    const core::PatchGeometry g(req.patch, req.limits);
    auto* map = w->requestPanel()->mapView();
    const core::LatLon aim = g.pixelToLatLon(req.patch.grid * 0.375, req.patch.grid * 0.625);
    panel->targetNameEdit()->setText("the crossroads");
    const core::LatLon patchBefore = w->currentRequest().patch.center;
    QTest::mouseClick(map, Qt::LeftButton, Qt::NoModifier, map->toScreen(aim).toPoint());
    QCOMPARE(ctl->exercise().trials[0].targets.size(), std::size_t(1));
    QCOMPARE(w->currentRequest().patch.center.latDeg, patchBefore.latDeg); // marking does not move the patch
    const core::LatLon target = ctl->exercise().trials[0].targets[0].position;
    // Saved to a file (the results go beside it).
    QVERIFY(panel->saveFile(dir + "/ex.json").isEmpty());

    // Trainee: the trial in the trainee view (its own window; leaving it needs the PIN).
    QVERIFY(app::setInstructorPin("2468"));
    panel->traineeEdit()->setText("trainee-7");
    QTest::mouseClick(panel->startButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(w->traineeView(), 10000);
    app::TraineeView* trainee = w->traineeWindow();
    QVERIFY(trainee && trainee->showingTrial());
    app::TrialAnswerView* answer = trainee->trialView();
    QTRY_VERIFY_WITH_TIMEOUT(answer->imageView()->hasImage(), kLoadMs);
    QTRY_VERIFY(trainee->isVisible() && answer->imageView()->isVisible());
    QVERIFY(!w->isVisible());                       // the instructor's window is out of reach
    QVERIFY(!panel->instructorSide()->isVisible()); // no target list, no positions
    QVERIFY(answer->promptLabel()->text().contains("the crossroads"));
    QVERIFY(!answer->promptLabel()->text().contains(QString::number(target.latDeg, 'f', 3)));
    // The trainee zooms, adjusts the gain and clicks a point (not the target: an error to score).
    answer->imageView()->setZoom(1.5);
    answer->gainSlider()->setValue(150);
    QApplication::sendPostedEvents();
    const QPointF aimPx(req.patch.grid * 0.5, req.patch.grid * 0.5); // (col, row): the patch centre
    const QPoint click = answer->imageView()->toWidget(aimPx).toPoint();
    QTest::mouseClick(answer->imageView(), Qt::LeftButton, Qt::NoModifier, click);
    QVERIFY(answer->imageView()->answer().has_value());
    QApplication::sendPostedEvents();
    QVERIFY(trainee->grab().toImage().save(screenshotDir() + "/exercise_trainee.png"));
    QSignalSpy answered(ctl, &app::ExerciseController::answered);
    QTest::mouseClick(answer->confirmButton(), Qt::LeftButton);
    QCOMPARE(answered.count(), 1);
    const core::TrialResult r = ctl->answers().back();
    // Oracle: the ground point under the clicked widget pixel (the view's own inverse gives the
    // image position; the geometry turns it into WGS84) and GeographicLib's geodesic distance.
    const QPointF clicked = answer->imageView()->toImage(QPointF(click));
    const core::LatLon ground = g.pixelToLatLon(clicked.y(), clicked.x());
    double s12 = 0, a1 = 0, a2 = 0;
    GeographicLib::Geodesic::WGS84().Inverse(ground.latDeg, ground.lonDeg, target.latDeg, target.lonDeg, s12, a1, a2);
    qInfo("error reported %.2f m (%.3f px), geodesic from the click %.2f m; pixel %.2f m", r.errorM, r.errorPx, s12, g.pixelSizeM());
    QVERIFY(std::abs(r.errorM - s12) <= 0.5 * g.pixelSizeM());
    QVERIFY(std::abs(r.errorPx - s12 / g.pixelSizeM()) <= 0.5);
    // And in pixels it is the distance on the image between the click and the target's pixel
    // (the patch frame is azimuthal equidistant about its centre: nearly a plane at this size).
    double tr = 0, tc = 0;
    g.latLonToPixel(target, tr, tc);
    const double onImagePx = std::hypot(tr - clicked.y(), tc - clicked.x());
    QVERIFY2(std::abs(r.errorPx - onImagePx) < 0.5, qPrintable(QString("%1 vs %2").arg(r.errorPx).arg(onImagePx)));
    QCOMPARE(r.gainSlope, 1.5);
    QCOMPARE(r.zoom, 1.5);
    QCOMPARE(r.trainee, std::string("trainee-7"));
    QVERIFY(!ctl->running());
    // Still the trainee view: no truth on the image, a word to hand back.
    QVERIFY(w->traineeView());
    QVERIFY(!panel->instructorSide()->isVisible());
    QVERIFY(answer->promptLabel()->text().contains("hand back"));

    // The answer is in both results files, read back.
    const auto csv = core::readResults((dir + "/ex.results.csv").toStdString());
    const auto jl = core::readResults((dir + "/ex.results.jsonl").toStdString());
    QCOMPARE(csv.size(), std::size_t(1));
    QCOMPARE(jl.size(), std::size_t(1));
    QCOMPARE(jl[0].errorM, r.errorM);

    // The instructor returns (the PIN): the truth and the answer are shown, and the score table.
    test::answerNextPin("2468");
    QVERIFY(w->leaveTraineeViewAsking());
    QTRY_VERIFY(panel->instructorSide()->isVisible());
    QCOMPARE(panel->resultsTable()->rowCount(), 1);
    QVERIFY(panel->promptLabel()->text().contains("truth"));
    QApplication::sendPostedEvents();
    QVERIFY(w->grab().toImage().save(screenshotDir() + "/exercise_score.png"));

    // The trial from the file, rendered by the command line, gives the bytes the trainee saw.
    const QString cli = qEnvironmentVariable("SARSNAP_CLI");
    QVERIFY(!cli.isEmpty());
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(cli, {"exercise", "render", dir + "/ex.json", "--out", dir + "/render"});
    QVERIFY(p.waitForFinished(kLoadMs));
    QVERIFY2(p.exitCode() == 0, p.readAll().constData());
    core::writeSnapshot(*ctl->snapshot(), (dir + "/seen").toStdString(), false);
    const QByteArray rendered = fileBytes(dir + "/render/01_town.png");
    QVERIFY(!rendered.isEmpty());
    QCOMPARE(rendered, fileBytes(dir + "/seen.png"));
}

void TestExerciseGui::marksSnapToFeatures()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    auto* panel = exercisePanel(*w);
    showTab(*w, panel);
    auto* ctl = panel->controller();
    QTest::mouseClick(panel->recordButton(), Qt::LeftButton);
    QCOMPARE(ctl->exercise().trials.size(), std::size_t(1));
    const core::SnapshotRequest req = w->currentRequest();
    // A building corner inside the patch, from the scene's own features.
    const auto scene = w->findChild<app::RequestModel*>()->scene();
    std::optional<core::LatLon> corner;
    for (const auto& f : scene->features())
        if (f.code == "building" && !f.rings.empty() && core::targetInPatch(req, f.rings[0][0])) {
            corner = f.rings[0][0];
            break;
        }
    QVERIFY2(corner, "the default patch holds buildings");
    auto* map = w->requestPanel()->mapView();
    map->frameRequest();
    map->zoomBy(8, map->toScreen(*corner)); // buildings several pixels wide
    QApplication::sendPostedEvents();
    const QPoint near = (map->toScreen(*corner) + QPointF(3, 2)).toPoint();
    const auto expect = panel->nearestFeatureVertex(QPointF(near));
    QVERIFY(expect);
    QTest::mouseClick(map, Qt::LeftButton, Qt::NoModifier, near);
    QCOMPARE(ctl->exercise().trials[0].targets.size(), std::size_t(1));
    const auto& t = ctl->exercise().trials[0].targets[0];
    // Snapped exactly onto a vertex of a building, within the 10-pixel reach of the click.
    QCOMPARE(t.position.latDeg, expect->first.latDeg);
    QCOMPARE(t.position.lonDeg, expect->first.lonDeg);
    QVERIFY(QLineF(map->toScreen(t.position), QPointF(near)).length() <= 10.0);
    QCOMPARE(QString::fromStdString(t.name), QString("building corner"));
    // Without snapping the clicked point itself is taken.
    panel->snapCheck()->setChecked(false);
    panel->targetNameEdit()->setText("free point");
    QTest::mouseClick(map, Qt::LeftButton, Qt::NoModifier, near);
    QCOMPARE(ctl->exercise().trials[0].targets.size(), std::size_t(2));
    const core::LatLon clicked = map->toLatLon(QPointF(near));
    QCOMPARE(ctl->exercise().trials[0].targets[1].position.latDeg, clicked.latDeg);
}

QTEST_MAIN(TestExerciseGui)
#include "test_exercise_gui.moc"
