// The workbench's tuning panels in the real window under Xvfb: each editor of the experimenter's
// workbench changes exactly its request field (the request JSON before and after differs in that
// field only); an accepted edit re-runs only the stages after it; invalid entries (a kernel of
// zeros, text that is not a number, a TLU entry out of range, crossed blur thresholds) are
// refused with sim_core's own validation message and the image stays; the far-shore edit
// changes the incidence image only where far shore acts, the TLU edit only lit pixels; and after
// edits in every panel the session saved from the GUI gives the same image bytes from
// `sarsnap-cli snapshot --params`. Screenshots for docs/images/: workbench.png, workbench_ab.png.
#include "CurveEditor.h"
#include "KernelEditor.h"
#include "MainWindow.h"
#include "NoiseHistogram.h"
#include "RequestModel.h"
#include "SnapshotController.h"
#include "SquintDial.h"
#include "TestSupport.h"
#include "WindowFixture.h"
#include "panels/WorkbenchPanel.h"
#include "panels/workbench/RadarModeTableModel.h"
#include "panels/ThermalEditor.h"
#include "panels/ABComparePanel.h"
#include "panels/HistoryModel.h"
#include "panels/HistoryPanel.h"
#include "panels/CorrelationPanel.h"
#include "panels/SarPanel.h"
#include "panels/SweepDialog.h"
#include "LinkedViews.h"
#include "study/EffectPreset.h"
#include "study/ImageStats.h"
#include <gdal_priv.h>

#include <QEventLoop>
#include <QFileInfo>
#include <QTimer>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include "base/HugePageLayers.h"
#include "base/Memory.h"
#include "sar/RequestValidation.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QSpinBox>
#include <QSplitter>
#include <QListWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QStackedWidget>
#include <QTabWidget>
#include <QFont>
#include <QTableView>
#include <QTableWidget>
#include <QTest>

#include <opencv2/imgcodecs.hpp>

#include <QElapsedTimer>
#include "SarView.h"
#include <algorithm>
#include <map>
#include <set>

using namespace sarsnap;
using test::windowWithDefaultScene;

namespace {

/// Every leaf of a JSON value by its path ("params.blur.smallKernel[2]").
void flatten(const nlohmann::json& j, const std::string& path, std::map<std::string, std::string>& out)
{
    if (j.is_object()) {
        for (auto it = j.begin(); it != j.end(); ++it) flatten(it.value(), path.empty() ? it.key() : path + "." + it.key(), out);
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i) flatten(j[i], path + "[" + std::to_string(i) + "]", out);
        if (j.empty()) out[path] = "[]";
    } else {
        out[path] = j.dump();
    }
}

/// The leaf paths that differ between two requests, with array indices dropped
/// ("params.blur.smallKernel") so that a resized kernel names its field once.
std::set<std::string> changedFields(const core::SnapshotRequest& a, const core::SnapshotRequest& b)
{
    std::map<std::string, std::string> fa, fb;
    flatten(core::requestToJson(a), "", fa);
    flatten(core::requestToJson(b), "", fb);
    std::set<std::string> keys;
    for (const auto& [k, v] : fa) keys.insert(k);
    for (const auto& [k, v] : fb) keys.insert(k);
    std::set<std::string> changed;
    for (const std::string& k : keys) {
        const auto ia = fa.find(k), ib = fb.find(k);
        if (ia == fa.end() || ib == fb.end() || ia->second != ib->second) changed.insert(k.substr(0, k.find('[')));
    }
    return changed;
}

QString show(const std::set<std::string>& s)
{
    QStringList l;
    for (const auto& x : s) l << QString::fromStdString(x);
    return l.join(", ");
}

QString screenshotDir()
{
    static const QString dir = QString::fromStdString(test::tempDir("screenshots_workbench"));
    return dir;
}

} // namespace

class TestWorkbenchGui : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void everyPageFitsBesideThePreview();
    void everyScalarFieldHasAnEditorWithItsRange();
    void eachEditorChangesOnlyItsField();
    void invalidEntriesAreRefused();
    void editsReRunOnlyLaterStages();
    void effectsActOnlyWhereTheyShould();
    void guiSessionMatchesCliBytes();
    void presets();
    void abComparison();
    void sweepDialog();
    void irMaterials();
    void modeTableRows();
    void editToDisplayAt1024();
    void cleanupTestCase() { w_.reset(); }

private:
    /// Requests a snapshot of the current request and waits until it is shown.
    bool snapshotNow();
    /// Waits until the shown snapshot is of the model's current request and nothing runs.
    bool settle();
    /// Types `text` into a cell of the noise page's radar-mode table (row -1: the selected row,
    /// the current mode's); returns whether the model took it.
    bool editModeCell(int row, int column, const QString& text);
    std::unique_ptr<app::MainWindow> w_;
    app::WorkbenchPanel* bench_ = nullptr;
};

bool TestWorkbenchGui::snapshotNow()
{
    QSignalSpy shown(w_.get(), &app::MainWindow::snapshotShown);
    w_->requestSnapshot();
    return shown.wait(test::kLoadMs) && settle();
}

bool TestWorkbenchGui::editModeCell(int row, int column, const QString& text)
{
    app::RadarModeTableModel* m = bench_->modeModel();
    if (row < 0) row = bench_->modeTable()->currentIndex().row();
    return m->setData(m->index(row, column), text, Qt::EditRole);
}

bool TestWorkbenchGui::settle()
{
    for (int i = 0; i < 1200; ++i) {
        const auto s = w_->currentSnapshot();
        if (s && !w_->controller()->busy() && app::requestKey(s->request) == app::requestKey(w_->model()->request())) return true;
        QTest::qWait(50);
    }
    const auto s = w_->currentSnapshot();
    qWarning() << "not settled: busy" << w_->controller()->busy() << "differs in"
               << (s ? show(changedFields(s->request, w_->model()->request())) : QString("no snapshot"));
    return false;
}

void TestWorkbenchGui::initTestCase()
{
    core::retainLayerMemory(); // as main() does: the workstation's own allocator settings (base/Memory.h)
    w_ = windowWithDefaultScene();
    QVERIFY(w_);
    bench_ = w_->findChild<app::WorkbenchPanel*>();
    QVERIFY(bench_);
    w_->views()->setCurrentWidget(bench_);
    QVERIFY(snapshotNow());
    QVERIFY(bench_->snapshot());
}

void TestWorkbenchGui::everyPageFitsBesideThePreview()
{
    // At the window's first layout every page is as narrow as the space beside the preview: no
    // horizontal scroll bar, no note cut off at the right (combo boxes are sized by a short text,
    // their popups show whole items).
    for (int i = 0; i < bench_->sections()->count(); ++i) {
        bench_->sections()->setCurrentIndex(i);
        QTest::qWait(50);
        auto* area = qobject_cast<QScrollArea*>(bench_->sections()->widget(i));
        QVERIFY(area && area->widget());
        const int need = area->widget()->minimumSizeHint().width(), have = area->viewport()->width();
        QVERIFY2(
            need <= have,
            qPrintable(QString("page %1 (%2) needs %3 px, has %4").arg(i).arg(bench_->sectionList()->item(i)->text()).arg(need).arg(have)));
        QVERIFY2(!area->horizontalScrollBar()->isVisible(), qPrintable(bench_->sectionList()->item(i)->text()));
    }
    bench_->sections()->setCurrentIndex(0);
}

void TestWorkbenchGui::everyScalarFieldHasAnEditorWithItsRange()
{
    // Every number, whole number, switch and choice of the request has an editor in the window
    // (marked with its path, property "requestField"), offering exactly the field's range, or
    // values inside it, or its choices. The fields below are edited another way, for the reason
    // given; a new field must get an editor or a line here.
    const std::map<std::string, const char*> otherEditor = {
        {"ownship.lat", "placed on the map (drag the aircraft) and by range and bearing"},
        {"ownship.lon", "placed on the map (drag the aircraft) and by range and bearing"},
        {"seed", "the noise page's seed box (a QSpinBox holds 0..2^31-1 of the 0..2^53 allowed)"},
        {"maxRangeNmi", "the radar's limit: a scene or request-file setting; the range box edits the distance within it"},
        {"params.shadow.smoothRows", "the shadow kernel editor's size, limited to the field's maximum"},
        {"params.shadow.smoothCols", "the shadow kernel editor's size, limited to the field's maximum"},
        {"params.blur.largeRows", "the large kernel editor's size, limited to the field's maximum"},
        {"params.blur.largeCols", "the large kernel editor's size, limited to the field's maximum"},
        {"params.blur.smallRows", "the small kernel editor's size, limited to the field's maximum"},
        {"params.blur.smallCols", "the small kernel editor's size, limited to the field's maximum"},
        {"params.gain.intercept", "the gain slider (about a pixel per grey level over the fine middle)"},
        {"environment.band", "the correlation tab's band box, which also sets the IR view's palette range"},
    };
    std::map<QString, QWidget*> editors;
    for (QWidget* w : w_->findChildren<QWidget*>())
        if (const QVariant p = w->property("requestField"); p.isValid()) {
            QVERIFY2(!editors.count(p.toString()), qPrintable("two editors for " + p.toString()));
            editors[p.toString()] = w;
        }
    QStringList missing;
    for (const core::RequestField& f : core::requestFields()) {
        if (!f.isScalar() || otherEditor.count(f.path)) continue;
        const QString name = QString::fromStdString(f.path);
        QWidget* editor = editors.count(name) ? editors[name] : nullptr;
        if (!editor) {
            missing << name;
            continue;
        }
        // A special value (-1: the radar mode's) may be offered by the box or by a toggle beside it.
        const double lowest = f.special ? std::min(f.min, *f.special) : f.min;
        if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) {
            QVERIFY2(f.type == core::FieldType::Number, qPrintable(name));
            QVERIFY2(d->minimum() == lowest || (f.special && d->minimum() == f.min), qPrintable(name));
            QCOMPARE(d->maximum(), f.max);
        } else if (auto* i = qobject_cast<QSpinBox*>(editor)) {
            QVERIFY2(f.type == core::FieldType::Integer, qPrintable(name));
            QVERIFY2(i->minimum() == static_cast<int>(lowest) || (f.special && i->minimum() == static_cast<int>(f.min)), qPrintable(name));
            QCOMPARE(i->maximum(), static_cast<int>(f.max));
        } else if (qobject_cast<QCheckBox*>(editor)) {
            QVERIFY2(f.type == core::FieldType::Boolean, qPrintable(name));
        } else if (auto* c = qobject_cast<QComboBox*>(editor)) {
            if (f.type == core::FieldType::Choice) {
                QCOMPARE(static_cast<std::size_t>(c->count()), f.choices.size());
            } else {
                QVERIFY2(f.isNumeric() && c->count() > 0, qPrintable(name));
                for (int k = 0; k < c->count(); ++k) QVERIFY2(core::inRange(f, c->itemData(k).toDouble()), qPrintable(name));
            }
        } else {
            QFAIL(qPrintable(name + ": an editor of an unexpected kind: " + editor->metaObject()->className()));
        }
    }
    QVERIFY2(missing.isEmpty(), qPrintable("no editor for: " + missing.join(", ")));
}

void TestWorkbenchGui::eachEditorChangesOnlyItsField()
{
    struct Edit {
        std::string field; ///< the only field allowed to change
        std::function<void()> act;
    };
    auto spin = [this](const char* name, double v) {
        return [this, name, v] {
            if (auto* d = bench_->findChild<QDoubleSpinBox*>(name)) d->setValue(v);
            else if (auto* i = bench_->findChild<QSpinBox*>(name)) i->setValue(static_cast<int>(v));
            else QFAIL(qPrintable(QString("no editor for %1").arg(name)));
        };
    };
    auto toggle = [this](const char* name) {
        return [this, name] {
            auto* c = bench_->findChild<QCheckBox*>(name);
            QVERIFY2(c, name);
            c->toggle();
        };
    };
    const std::vector<Edit> edits = {
        {"params.farShore.pixels", spin("params.farShore.pixels", 5)},
        {"params.farShore.shift", spin("params.farShore.shift", 2)},
        {"params.farShore.waterThreshold", spin("params.farShore.waterThreshold", 4)},
        {"params.farShore.waterSource", [this] { emit bench_->waterSourceCombo()->activated(2); }},
        {"params.farShore.waterSource", [this] { emit bench_->waterSourceCombo()->activated(0); }},
        {"params.farShore.enabled", toggle("params.farShore.enabled")},
        {"params.farShore.enabled", toggle("params.farShore.enabled")},
        {"params.brightening.stepM", spin("params.brightening.stepM", 3.5)},
        {"params.brightening.pixels", spin("params.brightening.pixels", 3)},
        {"params.brightening.shift", spin("params.brightening.shift", 2)},
        {"params.brightening.enabled", toggle("params.brightening.enabled")},
        {"params.brightening.enabled", toggle("params.brightening.enabled")},
        {"params.blur.narrowBelowDeg", spin("params.blur.narrowBelowDeg", 20)},
        {"params.blur.noneAboveDeg", spin("params.blur.noneAboveDeg", 65)},
        {"params.blur.smallKernel", [this] { bench_->smallKernel()->editWeight(0, 1, 0.5); }},
        {"params.blur.largeKernel", [this] { bench_->largeKernel()->editWeight(2, 3, 0.1); }},
        {"params.incidence.k1", spin("params.incidence.k1", 0.25)},
        {"params.incidence.k2", spin("params.incidence.k2", 1.25)},
        {"params.incidence.collimated", toggle("params.incidence.collimated")},
        {"params.incidence.collimated", toggle("params.incidence.collimated")},
        {"params.incidence.tlu", [this] { bench_->tluEditor()->editValue(7, 0.3); }},
        {"params.noise.sigma", [this] { editModeCell(-1, app::RadarModeTableModel::Sigma, "7.5"); }},
        {"params.noise.threshold", [this] { editModeCell(-1, app::RadarModeTableModel::Threshold, "20"); }},
        {"seed", [this] { bench_->seedSpin()->setValue(42); }},
        {"params.shadow.rays", spin("params.shadow.rays", 12)},
        {"params.shadow.intrapatchGrid", spin("params.shadow.intrapatchGrid", 64)},
        {"params.shadow.kFactor", spin("params.shadow.kFactor", 1.2)},
        {"params.shadow.raySamplesPerPost", spin("params.shadow.raySamplesPerPost", 1.5)},
        {"params.shadow.curvature", toggle("params.shadow.curvature")},
        {"params.shadow.curvature", toggle("params.shadow.curvature")},
        {"params.shadow.reportDistance", toggle("params.shadow.reportDistance")},
        {"params.shadow.smoothKernel", [this] { bench_->smoothKernel()->editWeight(1, 1, 0.3); }},
        {"params.planView.texture", toggle("params.planView.texture")},
        {"params.planView.texture", toggle("params.planView.texture")},
        {"params.shadow.sweep", [this] { emit bench_->sweepCombo()->activated(bench_->sweepCombo()->currentIndex() == 1 ? 2 : 1); }},
        {"params.shadow.sweep", [this] { emit bench_->sweepCombo()->activated(bench_->sweepCombo()->currentIndex() == 1 ? 2 : 1); }},
        {"params.planView.supersample", spin("params.planView.supersample", 2)},
        {"params.planView.supersample", spin("params.planView.supersample", 1)},
    };
    for (const Edit& e : edits) {
        const core::SnapshotRequest before = w_->model()->request();
        e.act();
        const std::set<std::string> changed = changedFields(before, w_->model()->request());
        QVERIFY2(changed == std::set<std::string>{e.field},
                 qPrintable(QString("editing %1 changed: %2 (refusal: %3)")
                                .arg(QString::fromStdString(e.field), show(changed), bench_->lastRefusal())));
    }
    // A resized kernel changes its size and weights only.
    const core::SnapshotRequest before = w_->model()->request();
    bench_->smallKernel()->resize(1, 6);
    QCOMPARE(changedFields(before, w_->model()->request()), (std::set<std::string>{"params.blur.smallCols", "params.blur.smallKernel"}));
    QCOMPARE(w_->model()->request().params.blur.smallKernel.size(), std::size_t(6));
    QVERIFY(settle());
}

void TestWorkbenchGui::invalidEntriesAreRefused()
{
    // A 1 x 1 small kernel first (a valid edit), so that one entry makes a kernel of zeros.
    bench_->smallKernel()->resize(1, 1);
    QVERIFY(settle());
    const auto shownBefore = w_->currentSnapshot();
    const int runsBefore = w_->controller()->runsCompleted();
    const core::SnapshotRequest good = w_->model()->request();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Each bad entry: the refusal carries the validation's own words for that candidate, the
    // request stays, the editor shows the good value again.
    auto expectRefused = [&](const char* what, const std::function<void()>& act, const std::function<void(core::SnapshotRequest&)>& same) {
        core::SnapshotRequest candidate = good;
        same(candidate);
        const std::vector<std::string> problems = core::requestProblems(candidate, w_->model()->modeTable());
        QVERIFY2(!problems.empty(), what);
        act();
        QVERIFY2(
            bench_->lastRefusal().contains(QString::fromStdString(problems.front())),
            qPrintable(QString("%1: refusal '%2' lacks '%3'").arg(what, bench_->lastRefusal(), QString::fromStdString(problems.front()))));
        QVERIFY(bench_->messageLabel()->isVisible());
        QCOMPARE(core::requestToJson(w_->model()->request()).dump(), core::requestToJson(good).dump());
    };
    expectRefused(
        "a kernel of zeros", [&] { bench_->smallKernel()->editWeight(0, 0, 0.0); },
        [](core::SnapshotRequest& c) { c.params.blur.smallKernel = {0.0}; });
    QCOMPARE(bench_->smallKernel()->weights(), good.params.blur.smallKernel);
    QCOMPARE(bench_->smallKernel()->table()->item(0, 0)->text(), QString::number(good.params.blur.smallKernel[0], 'g', 4));
    expectRefused(
        "text in a kernel cell", [&] { bench_->largeKernel()->table()->item(0, 0)->setText("abc"); },
        [&](core::SnapshotRequest& c) { c.params.blur.largeKernel[0] = nan; });
    QCOMPARE(bench_->largeKernel()->weights(), good.params.blur.largeKernel);
    expectRefused(
        "a TLU entry out of range", [&] { bench_->tluEditor()->editValue(3, 5.0); },
        [](core::SnapshotRequest& c) { c.params.incidence.tlu[3] = 5.0; });
    QCOMPARE(bench_->tluEditor()->curve(), good.params.incidence.tlu);
    expectRefused(
        "NaN in the TLU table", [&] { bench_->tluEditor()->table()->item(4, 1)->setText("nan"); },
        [&](core::SnapshotRequest& c) { c.params.incidence.tlu[4] = nan; });
    expectRefused(
        "crossed blur thresholds",
        [&] { bench_->findChild<QDoubleSpinBox*>("params.blur.narrowBelowDeg")->setValue(good.params.blur.noneAboveDeg + 5); },
        [&](core::SnapshotRequest& c) { c.params.blur.narrowBelowDeg = good.params.blur.noneAboveDeg + 5; });
    QCOMPARE(bench_->findChild<QDoubleSpinBox*>("params.blur.narrowBelowDeg")->value(), good.params.blur.narrowBelowDeg);
    expectRefused(
        "a negative sigma in the mode table", [&] { editModeCell(-1, app::RadarModeTableModel::Sigma, "-5"); },
        [](core::SnapshotRequest& c) { c.params.noise.sigma = -5; });
    // The spin boxes offer only the validation's range.
    const core::RequestField& r = core::requestField("params.farShore.pixels");
    auto* pixels = bench_->findChild<QSpinBox*>("params.farShore.pixels");
    QCOMPARE(pixels->maximum(), static_cast<int>(r.max));
    QCOMPARE(pixels->minimum(), static_cast<int>(r.min));
    QVERIFY(pixels->toolTip().contains(QString::fromStdString(core::describeRange(r))));
    // Nothing re-ran: the last good image stays.
    QTest::qWait(300);
    QCOMPARE(w_->controller()->runsCompleted(), runsBefore);
    QCOMPARE(w_->currentSnapshot(), shownBefore);
    QCOMPARE(bench_->snapshot(), shownBefore);
    // A good edit clears the message.
    bench_->smallKernel()->resize(1, 4);
    QVERIFY(bench_->lastRefusal().isEmpty());
    QVERIFY(!bench_->messageLabel()->isVisible());
    QVERIFY(settle());
}

void TestWorkbenchGui::editsReRunOnlyLaterStages()
{
    QVERIFY(settle());
    auto rerun = [this](const std::function<void()>& edit) -> std::set<std::string> {
        QSignalSpy shown(w_.get(), &app::MainWindow::snapshotShown);
        edit();
        if (!shown.wait(test::kLoadMs) || !settle()) return {"timeout"};
        std::set<std::string> ran;
        for (const auto& t : w_->currentSnapshot()->timings)
            if (!t.cached && t.stage != "brightening" && t.stage != "farShore") ran.insert(t.stage);
        return ran;
    };
    QCOMPARE(rerun([&] { editModeCell(-1, app::RadarModeTableModel::Sigma, "9"); }), (std::set<std::string>{"noise"}));
    QCOMPARE(rerun([this] {
                 bench_->smallKernel()->editWeight(0, 0, 0.2);
                 bench_->largeKernel()->editWeight(0, 0, 0.02);
             }),
             (std::set<std::string>{"blur", "noise"}));
    QCOMPARE(rerun([this] { bench_->findChild<QSpinBox*>("params.farShore.pixels")->setValue(2); }),
             (std::set<std::string>{"incidence", "blur", "noise"}));
    QCOMPARE(rerun([this] { bench_->tluEditor()->applyPreset("lambert"); }), (std::set<std::string>{"incidence", "blur", "noise"}));
    // intrapatchSweep: the shadow stage's sub-stage (run or skipped, never cached alone)
    QCOMPARE(rerun([this] { bench_->smoothKernel()->applyPreset(1); }),
             (std::set<std::string>{"shadows", "intrapatchSweep", "incidence", "blur", "noise"}));
}

void TestWorkbenchGui::effectsActOnlyWhereTheyShould()
{
    QVERIFY(settle());
    // Far shore: the incidence image changes only where either run's far-shore mask is set.
    auto* pixels = bench_->findChild<QSpinBox*>("params.farShore.pixels");
    pixels->setValue(1);
    QVERIFY(settle());
    const auto a = w_->currentSnapshot();
    pixels->setValue(6);
    QVERIFY(settle());
    const auto b = w_->currentSnapshot();
    QVERIFY(a != b);
    cv::Mat diff = a->incidence->image != b->incidence->image;
    const int changed = cv::countNonZero(diff);
    QVERIFY2(changed > 0, "the default scene has water: far shore must change something");
    QCOMPARE(changedFields(a->request, b->request), (std::set<std::string>{"params.farShore.pixels"}));
    // (The masks hold 0/1: compared to 0/255 before the bitwise logic.)
    const cv::Mat maskA = a->incidence->shoreMask != 0, maskB = b->incidence->shoreMask != 0;
    cv::Mat outside = diff & ~(maskA | maskB);
    QCOMPARE(cv::countNonZero(outside), 0);
    // Far shore reaches at most its pixel count behind a transition: 6 px now, 1 before, so the
    // second mask holds the first.
    QCOMPARE(cv::countNonZero(maskA & ~maskB), 0);
    QVERIFY(cv::countNonZero(maskB) > cv::countNonZero(maskA));

    // The TLU: only lit pixels change (the shadowed ones are the shadow merge's, not the TLU's).
    bench_->tluEditor()->applyPreset("sqrt");
    QVERIFY(settle());
    const auto c = w_->currentSnapshot();
    bench_->tluEditor()->applyPreset("cos-law");
    QVERIFY(settle());
    const auto d = w_->currentSnapshot();
    const cv::Mat tluDiff = c->incidence->incidence != d->incidence->incidence;
    QVERIFY(cv::countNonZero(tluDiff) > 0);
    // Incidence before shadow: a pixel facing away (I.N <= 0) looks the TLU up at 0 either way.
    cv::Mat facingAway = c->incidence->iDotN <= 0;
    QCOMPARE(cv::countNonZero(tluDiff & facingAway), 0);
}

void TestWorkbenchGui::guiSessionMatchesCliBytes()
{
    QVERIFY(settle());
    // An edit in every panel.
    bench_->findChild<QSpinBox*>("params.farShore.pixels")->setValue(4);
    bench_->findChild<QDoubleSpinBox*>("params.brightening.stepM")->setValue(1.5);
    bench_->smallKernel()->applyPreset(4); // sinc-like azimuth
    bench_->largeKernel()->applyPreset(2); // Gaussian 5 x 9
    bench_->findChild<QDoubleSpinBox*>("params.blur.noneAboveDeg")->setValue(70);
    bench_->findChild<QDoubleSpinBox*>("params.incidence.k1")->setValue(0.2);
    bench_->tluEditor()->applyPreset("report");
    editModeCell(-1, app::RadarModeTableModel::Sigma, "12.5");
    bench_->seedSpin()->setValue(77);
    bench_->smoothKernel()->applyPreset(1); // Gaussian 5 x 5
    bench_->findChild<QSpinBox*>("params.shadow.rays")->setValue(15);
    QVERIFY(settle());
    QVERIFY(bench_->lastRefusal().isEmpty());
    // The screenshot for the documentation: the blur section with its dial and PSF.
    bench_->sections()->setCurrentIndex(3); // Blur
    w_->splitter()->setSizes({360, 1240});
    QTest::qWait(300);
    QVERIFY(w_->grab().save(screenshotDir() + "/workbench.png"));
    // Every section, for looking at (not in the documentation).
    for (int i = 0; i < bench_->sections()->count(); ++i) {
        bench_->sections()->setCurrentIndex(i);
        QTest::qWait(100);
        QVERIFY(bench_->grab().save(screenshotDir() + QString("/section_%1.png").arg(i)));
    }

    const QString dir = QString::fromStdString(test::tempDir("workbench_cli"));
    QVERIFY(w_->saveSession(dir + "/session.json"));
    QString log;
    const int rc =
        test::runProcess(qEnvironmentVariable("SARSNAP_CLI"), {"snapshot", "--params", dir + "/session.json", "--out", dir + "/cli"}, &log);
    QVERIFY2(rc == 0, qPrintable(log));
    const cv::Mat cli = cv::imread((dir + "/cli.png").toStdString(), cv::IMREAD_UNCHANGED);
    const cv::Mat gui = w_->currentSnapshot()->displayed();
    QVERIFY(!cli.empty());
    QCOMPARE(cli.type(), gui.type());
    QCOMPARE(cli.size(), gui.size());
    QCOMPARE(cv::countNonZero(cli != gui), 0);
}

void TestWorkbenchGui::presets()
{
    QVERIFY(settle());
    // A built-in preset: every effect section takes its values, the request names it.
    QVERIFY(bench_->applyPresetNamed("report 1989"));
    const core::EffectPreset& report = core::builtInPreset("report 1989");
    QVERIFY(core::parameterDifferences(report.params, w_->model()->request().params).empty());
    QCOMPARE(w_->model()->request().preset, std::string("report 1989"));
    QVERIFY(bench_->presetLabel().startsWith("Preset: report 1989 · params "));
    QVERIFY(settle());
    // The snapshot and the history carry the preset and the hash of its effective parameters.
    const std::string hash = core::snapshotParamsHash(*w_->currentSnapshot());
    QCOMPARE(hash.size(), std::size_t(16));
    QVERIFY(bench_->presetLabel().endsWith(QString::fromStdString(hash)));
    auto* history = w_->historyPanel()->model();
    bool inHistory = false;
    for (int row = 0; row < history->rowCount(); ++row)
        for (int v = 0; v < history->data(history->index(row), app::HistoryModel::VariantCountRole).toInt(); ++v)
            inHistory = inHistory || (history->variantLabel(row, v).contains("preset report 1989") &&
                                      history->variantLabel(row, v).contains(QString::fromStdString(hash)));
    QVERIFY(inHistory);

    // Reset one section: only it goes back to the base preset.
    bench_->findChild<QSpinBox*>("params.farShore.pixels")->setValue(7);
    bench_->findChild<QDoubleSpinBox*>("params.brightening.stepM")->setValue(4.5);
    QVERIFY(bench_->presetLabel().contains("(edited)"));
    // The request (and so the snapshot and the history) no longer claims the preset as it was.
    QCOMPARE(w_->model()->request().preset, std::string("report 1989 (edited)"));
    QVERIFY(bench_->presetLabel().startsWith("Preset: report 1989 (edited) · "));
    QVERIFY(settle());
    QCOMPARE(w_->currentSnapshot()->request.preset, std::string("report 1989 (edited)"));
    QVERIFY(bench_->resetPage(1)); // far shore
    QCOMPARE(w_->model()->request().params.farShore.pixels, report.params.farShore.pixels);
    QCOMPARE(w_->model()->request().params.brightening.stepM, 4.5);
    QVERIFY(bench_->resetAllSections());
    QVERIFY(core::parameterDifferences(report.params, w_->model()->request().params).empty());
    QCOMPARE(w_->model()->request().preset, std::string("report 1989")); // back to the preset: its name again

    // Save and load: the file round-trips the request's effect sections.
    bench_->findChild<QSpinBox*>("params.farShore.pixels")->setValue(5);
    bench_->tluEditor()->applyPreset("cos-law");
    const QString dir = QString::fromStdString(test::tempDir("workbench_presets"));
    QVERIFY2(bench_->savePresetAs("mine", dir + "/mine.json"), qPrintable(bench_->lastRefusal()));
    const core::EffectPreset back = core::loadPreset((dir + "/mine.json").toStdString());
    QCOMPARE(back.name, std::string("mine"));
    QVERIFY(core::parameterDifferences(back.params, w_->model()->request().params).empty());
    // Built-ins are read-only: saving under their name is refused, nothing written.
    QVERIFY(!bench_->savePresetAs("defaults", dir + "/defaults.json"));
    QVERIFY(!bench_->lastRefusal().isEmpty());
    QVERIFY(!QFileInfo::exists(dir + "/defaults.json"));
    QVERIFY(bench_->applyPresetNamed("defaults"));
    QVERIFY(core::parameterDifferences(core::builtInPreset("defaults").params, w_->model()->request().params).empty());
    QVERIFY(bench_->loadPresetFile(dir + "/mine.json"));
    QVERIFY(core::parameterDifferences(back.params, w_->model()->request().params).empty());
    QCOMPARE(w_->model()->request().preset, std::string("mine"));
    QVERIFY(settle());
}

void TestWorkbenchGui::abComparison()
{
    QVERIFY(settle());
    auto* ab = w_->findChild<app::ABComparePanel*>();
    QVERIFY(ab);
    w_->views()->setCurrentWidget(ab);
    // Identical sets: the difference is zero everywhere, nothing is listed as changed.
    ab->setA(core::builtInPreset("defaults"));
    ab->setB(core::builtInPreset("defaults"));
    QSignalSpy done(ab, &app::ABComparePanel::compared);
    QVERIFY(ab->compare());
    QVERIFY(done.wait(test::kLoadMs));
    QCOMPARE(done.last().at(0).toBool(), true);
    QCOMPARE(ab->difference().rmse, 0.0);
    QCOMPARE(ab->difference().maxAbs, 0.0);
    QCOMPARE(ab->difference().changedFraction, 0.0);
    QVERIFY(ab->changed().empty());
    QCOMPARE(ab->changedTable()->rowCount(), 0);

    // Defaults against the current request (far shore and TLU edited): the changed parameters are
    // the preset difference, and the statistics are recomputed here from the two images.
    ab->takeCurrentAsB();
    QVERIFY(ab->compare());
    QVERIFY(done.wait(test::kLoadMs));
    QCOMPARE(done.last().at(0).toBool(), true);
    const auto expected = core::parameterDifferences(core::builtInPreset("defaults").params, w_->model()->request().params);
    QVERIFY(!expected.empty());
    QCOMPARE(ab->changed().size(), expected.size());
    QCOMPARE(ab->changedTable()->rowCount(), static_cast<int>(expected.size()));
    QCOMPARE(ab->changedTable()->item(0, 0)->text(), QString::fromStdString(expected.front().field));
    const cv::Mat ia = ab->snapshotA()->displayed(), ib = ab->snapshotB()->displayed();
    QCOMPARE(ab->snapshotA()->request.seed, ab->snapshotB()->request.seed);
    QCOMPARE(ab->snapshotA()->request.mode, ab->snapshotB()->request.mode);
    cv::Scalar mean, sd;
    cv::meanStdDev(ib, mean, sd);
    QVERIFY(std::abs(ab->statsB().mean - mean[0]) < 1e-9);
    QVERIFY(std::abs(ab->statsB().stdDev - sd[0]) < 1e-6);
    cv::Mat da, db;
    ia.convertTo(da, CV_64F);
    ib.convertTo(db, CV_64F);
    const cv::Mat d = db - da;
    const double rmse = std::sqrt(cv::mean(d.mul(d))[0]);
    QVERIFY(rmse > 0);
    QVERIFY(std::abs(ab->difference().rmse - rmse) < 1e-9);
    QCOMPARE(ab->difference().changedFraction, cv::countNonZero(ia != ib) / double(ia.total()));
    // The difference image is white where A and B agree.
    const QImage diff = ab->differenceImage();
    QCOMPARE(diff.size(), QSize(ia.cols, ia.rows));
    std::vector<cv::Point> same;
    cv::findNonZero(ia == ib, same);
    QVERIFY(!same.empty());
    QCOMPARE(diff.pixel(same.front().x, same.front().y), qRgb(255, 255, 255));

    // Flip with the key: A, B, A.
    ab->setView(app::ABComparePanel::View::SideBySide);
    QCOMPARE(ab->views()->mode(), ui::LinkedViews::Mode::SideBySide);
    QCOMPARE(ab->views()->count(), 3);
    // The F shortcut needs the window active and the focus in the views. activateWindow() only
    // asks the X server, and with ctest -j2 another GUI test's window on the same Xvfb may hold
    // the focus for a while (F would then go to an inactive window), so wait.
    ab->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(ab->window()));
    ab->views()->setFocus();
    QTRY_VERIFY(ab->views()->hasFocus());
    QTest::keyClick(ab->views(), Qt::Key_F);
    QCOMPARE(ab->views()->mode(), ui::LinkedViews::Mode::Single);
    QCOMPARE(ab->flipped(), 0);
    QTest::keyClick(ab->views(), Qt::Key_F);
    QCOMPARE(ab->flipped(), 1);
    QTest::keyClick(ab->views(), Qt::Key_F);
    QCOMPARE(ab->flipped(), 0);
    // The documentation's screenshot: side by side with the difference.
    ab->setView(app::ABComparePanel::View::SideBySide);
    QTest::qWait(300);
    QVERIFY(w_->grab().save(screenshotDir() + "/workbench_ab.png"));
}

void TestWorkbenchGui::sweepDialog()
{
    QVERIFY(settle());
    app::SweepDialog d(w_->model());
    d.show();
    // Refused before any run, with the sweep's own message naming the field.
    d.axesEdit()->setPlainText("farShore.pixels=999");
    QVERIFY(!d.start());
    QVERIFY2(d.statusLabel()->text().contains("params.farShore.pixels"), qPrintable(d.statusLabel()->text()));
    // A sweep of two values.
    const QString dir = QString::fromStdString(test::tempDir("workbench_sweep"));
    d.folderEdit()->setText(dir);
    d.axesEdit()->setPlainText("farShore.pixels=1,4");
    QSignalSpy finished(&d, &app::SweepDialog::finished);
    QVERIFY(d.start());
    QVERIFY(finished.wait(test::kLoadMs));
    QCOMPARE(finished.last().at(0).toBool(), true);
    QVERIFY(d.result());
    QCOMPARE(d.result()->runs.size(), std::size_t(2));
    QVERIFY(QFileInfo::exists(dir + "/contact_sheet.png"));
    QVERIFY(QFileInfo::exists(dir + "/sweep.csv"));
    QVERIFY(!d.sheetLabel()->pixmap().isNull());
    QCOMPARE(d.progressBar()->value(), 100);
    // Cancel: a long sweep stops, and says so.
    d.axesEdit()->setPlainText("noise.sigma=1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26,27,28,29,30\n"
                               "brightening.stepM=1,2,3");
    d.folderEdit()->setText(QString::fromStdString(test::tempDir("workbench_sweep_cancel")));
    QVERIFY(d.start());
    d.cancel();
    QVERIFY(finished.wait(test::kLoadMs));
    QCOMPARE(finished.last().at(0).toBool(), false);
    QVERIFY2(d.statusLabel()->text().startsWith("Cancelled"), qPrintable(d.statusLabel()->text()));
    QVERIFY(!d.result());
}

void TestWorkbenchGui::irMaterials()
{
    w_->views()->setCurrentWidget(bench_); // the A/B test left its own tab in front
    QVERIFY(settle());
    QTableWidget* t = bench_->thermalTable();
    int row = -1;
    for (int r = 0; r < t->rowCount(); ++r)
        if (t->item(r, app::ThermalEditor::Material)->text() == "asphalt") row = r;
    QVERIFY2(row >= 0, "no asphalt row in the thermal table");
    const core::SnapshotRequest before = w_->model()->request();
    const core::ThermalMaterial fileEntry = core::ThermalTable::loadDefault().forMaterial("asphalt");
    // An edit: the request carries the material's entry with that one value changed.
    t->item(row, app::ThermalEditor::Albedo)->setText("0.5");
    QVERIFY2(bench_->lastRefusal().isEmpty(), qPrintable(bench_->lastRefusal()));
    const auto& thermal = w_->model()->request().environment.thermal;
    QCOMPARE(thermal.size(), std::size_t(1));
    core::ThermalMaterial want = fileEntry;
    want.albedo = 0.5;
    QVERIFY(core::thermalMaterialJson(thermal.at("asphalt")) == core::thermalMaterialJson(want));
    QVERIFY(core::paramsToJson(w_->model()->request().params) == core::paramsToJson(before.params)); // nothing else
    QVERIFY(t->item(row, app::ThermalEditor::Albedo)->font().bold());
    // Bad entries: the validation's words, the request stays, the cell shows the good value.
    const core::SnapshotRequest good = w_->model()->request();
    for (const auto& [text, words] :
         std::vector<std::pair<QString, QString>>{{"1.5", "environment.thermal.asphalt.albedo: 1.5 is not allowed: must be 0..1"},
                                                  {"abc", "environment.thermal.asphalt.albedo: nan is not allowed"}}) {
        t->item(row, app::ThermalEditor::Albedo)->setText(text);
        QVERIFY2(bench_->lastRefusal().contains(words), qPrintable(bench_->lastRefusal()));
        QCOMPARE(core::requestToJson(w_->model()->request()).dump(), core::requestToJson(good).dump());
        QCOMPARE(t->item(row, app::ThermalEditor::Albedo)->text(), QString("0.5"));
    }
    // Water rows have no conduction to edit.
    for (int r = 0; r < t->rowCount(); ++r)
        if (t->item(r, app::ThermalEditor::Material)->text() == "sea")
            QVERIFY(!(t->item(r, app::ThermalEditor::Conductivity)->flags() & Qt::ItemIsEditable));

    // The preview on the IR page follows the edit.
    QVERIFY(settle());
    app::ThermalEditor* editor = bench_->thermalEditor();
    QSignalSpy previews(editor, &app::ThermalEditor::previewUpdated);
    bench_->sections()->setCurrentWidget(bench_->sections()->widget(bench_->sections()->count() - 1));
    QTRY_VERIFY_WITH_TIMEOUT(previews.count() >= 1, 60000);
    const cv::Mat k05 = editor->previewSurfaceK().clone();
    t->item(row, app::ThermalEditor::Albedo)->setText("0.05"); // dark asphalt: hotter at 14:00
    QVERIFY(settle());
    QTRY_VERIFY_WITH_TIMEOUT(previews.count() >= 2, 60000);
    const cv::Mat k005 = editor->previewSurfaceK().clone();
    QTest::qWait(100);
    QVERIFY(w_->grab().save(screenshotDir() + "/ir_materials.png")); // for looking at
    QCOMPARE(k005.size(), k05.size());
    QVERIFY(cv::countNonZero(k005 > k05 + 0.5) > 0);  // the default scene's town has asphalt
    QCOMPARE(cv::countNonZero(k005 < k05 - 1e-3), 0); // and nothing got cooler

    // The session reproduces the IR view with sarsnap-cli (the same surface temperature).
    core::SnapshotRequest withIr = w_->model()->request();
    withIr.sensors = {true, false, true};
    QVERIFY(w_->model()->setRequest(withIr));
    QVERIFY(snapshotNow());
    const QString dir = QString::fromStdString(test::tempDir("workbench_ir"));
    QVERIFY(w_->saveSession(dir + "/session.json"));
    QString log;
    const int rc =
        test::runProcess(qEnvironmentVariable("SARSNAP_CLI"), {"snapshot", "--params", dir + "/session.json", "--out", dir + "/cli"}, &log);
    QVERIFY2(rc == 0, qPrintable(log));
    GDALDataset* ds = static_cast<GDALDataset*>(GDALOpen((dir + "/cli_ir.tif").toStdString().c_str(), GA_ReadOnly));
    QVERIFY2(ds, qPrintable(log));
    cv::Mat cliK(ds->GetRasterYSize(), ds->GetRasterXSize(), CV_32F);
    QCOMPARE(ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, cliK.cols, cliK.rows, cliK.data, cliK.cols, cliK.rows, GDT_Float32, 0, 0),
             CE_None);
    GDALClose(ds);
    QCOMPARE(cliK.size(), k005.size());
    double worst = 0;
    cv::minMaxLoc(cv::abs(cliK - k005), nullptr, &worst);
    QVERIFY2(worst == 0, qPrintable(QString("CLI and GUI surface temperatures differ by up to %1 K").arg(worst)));
    // Reset drops the overrides.
    QVERIFY(editor->resetOverrides());
    QVERIFY(w_->model()->request().environment.thermal.empty());
    QVERIFY(!t->item(row, app::ThermalEditor::Albedo)->font().bold());
}

void TestWorkbenchGui::modeTableRows()
{
    w_->views()->setCurrentWidget(bench_);
    core::SnapshotRequest start = w_->model()->request();
    start.params.noise.sigma = -1; // the mode's values in use
    start.params.noise.threshold = -1;
    start.mode = "map";
    QVERIFY(w_->model()->setRequest(start));
    app::RadarModeTableModel* t = bench_->modeModel();
    using Col = app::RadarModeTableModel::Column;
    auto text = [t](int r, int c) { return t->data(t->index(r, c)).toString(); };
    int row = -1;
    for (int r = 0; r < t->rowCount(); ++r)
        if (text(r, Col::Mode) == "search") row = r;
    QVERIFY(row >= 0);
    // A mode without a threshold of its own shows the default one.
    QCOMPARE(text(row, Col::Threshold), QString::number(core::kDefaultNoiseThreshold, 'g', 6));
    // Another mode's row: the request's copy of the table, nothing else.
    QVERIFY(editModeCell(row, Col::Sigma, "33"));
    QVERIFY2(bench_->lastRefusal().isEmpty(), qPrintable(bench_->lastRefusal()));
    const core::SnapshotRequest edited = w_->model()->request();
    QCOMPARE(edited.radarModes.size(), std::size_t(1));
    QCOMPARE(edited.radarModes.at("search").sigma, 33.0);
    QCOMPARE(edited.mode, std::string("map"));
    QVERIFY(core::paramsToJson(edited.params) == core::paramsToJson(start.params));
    QVERIFY(t->data(t->index(row, Col::Sigma), Qt::FontRole).value<QFont>().bold());
    // The default threshold entered there is still "the mode has none".
    QVERIFY(editModeCell(row, Col::Threshold, QString::number(core::kDefaultNoiseThreshold)));
    QCOMPARE(w_->model()->request().radarModes.at("search").threshold, -1.0);
    // Refused in the validation's words; the request stays.
    QVERIFY(!editModeCell(row, Col::Sigma, "-4"));
    QVERIFY2(bench_->lastRefusal().contains("radarModes.search.sigma: -4 is not allowed"), qPrintable(bench_->lastRefusal()));
    QCOMPARE(w_->model()->request().radarModes.at("search").sigma, 33.0);
    QCOMPARE(text(row, Col::Sigma), QString("33"));
    // Choosing the mode (a click on its row) uses the request's value for it.
    for (int r = 0; r < t->rowCount(); ++r)
        if (text(r, Col::Mode) == "search") emit bench_->modeTable()->clicked(t->index(r, Col::Mode));
    QCOMPARE(w_->model()->request().mode, std::string("search"));
    QCOMPARE(bench_->modeTable()->currentIndex().row(), t->currentRow());
    QCOMPARE(text(t->currentRow(), Col::Mode), QString("search"));
    QVERIFY(snapshotNow());
    QCOMPARE(w_->currentSnapshot()->sigma, 33.0);
    // Reset: the file's values again.
    auto* reset = bench_->findChild<QPushButton*>("resetRadarModes");
    QVERIFY(reset);
    reset->click();
    QVERIFY(w_->model()->request().radarModes.empty());
    QVERIFY(snapshotNow());
    QCOMPARE(w_->currentSnapshot()->sigma, core::RadarModeTable::loadDefault().mode("search").sigma);
}

QTEST_MAIN(TestWorkbenchGui)
void TestWorkbenchGui::editToDisplayAt1024()
{
    // The goal: every edit shows its result within one frame at 1024 x 1024. Figures printed,
    // not asserted (the machine is shared): per panel, the median over alternating edits of the
    // time from the edit to MainWindow::snapshotShown (its last receiver, so every panel's
    // handler has run), of the pipeline's own total, the difference (the hand-over to the
    // worker and back and the GUI thread's work on the result), and a synchronous repaint of
    // the SAR view and the workbench preview. Asserted: each edit's result is shown, is of the
    // edited request, and re-ran only the stages after the edit.
    QVERIFY(settle());
    core::SnapshotRequest r = w_->model()->request();
    const int grid = r.patch.grid;
    r.patch.grid = 1024;
    QVERIFY(w_->model()->setRequest(r));
    QVERIFY(snapshotNow());
    QCOMPARE(w_->currentSnapshot()->image.rows, 1024);
    struct Panel {
        const char* name;
        const char* firstStage;
        std::function<void(int)> edit; ///< k-th edit, alternating between two values
    };
    auto spin = [this](const char* name) { return bench_->findChild<QSpinBox*>(name); };
    auto dspin = [this](const char* name) { return bench_->findChild<QDoubleSpinBox*>(name); };
    QVERIFY(spin("params.farShore.pixels") && dspin("params.brightening.stepM") && dspin("params.incidence.k1"));
    const std::vector<Panel> panels = {
        // Each edit a value not used before (an identical request would be the history's
        // entry shown again, not a re-run).
        {"far shore (pixels)", "incidence", [&](int k) { spin("params.farShore.pixels")->setValue(10 + k); }},
        {"brightening (step)", "incidence", [&](int k) { dspin("params.brightening.stepM")->setValue(2.5 + 0.25 * k); }},
        {"incidence (TLU)", "incidence", [&](int k) { bench_->tluEditor()->editValue(7, 0.3 + 0.01 * k); }},
        {"incidence (k1)", "incidence", [&](int k) { dspin("params.incidence.k1")->setValue(0.1 + 0.01 * k); }},
        {"blur (kernel)", "blur",
         [&](int k) {
             bench_->smallKernel()->editWeight(0, 0, 0.2 + 0.01 * k);
             bench_->largeKernel()->editWeight(0, 0, 0.02 + 0.001 * k);
         }},
        {"noise (sigma)", "noise", [&](int k) { editModeCell(-1, app::RadarModeTableModel::Sigma, QString::number(13 + k)); }},
    };
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    };
    const int runs = 7;
    std::printf("edit to display at 1024 x 1024 (%d edits per panel, medians; ms):\n"
                "| panel | edit to snapshotShown | edit handling (GUI thread) | pipeline | hand-over and GUI work | repaint (SAR view + "
                "preview) |\n"
                "|---|---:|---:|---:|---:|---:|\n",
                runs);
    for (const Panel& p : panels) {
        std::vector<double> shownMs, pipeMs, paintMs, syncMs;
        for (int k = 0; k < runs + 1; ++k) {
            QElapsedTimer t;
            double at = -1;
            // A real event loop, as the window has: QTest::qWaitFor sleeps 10 ms between its
            // polls, which added up to 10 ms per hop to these figures.
            QEventLoop loop;
            auto c = connect(w_.get(), &app::MainWindow::snapshotShown, this, [&] {
                at = t.nsecsElapsed() / 1e6;
                loop.quit();
            });
            QTimer::singleShot(test::kLoadMs, &loop, &QEventLoop::quit);
            t.start();
            p.edit(k);
            const double editMs = t.nsecsElapsed() / 1e6; // the edit's own handling on the GUI thread
            if (at < 0) loop.exec();
            const bool ok = at >= 0;
            disconnect(c);
            QVERIFY2(ok && settle(), p.name);
            const auto snap = w_->currentSnapshot();
            QString ran;
            for (const auto& st : snap->timings)
                if (!st.cached) ran += QString::fromStdString(st.stage) + " ";
            for (const auto& st : snap->timings)
                if (st.stage == p.firstStage) QVERIFY2(!st.cached, qPrintable(QString("%1 ran %2").arg(p.name, ran)));
                else if (st.stage == "planView" || st.stage == "shadows")
                    QVERIFY2(st.cached, qPrintable(QString("%1 (edit %2) ran %3").arg(p.name).arg(k).arg(ran)));
            QElapsedTimer paint;
            paint.start();
            w_->sarPanel()->sarView()->repaint();
            bench_->preview()->repaint();
            const double paintedMs = paint.nsecsElapsed() / 1e6;
            if (qEnvironmentVariableIsSet("SARSNAP_TIMINGS")) {
                QString st;
                for (const auto& x : snap->timings)
                    if (!x.cached) st += QString("%1 %2, ").arg(QString::fromStdString(x.stage)).arg(x.ms, 0, 'f', 1);
                std::printf("  %s edit %d: shown at %.1f ms; %s\n", p.name, k, at, qPrintable(st));
            }
            if (k == 0) continue; // the first edit of a panel may meet a cold cache
            shownMs.push_back(at);
            syncMs.push_back(editMs);
            pipeMs.push_back(snap->totalMs);
            paintMs.push_back(paintedMs);
        }
        std::vector<double> gui;
        for (std::size_t i = 0; i < shownMs.size(); ++i) gui.push_back(shownMs[i] - pipeMs[i]);
        std::printf("| %s | %.1f | %.1f | %.1f | %.1f | %.1f |\n", p.name, median(shownMs), median(syncMs), median(pipeMs), median(gui),
                    median(paintMs));
    }
    // The GUI thread's work on one result, receiver by receiver, on the shown 1024 snapshot
    // (each called as MainWindow::onSnapshot and snapshotShown's receivers call it).
    {
        const auto snap = w_->currentSnapshot();
        auto* corr = w_->findChild<app::CorrelationPanel*>();
        QVERIFY(corr);
        const std::vector<std::pair<const char*, std::function<void()>>> parts = {
            {"history: add (thumbnail, keys, params hash)",
             [&] {
                 auto copy = std::make_shared<core::Snapshot>(*snap);
                 copy->request.seed += 1000; // a new entry, not the shown one again
                 w_->historyPanel()->add(copy, QDateTime::currentDateTime());
             }},
            {"SAR panel: showSnapshot (gain, QImage, histogram)",
             [&] { w_->sarPanel()->showSnapshot(snap, QDateTime::currentDateTime(), "default"); }},
            {"SAR / visual / IR panel: showSnapshot", [&] { corr->showSnapshot(snap); }},
            {"workbench: showSnapshot (noise histogram, preview, params hash)", [&] { bench_->showSnapshot(snap); }},
        };
        std::printf("GUI thread per result at 1024 x 1024 (median of 5 calls; ms):\n| receiver | ms |\n|---|---:|\n");
        for (const auto& [name, call] : parts) {
            std::vector<double> ms;
            for (int k = 0; k < 5; ++k) {
                QElapsedTimer t;
                t.start();
                call();
                ms.push_back(t.nsecsElapsed() / 1e6);
            }
            std::printf("| %s | %.1f |\n", name, median(ms));
        }
        w_->historyPanel()->select(snap->request);
        const core::HugePageStats hp = core::hugePageStats();
        std::printf("large layers (base/HugePageLayers.h): %zu mappings made, %zu reused from the pool, %zu MB pooled\n", hp.mapped,
                    hp.reused, hp.pooledBytes >> 20);
    }
    std::fflush(stdout);
    r = w_->model()->request();
    r.patch.grid = grid;
    QVERIFY(w_->model()->setRequest(r));
    QVERIFY(snapshotNow());
}

#include "test_workbench_gui.moc"
