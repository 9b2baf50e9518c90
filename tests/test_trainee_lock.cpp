// The trainee view is a lock: a window of its own holding only the allowed sensors and their
// display controls. Every key that switches tabs, pages or focus elsewhere in Qt (Ctrl+Tab,
// Ctrl+Shift+Tab, Ctrl+PgUp/PgDown, Alt+1..9, F1..F12, Alt+letter mnemonics, Tab and Shift+Tab)
// is pressed in it, from every control that takes focus, with the sensors page and with a
// trial's answer page in front: the set of visible widgets stays the same, all of it in the
// trainee's window, and nothing of the instructor's (map, correlation readout, workbench,
// caption) shows. Leaving needs the instructor's PIN: none set, no lock; empty or wrong, the lock
// stays (and after a few in a row, no PIN is taken for a while); the right one leaves. The trainee's display as a second window beside the station
// follows the snapshots. `sarsnap --help` answers without a display.
// Screenshots for the README: trainee.png, trainee_sar_ir.png, trainee_screen.png.
#include "ExerciseController.h"
#include "GainHistogram.h"
#include "InstructorPin.h"
#include "LinkedViews.h"
#include "MainWindow.h"
#include "MapView.h"
#include "panels/CorrelationPanel.h"
#include "panels/ExercisePanel.h"
#include "panels/RequestPanel.h"
#include "panels/SarPanel.h"
#include "panels/TrialAnswerView.h"
#include "panels/WorkbenchPanel.h"
#include "RequestModel.h"
#include "SarView.h"
#include "Settings.h"
#include "SnapshotController.h"
#include "Startup.h"
#include "TargetImageView.h"
#include "TestSupport.h"
#include "TraineeDialogs.h"
#include "TraineeView.h"
#include "WindowFixture.h"

#include <QApplication>
#include <QComboBox>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMouseEvent>
#include <QProcess>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

using namespace sarsnap;
using test::kLoadMs;
using test::windowWithDefaultScene;

namespace {

const QString kPin = QStringLiteral("K4711"); // not all hex digits: never found by chance in the stored hash

bool snapshot(app::MainWindow& w)
{
    QSignalSpy shown(&w, &app::MainWindow::snapshotShown);
    w.requestSnapshot();
    return shown.wait(kLoadMs);
}

QString screenshotDir()
{
    static const QString dir = QString::fromStdString(test::tempDir("trainee_screenshots"));
    return dir;
}

/// Every visible widget of every visible window, tooltips left out (they come and go with the
/// mouse and hold no data).
QSet<QWidget*> visibleWidgets()
{
    QSet<QWidget*> out;
    for (QWidget* top : QApplication::topLevelWidgets()) {
        if (!top->isVisible() || top->windowType() == Qt::ToolTip) continue;
        out << top;
        for (QWidget* c : top->findChildren<QWidget*>())
            if (c->isVisible()) out << c;
    }
    return out;
}

/// Whether `w` is `window` or inside it, across popups' parents too.
bool within(const QWidget* w, const QWidget* window)
{
    for (; w; w = w->parentWidget())
        if (w == window) return true;
    return false;
}

QString describe(QWidget* w) { return QString("%1 '%2'").arg(w->metaObject()->className(), w->objectName()); }

/// The instructor's widgets that hold the answers or change the scenario.
QList<QWidget*> instructorWidgets(app::MainWindow& w)
{
    QList<QWidget*> out{&w,
                        w.requestPanel(),
                        w.requestPanel()->mapView(),
                        w.correlationPanel(),
                        w.correlationPanel()->readout(),
                        w.sarPanel(),
                        w.sarPanel()->caption(),
                        w.sarPanel()->readout(),
                        w.views(),
                        w.exercisePanel()->instructorSide()};
    for (auto* wb : w.findChildren<app::WorkbenchPanel*>()) out << wb;
    return out;
}

struct Key {
    int key;
    Qt::KeyboardModifiers mods;
    QString name;
};

/// Every key combination that switches tabs, pages, menus or focus somewhere in Qt.
QList<Key> switchingKeys()
{
    QList<Key> keys{{Qt::Key_Tab, Qt::ControlModifier, "Ctrl+Tab"},
                    {Qt::Key_Backtab, Qt::ControlModifier | Qt::ShiftModifier, "Ctrl+Shift+Tab"},
                    {Qt::Key_Tab, Qt::ControlModifier | Qt::ShiftModifier, "Ctrl+Shift+Tab (as Tab)"},
                    {Qt::Key_PageUp, Qt::ControlModifier, "Ctrl+PgUp"},
                    {Qt::Key_PageDown, Qt::ControlModifier, "Ctrl+PgDown"},
                    {Qt::Key_Tab, Qt::NoModifier, "Tab"},
                    {Qt::Key_Backtab, Qt::ShiftModifier, "Shift+Tab"},
                    {Qt::Key_Escape, Qt::NoModifier, "Escape"},
                    {Qt::Key_Alt, Qt::NoModifier, "Alt alone (menu bar focus)"},
                    {Qt::Key_F10, Qt::NoModifier, "F10 (menu bar)"}};
    for (int i = 1; i <= 9; ++i) keys.push_back({Qt::Key_0 + i, Qt::AltModifier, QString("Alt+%1").arg(i)});
    for (int i = 1; i <= 12; ++i) {
        keys.push_back({Qt::Key_F1 + i - 1, Qt::NoModifier, QString("F%1").arg(i)});
        keys.push_back({Qt::Key_F1 + i - 1, Qt::ControlModifier, QString("Ctrl+F%1").arg(i)});
    }
    for (char c = 'A'; c <= 'Z'; ++c) keys.push_back({Qt::Key_A + (c - 'A'), Qt::AltModifier, QString("Alt+%1").arg(c)});
    // The instructor's own shortcuts: request, history, open, save, export, fit, quit.
    for (auto [k, m, n] :
         std::initializer_list<std::tuple<int, Qt::KeyboardModifiers, const char*>>{{Qt::Key_H, Qt::ControlModifier, "Ctrl+H"},
                                                                                    {Qt::Key_O, Qt::ControlModifier, "Ctrl+O"},
                                                                                    {Qt::Key_S, Qt::ControlModifier, "Ctrl+S"},
                                                                                    {Qt::Key_E, Qt::ControlModifier, "Ctrl+E"},
                                                                                    {Qt::Key_Q, Qt::ControlModifier, "Ctrl+Q"},
                                                                                    {Qt::Key_W, Qt::ControlModifier, "Ctrl+W"}})
        keys.push_back({k, m, n});
    return keys;
}

/// Presses every switching key from every focusable control of `window` (and the window
/// itself); after each, closes what popped up inside the window (a combo's list) and any PIN
/// question (F11: cancelled), and checks that nothing else became visible or went away.
void pressEverywhere(app::MainWindow& w, QWidget* window, const QSet<QWidget*>& expected)
{
    QList<QWidget*> targets{window};
    for (QWidget* c : window->findChildren<QWidget*>())
        if (c->isVisible() && c->isEnabled() && c->focusPolicy() != Qt::NoFocus) targets << c;
    int pinQuestions = 0, f11 = 0;
    for (QWidget* target : targets) {
        for (const Key& k : switchingKeys()) {
            window->activateWindow();
            target->setFocus(Qt::OtherFocusReason);
            if (k.key == Qt::Key_F11 && k.mods == Qt::NoModifier) {
                ++f11;
                test::cancelNextDialog("instructorPinDialog", &pinQuestions);
            }
            QTest::keyClick(target, static_cast<Qt::Key>(k.key), k.mods);
            QApplication::processEvents();
            if (QWidget* popup = QApplication::activePopupWidget()) {
                QVERIFY2(within(popup, window), qPrintable(k.name + ": " + describe(popup)));
                popup->close();
                QApplication::processEvents();
            }
            QVERIFY2(window->isVisible() && window->isFullScreen(), qPrintable(k.name));
            if (QWidget* f = QApplication::focusWidget())
                QVERIFY2(within(f, window), qPrintable(k.name + " moved the focus to " + describe(f)));
            const QSet<QWidget*> now = visibleWidgets();
            if (now != expected) {
                QStringList diff;
                for (QWidget* x : now - expected) diff << "+" + describe(x);
                for (QWidget* x : expected - now) diff << "-" + describe(x);
                QFAIL(qPrintable(QString("%1 from %2 changed what is visible: %3").arg(k.name, describe(target), diff.join(", "))));
            }
            for (QWidget* iw : instructorWidgets(w)) QVERIFY2(!iw->isVisible(), qPrintable(k.name + " showed " + describe(iw)));
            QVERIFY2(w.traineeView(), qPrintable(k.name));
        }
    }
    QCOMPARE(pinQuestions, f11); // F11 only asks; it never leaves by itself
    qInfo("%d keys from each of %d places", static_cast<int>(switchingKeys().size()), static_cast<int>(targets.size()));
    // Tab focus cycling: round and round, always inside the trainee's window.
    window->activateWindow();
    window->setFocus();
    for (int i = 0; i < 60; ++i) {
        QWidget* at = QApplication::focusWidget() ? QApplication::focusWidget() : window;
        QTest::keyClick(at, i < 30 ? Qt::Key_Tab : Qt::Key_Backtab, i < 30 ? Qt::NoModifier : Qt::ShiftModifier);
        if (QWidget* f = QApplication::focusWidget()) QVERIFY2(within(f, window), qPrintable("Tab reached " + describe(f)));
    }
    QCOMPARE(visibleWidgets(), expected);
}

/// F11 in `window` once it is active again (after a dialog, the X server without a window
/// manager gives the focus back only when asked).
void pressF11(QWidget* window)
{
    window->activateWindow();
    QTRY_VERIFY(QApplication::activeWindow() == window);
    QTest::keyClick(window, Qt::Key_F11);
}

/// Everything visible is the trainee's window or inside it.
void allInside(QWidget* window)
{
    for (QWidget* v : visibleWidgets()) QVERIFY2(within(v, window), qPrintable(describe(v) + " is visible outside the trainee's window"));
}

} // namespace

class TestTraineeLock : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void noPinNoLock();
    void sarAloneKeysReachNothingElse();
    void sarAndIrKeepTheSarControls();
    void trialAnswerPageIsLockedToo();
    void emptyOrWrongPinKeepsTheLock();
    void secondWindowFollowsTheSnapshots();
    void commandLine();
};

void TestTraineeLock::initTestCase()
{
    QApplication::setOrganizationName("sarsnap-test");
    QApplication::setApplicationName("sarsnap-test-trainee");
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

void TestTraineeLock::init() { QSettings().clear(); }

void TestTraineeLock::noPinNoLock()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(!app::instructorPinIsSet());
    // No PIN: no lock (its only way out would be open to the trainee as well).
    QVERIFY(!w->setTraineeView(true));
    QVERIFY(!w->traineeView());
    QVERIFY(!w->traineeWindow());
    // F11 asks the instructor to set one first; cancelled, nothing changes.
    int asked = 0;
    test::cancelNextDialog("setInstructorPinDialog", &asked);
    pressF11(w.get());
    QCOMPARE(asked, 1);
    QVERIFY(!w->traineeView());
    QVERIFY(!w->traineeAction()->isChecked());
    // Too short, or two entries that differ: refused, still no PIN.
    test::answerNextSetPin("12", "12", {}, &asked);
    pressF11(w.get());
    test::answerNextSetPin("1234", "1243", {}, &asked);
    pressF11(w.get());
    QCOMPARE(asked, 3);
    QVERIFY(!app::instructorPinIsSet());
    QVERIFY(!w->traineeView());
    // Set there and then: the lock is entered.
    test::answerNextSetPin(kPin, kPin, {}, &asked);
    pressF11(w.get());
    QCOMPARE(asked, 4);
    QVERIFY(app::instructorPinIsSet());
    QVERIFY(w->traineeView());
    QVERIFY(w->traineeWindow());
    // Stored salted and hashed: the PIN itself is nowhere in the settings.
    const QSettings s;
    const QByteArray salt = s.value(app::settings::kInstructorPinSalt).toByteArray();
    const QByteArray hash = s.value(app::settings::kInstructorPinHash).toByteArray();
    QCOMPARE(salt.size(), 32);
    QCOMPARE(hash.size(), 64);
    for (const QString& key : s.allKeys()) QVERIFY2(!s.value(key).toString().contains(kPin), qPrintable(key));
    // Another PIN gives another salt (the same PIN twice would too).
    QVERIFY(app::checkInstructorPin(kPin));
    QVERIFY(app::setInstructorPin(kPin));
    QVERIFY(QSettings().value(app::settings::kInstructorPinSalt).toByteArray() != salt);
    QVERIFY(app::checkInstructorPin(kPin));
    test::answerNextPin(kPin);
    QVERIFY(w->leaveTraineeViewAsking());
    QVERIFY(!w->traineeView());
    // Changing it asks for the current one first.
    int setAsked = 0;
    test::answerNextSetPin("9999", "9999", "0000", &setAsked);
    QVERIFY(!app::askToSetInstructorPin(w.get()));
    QVERIFY(app::checkInstructorPin(kPin));
    test::answerNextSetPin("9999", "9999", kPin, &setAsked);
    QVERIFY(app::askToSetInstructorPin(w.get()));
    QCOMPARE(setAsked, 2);
    QVERIFY(app::checkInstructorPin("9999"));
    QVERIFY(!app::checkInstructorPin(kPin));
}

void TestTraineeLock::sarAloneKeysReachNothingElse()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(snapshot(*w));
    QVERIFY(app::setInstructorPin(kPin));
    w->setTraineeSensors({0});
    const std::string before = core::requestToJson(w->currentRequest()).dump();
    const int runs = w->controller()->runsCompleted();
    // A control: in the instructor's window the same key events do switch tabs.
    const int tab = w->views()->currentIndex();
    QTest::keyClick(w->views(), Qt::Key_Tab, Qt::ControlModifier);
    QVERIFY(w->views()->currentIndex() != tab);
    QTest::keyClick(w->views(), Qt::Key_Backtab, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(w->views()->currentIndex(), tab);
    // A window of the station's own that hiding the station would leave: the floating history.
    w->historyDock()->setFloating(true);
    w->historyDock()->show();
    QTRY_VERIFY(w->historyDock()->isVisible());
    pressF11(w.get());
    QVERIFY(w->traineeView());
    app::TraineeView* t = w->traineeWindow();
    QVERIFY(t);
    QTRY_VERIFY(t->isVisible() && t->isFullScreen());
    QTRY_VERIFY(QApplication::activeWindow() == t);
    QVERIFY(!w->isVisible());
    // Its own tree: not a child of the instructor's window.
    QVERIFY(!within(t, w.get()));
    QVERIFY(!t->parentWidget());
    allInside(t);
    // The SAR with its display controls: gain and contrast; the look arrow without its bearing.
    QVERIFY(t->sarView()->isVisible() && t->sarView()->hasImage());
    QVERIFY(t->sarGainSlider()->isVisible() && t->sarGainSlider()->isEnabled());
    QVERIFY(t->contrastSpin()->isVisible());
    QVERIFY(!t->linkedViews()->isVisible());
    QVERIFY(!t->paletteBox()->isVisible());
    QCOMPARE(t->sarView()->lookLabel(), QString("radar look"));
    QCOMPARE(t->snapshot(), w->currentSnapshot());
    // The cursor gives range and azimuth, never a layer value.
    QApplication::sendPostedEvents();
    const QPoint centre = t->sarView()->imageRect().center().toPoint();
    QMouseEvent move(QEvent::MouseMove, QPointF(centre), t->sarView()->mapToGlobal(QPointF(centre)), Qt::NoButton, Qt::NoButton,
                     Qt::NoModifier);
    QApplication::sendEvent(t->sarView(), &move);
    const QString readout = t->readout()->text();
    QVERIFY2(readout.contains("range") && readout.contains("azimuth"), qPrintable(readout));
    for (const char* answer : {"reflectivity", "elevation", "height", "I.N", "shadow", "lit", "final", "row", "lat"})
        QVERIFY2(!readout.contains(answer), qPrintable(readout));
    QTRY_VERIFY(t->isFullScreen());
    QApplication::sendPostedEvents();
    QVERIFY(t->grab().toImage().save(screenshotDir() + "/trainee.png"));
    // The trainee's gain is the trainee's display: brighter on screen, the request untouched.
    const QImage dim = t->sarView()->displayed().copy();
    t->sarGainSlider()->setValue(t->sarGainSlider()->value() + 40);
    QVERIFY(t->sarView()->displayed() != dim);
    QCOMPARE(core::requestToJson(w->currentRequest()).dump(), before);

    const QSet<QWidget*> expected = visibleWidgets();
    pressEverywhere(*w, t, expected);
    // Nothing was requested or changed by any of it.
    QVERIFY(!w->controller()->busy());
    QCOMPARE(w->controller()->runsCompleted(), runs);
    QCOMPARE(core::requestToJson(w->currentRequest()).dump(), before);
    // A window manager's close is no way out either.
    t->close();
    QVERIFY(t->isVisible());
    QVERIFY(w->traineeView());
    QVERIFY(!w->historyDock()->isVisible());
    // Back with the PIN: the floating history comes back too.
    test::answerNextPin(kPin);
    QVERIFY(w->leaveTraineeViewAsking());
    QTRY_VERIFY(w->isVisible() && w->historyDock()->isVisible() && w->historyDock()->isFloating());
}

void TestTraineeLock::sarAndIrKeepTheSarControls()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(snapshot(*w));
    QVERIFY(app::setInstructorPin(kPin));
    // The instructor allows SAR and infrared, not the visual view.
    w->setTraineeSensors({0, 2});
    QSignalSpy updated(w->correlationPanel(), &app::CorrelationPanel::viewsUpdated);
    QVERIFY(w->setTraineeView(true));
    app::TraineeView* t = w->traineeWindow();
    QVERIFY(t);
    QTRY_VERIFY(t->isVisible() && t->isFullScreen());
    // Visual and IR are worked out though the correlation tab is not on screen.
    QVERIFY(updated.count() > 0 || updated.wait(60000));
    QCOMPARE(t->linkedViews()->shown(), (std::vector<int>{0, 2}));
    QCOMPARE(t->linkedViews()->viewRects().size(), std::size_t(2));
    QVERIFY(!t->sarView()->isVisible());
    // The SAR keeps its receiver gain and contrast beside the IR's controls.
    QVERIFY(t->sarGainSlider()->isVisible() && t->sarGainSlider()->isEnabled());
    QVERIFY(t->contrastSpin()->isVisible() && t->contrastSpin()->isEnabled());
    QVERIFY(t->paletteBox()->isVisible());
    for (int i = 0; i < t->viewModeBox()->count(); ++i)
        QVERIFY2(!t->viewModeBox()->itemText(i).contains("Visual"), qPrintable(t->viewModeBox()->itemText(i)));
    QVERIFY(t->viewModeBox()->findText("Swipe SAR | IR") >= 0);
    allInside(t);
    QApplication::sendPostedEvents();
    // Both shown views hold their images; the SAR's gain acts on the SAR view.
    QImage shot = t->linkedViews()->grab().toImage();
    const auto rects = t->linkedViews()->viewRects();
    auto meanGrey = [](const QImage& img) {
        double sum = 0;
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x) sum += qGray(img.pixel(x, y));
        return sum / (double(img.width()) * img.height());
    };
    for (const QRectF& r : rects) QVERIFY2(meanGrey(shot.copy(r.toRect())) > 5.0, "a shown view is empty");
    const double sarBefore = meanGrey(shot.copy(rects[0].toRect()));
    t->sarGainSlider()->setValue(t->sarGainSlider()->value() + 40);
    QApplication::sendPostedEvents();
    shot = t->linkedViews()->grab().toImage();
    QVERIFY2(meanGrey(shot.copy(rects[0].toRect())) > sarBefore + 5, "the SAR gain did not brighten the SAR view");
    t->sarGainSlider()->setValue(t->sarGainSlider()->value() - 40);
    QApplication::sendPostedEvents();
    QVERIFY(t->grab().toImage().save(screenshotDir() + "/trainee_sar_ir.png"));

    const QSet<QWidget*> expected = visibleWidgets();
    pressEverywhere(*w, t, expected);
    test::answerNextPin(kPin);
    QVERIFY(w->leaveTraineeViewAsking());
    QVERIFY(!w->traineeView());
    QVERIFY(w->isVisible());
    QVERIFY(!w->traineeWindow());
}

void TestTraineeLock::trialAnswerPageIsLockedToo()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(snapshot(*w));
    QVERIFY(app::setInstructorPin(kPin));
    app::ExercisePanel* panel = w->exercisePanel();
    app::ExerciseController* ctl = panel->controller();
    QCOMPARE(ctl->recordTrial("centre"), 0);
    QVERIFY(ctl->addTarget(0, "the patch centre", w->currentRequest().patch.center).isEmpty());
    panel->trialList()->setCurrentRow(0);
    // Starting the trial puts it in the locked trainee view, on the answer page.
    QTest::mouseClick(panel->startButton(), Qt::LeftButton);
    QVERIFY(w->traineeView());
    app::TraineeView* t = w->traineeWindow();
    QVERIFY(t && t->showingTrial());
    QTRY_VERIFY_WITH_TIMEOUT(t->trialView()->imageView()->hasImage(), kLoadMs);
    QTRY_VERIFY(t->isVisible() && t->isFullScreen());
    QVERIFY(t->trialView()->promptLabel()->text().contains("the patch centre"));
    allInside(t);
    const QSet<QWidget*> expected = visibleWidgets();
    pressEverywhere(*w, t, expected);
    QVERIFY(t->showingTrial());
    QVERIFY(ctl->running());
    // The trainee still answers on the image.
    const int N = w->currentRequest().patch.grid;
    QTest::mouseClick(t->trialView()->imageView(), Qt::LeftButton, Qt::NoModifier,
                      t->trialView()->imageView()->toWidget(QPointF(N * 0.5, N * 0.5)).toPoint());
    QVERIFY(t->trialView()->confirmButton()->isEnabled());
    QSignalSpy answered(ctl, &app::ExerciseController::answered);
    QTest::mouseClick(t->trialView()->confirmButton(), Qt::LeftButton);
    QCOMPARE(answered.count(), 1);
    QVERIFY(!ctl->running());
    QVERIFY(ctl->answers().back().errorPx < 1.0);
    QVERIFY(t->trialView()->promptLabel()->text().contains("hand back to the instructor"));
    QVERIFY(w->traineeView());
    test::answerNextPin(kPin);
    QVERIFY(w->leaveTraineeViewAsking());
    QTRY_VERIFY(panel->instructorSide()->isVisible());
    QVERIFY(panel->promptLabel()->text().contains("truth"));
}

void TestTraineeLock::emptyOrWrongPinKeepsTheLock()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(app::setInstructorPin(kPin));
    QVERIFY(w->setTraineeView(true));
    app::TraineeView* t = w->traineeWindow();
    QTRY_VERIFY(t->isVisible());
    QTRY_VERIFY(QApplication::activeWindow() == t);
    // F11 in the trainee's window asks for the PIN; empty, wrong or cancelled: locked.
    int asked = 0;
    app::setWrongPinHoldOff(3, 1500);
    auto wrong = [&](const QStringList& pins) {
        for (const QString& pin : pins) {
            test::answerNextPin(pin, &asked);
            pressF11(t);
            QVERIFY2(w->traineeView(), qPrintable(pin));
            QVERIFY(t->isVisible());
            QVERIFY(!w->isVisible());
        }
    };
    wrong({QString(), "0000", "K4712"});
    QCOMPARE(asked, 3);
    // Three wrong in a row: the question stands but takes no PIN for a while, not even the right one.
    QString held;
    bool heldOpen = true;
    test::onNextDialog("instructorPinDialog", [&](QDialog* d) {
        held = d->findChild<QLabel*>("pinWait")->text();
        heldOpen = d->findChild<QLineEdit*>("pin")->isEnabled();
        d->reject();
    });
    pressF11(t);
    QVERIFY2(held.contains("wait"), qPrintable(held));
    QVERIFY(!heldOpen);
    test::answerNextPin(kPin, &asked);
    pressF11(t);
    QVERIFY(w->traineeView());
    QTest::qWait(1700);
    wrong({"K47111", " K4711", "k4711"});
    QCOMPARE(asked, 7);
    QTest::qWait(1700);
    app::setWrongPinHoldOff(5, 60000);
    test::cancelNextDialog("instructorPinDialog", &asked);
    pressF11(t);
    QCOMPARE(asked, 8);
    QVERIFY(w->traineeView());
    QVERIFY(!app::checkInstructorPin(QString()));
    // What the question says: nothing of what is behind it.
    QString question;
    test::onNextDialog("instructorPinDialog", [&question](QDialog* d) {
        for (QLabel* l : d->findChildren<QLabel*>()) question += l->text() + " ";
        question += d->windowTitle();
        d->reject();
    });
    pressF11(t);
    QVERIFY2(question.contains("PIN"), qPrintable(question));
    for (const char* word : {"map", "request", "layer", "instructor's", "scene"})
        QVERIFY2(!question.contains(word, Qt::CaseInsensitive), qPrintable(question));
    // The right one leaves.
    QSignalSpy changed(w.get(), &app::MainWindow::traineeViewChanged);
    test::answerNextPin(kPin, &asked);
    pressF11(t);
    QCOMPARE(asked, 9);
    QVERIFY(!w->traineeView());
    QCOMPARE(changed.count(), 1);
    QTRY_VERIFY(w->isVisible());
    QVERIFY(w->requestPanel()->mapView()->isVisible());
    QVERIFY(w->requestAction()->isEnabled());
    QTRY_VERIFY(!w->traineeWindow());
}

void TestTraineeLock::secondWindowFollowsTheSnapshots()
{
    auto w = windowWithDefaultScene();
    QVERIFY(w);
    QVERIFY(snapshot(*w));
    // No PIN needed: the instructor's station stays open beside it.
    QVERIFY(!app::instructorPinIsSet());
    QVERIFY(!w->showTraineeScreen(QGuiApplication::screens().size())); // no such screen
    QVERIFY(!w->traineeScreen());
    // The View menu offers each screen.
    QMenu* display = nullptr;
    for (QAction* top : w->menuBar()->actions())
        if (top->menu())
            for (QAction* a : top->menu()->actions())
                if (a->menu() && a->text().contains("Trainee") && a->text().contains("display")) display = a->menu();
    QVERIFY(display);
    emit display->aboutToShow();
    QAction* onOne = nullptr;
    for (QAction* a : display->actions())
        if (a->text().startsWith("Trainee display on screen 1")) onOne = a;
    QVERIFY(onOne);
    onOne->trigger();
    app::TraineeView* t = w->traineeScreen();
    QVERIFY(t);
    QTRY_VERIFY(t->isVisible() && t->isFullScreen());
    QVERIFY(!w->traineeView()); // not the lock: the instructor works on
    QVERIFY(w->isVisible());
    QVERIFY(!t->parentWidget());
    QCOMPARE(t->snapshot(), w->currentSnapshot());
    // A new snapshot on the station is on the trainee's screen at once.
    w->requestPanel()->rangeSpin()->setValue(w->requestPanel()->rangeSpin()->value() + 2.0);
    QVERIFY(snapshot(*w));
    QCOMPARE(t->snapshot(), w->currentSnapshot());
    QVERIFY(t->sarView()->hasImage());
    // The instructor's choice of sensors follows as well.
    w->setTraineeSensors({0, 2});
    QCOMPARE(t->sensors(), (std::vector<int>{0, 2}));
    QTRY_VERIFY_WITH_TIMEOUT(t->linkedViews()->isVisible(), 10000);
    w->setTraineeSensors({0});
    QVERIFY(t->sarView()->isVisible());
    QApplication::sendPostedEvents();
    QVERIFY(t->grab().toImage().save(screenshotDir() + "/trainee_screen.png"));
    // Closing it is the instructor's (or the PIN's at the trainee's screen: none set, no way).
    t->close();
    QVERIFY(t->isVisible());
    test::cancelNextDialog("instructorPinDialog");
    pressF11(t);
    QVERIFY(w->traineeScreen());
    w->closeTraineeScreen();
    QTRY_VERIFY(!w->traineeScreen());
}

void TestTraineeLock::commandLine()
{
    auto parse = [](const QStringList& args, QString* error) {
        QCommandLineParser p;
        app::addStartOptions(p);
        if (!p.parse(app::withoutQtOptions(args))) {
            *error = p.errorText();
            return std::optional<app::StartOptions>{};
        }
        return app::startOptions(p, error);
    };
    QString error;
    auto o = parse({"sarsnap", "--trainee-screen", "2", "scene.json"}, &error);
    QVERIFY(o);
    QCOMPARE(o->traineeScreen, 2);
    QCOMPARE(o->scenes, QStringList{"scene.json"});
    // Qt's own options are QApplication's, not errors.
    o = parse({"sarsnap", "-platform", "xcb", "--trainee-screen", "1", "-style=Fusion", "-reverse", "x.json"}, &error);
    QVERIFY2(o, qPrintable(error));
    QCOMPARE(o->traineeScreen, 1);
    QCOMPARE(o->scenes, QStringList{"x.json"});
    o = parse({"sarsnap"}, &error);
    QVERIFY(o);
    QCOMPARE(o->traineeScreen, 0);
    for (const char* bad : {"0", "-1", "two"}) {
        error.clear();
        QVERIFY(!parse({"sarsnap", "--trainee-screen", bad}, &error));
        QVERIFY2(error.contains("trainee-screen"), qPrintable(error));
    }
    // --help, --version and a wrong option answer without any display.
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    env.remove("WAYLAND_DISPLAY");
    env.remove("QT_QPA_PLATFORM");
    for (const auto& [args, code, wanted] :
         std::initializer_list<std::tuple<QStringList, int, const char*>>{{{"--help"}, 0, "--trainee-screen"},
                                                                          {{"--version"}, 0, "sarsnap"},
                                                                          {{"--no-such-option"}, 1, "no-such-option"},
                                                                          {{"--trainee-screen", "x"}, 2, "trainee-screen"}}) {
        QProcess p;
        p.setProcessEnvironment(env);
        p.start(SARSNAP_GUI, args);
        QVERIFY(p.waitForFinished(30000));
        const QString out = QString::fromLocal8Bit(p.readAllStandardOutput() + p.readAllStandardError());
        QVERIFY2(p.exitStatus() == QProcess::NormalExit, qPrintable(args.join(' ') + ": " + out));
        QVERIFY2(p.exitCode() == code, qPrintable(args.join(' ') + QString(": exit %1: ").arg(p.exitCode()) + out));
        QVERIFY2(out.contains(wanted), qPrintable(out));
    }
}

QTEST_MAIN(TestTraineeLock)
#include "test_trainee_lock.moc"
