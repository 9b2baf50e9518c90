#include "MainWindow.h"

#include "BackgroundJobs.h"
#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "CoverageController.h"
#include "ExerciseController.h"
#include "FileDialogs.h"
#include "InstructorPin.h"
#include "panels/ExercisePanel.h"
#include "Labels.h"
#include "MapView.h"
#include "output/SensorWriter.h"
#include "output/SnapshotWriter.h"
#include "panels/CorrelationPanel.h"
#include "panels/HistoryPanel.h"
#include "panels/RequestPanel.h"
#include "panels/PerspectivePanel.h"
#include "panels/SarPanel.h"
#include "panels/WorkbenchPanel.h"
#include "panels/ABComparePanel.h"
#include "RequestModel.h"
#include "sar/RadarModes.h"
#include "SarView.h"
#include "scene/Scene.h"
#include "Settings.h"
#include "SessionAutosave.h"
#include "SnapshotController.h"
#include "TraineeView.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QGuiApplication>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <cstring>
#include <filesystem>

namespace sarsnap::app {

namespace {

QString sceneLabel(const core::SceneRef& ref)
{
    if (!ref.dem.empty()) {
        const QString dem = QFileInfo(QString::fromStdString(ref.dem)).fileName();
        return ref.features.empty() ? dem
                                    : MainWindow::tr("%1 + %n feature file(s)", nullptr, static_cast<int>(ref.features.size())).arg(dem);
    }
    return ref.manifest == "default" ? MainWindow::tr("default scene") : QString::fromStdString(ref.manifest);
}

bool isDefault(const core::SceneRef& ref) { return ref.dem.empty() && ref.manifest == "default"; }

} // namespace

MainWindow::MainWindow(QWidget* parent, const QString& modeTable) : QMainWindow(parent)
{
    setWindowTitle(tr("sarsnap"));
    model_ = new RequestModel(this);
    controller_ = new SnapshotController(this);

    requestPanel_ = new RequestPanel(model_, this);
    new CoverageController(model_, requestPanel_, this); // coverage overlay and shadow prediction
    sarPanel_ = new SarPanel(model_, this);
    views_ = new QTabWidget(this);
    views_->setDocumentMode(true);
    addViewPanel(sarPanel_, tr("SAR"));
    exercise_ = new ExercisePanel(model_, requestPanel_->mapView(), this); // the navigation-update task
    addViewPanel(exercise_, tr("Exercise"));
    // A trial runs in front of the trainee: on the trainee's display when one is open, else in
    // the locked trainee view (which needs the instructor's PIN to be set first).
    exercise_->setTrialDisplay([this] {
        views_->setCurrentWidget(exercise_); // where the instructor follows the answers and the score
        if (traineeScreen_) {
            traineeScreen_->showTrial();
            return true;
        }
        if (!trainee_ && !enterTraineeViewAsking()) return false;
        traineeLock_->showTrial();
        return true;
    });
    connect(this, &MainWindow::traineeViewChanged, exercise_, &ExercisePanel::setTrainee);
    correlation_ = new CorrelationPanel(model_, this); // visual and IR on the shown snapshot's plan view
    addViewPanel(correlation_, tr("SAR / visual / IR"));
    connect(this, &MainWindow::snapshotShown, correlation_, [this] { correlation_->showSnapshot(currentSnapshot()); });
    // The trainee's windows follow the instructor's snapshots and their visual and IR views.
    connect(this, &MainWindow::snapshotShown, this, [this] {
        for (TraineeView* v : traineeViews()) v->showSnapshot(currentSnapshot());
    });
    connect(correlation_, &CorrelationPanel::viewsUpdated, this, [this] {
        for (TraineeView* v : traineeViews()) v->showSensorViews(correlation_->sensorViews());
    });
    addViewPanel(new PerspectivePanel(model_, this), tr("Out the window"));
    auto* workbench = new WorkbenchPanel(model_, this); // every effect tunable live
    addViewPanel(workbench, tr("Workbench"));
    connect(workbench, &WorkbenchPanel::edited, this, &MainWindow::requestSnapshot);
    connect(this, &MainWindow::snapshotShown, workbench, [this, workbench] { workbench->showSnapshot(currentSnapshot()); });
    addViewPanel(new ABComparePanel(model_, this), tr("A/B"));
    split_ = new QSplitter(Qt::Horizontal, this);
    split_->setObjectName("mapSarSplitter");
    split_->addWidget(requestPanel_);
    split_->addWidget(views_);
    split_->setChildrenCollapsible(false);
    split_->setStretchFactor(0, 1);
    split_->setStretchFactor(1, 1);
    setCentralWidget(split_);

    historyPanel_ = new HistoryPanel(this);
    historyDock_ = new QDockWidget(tr("History"), this);
    historyDock_->setObjectName("historyDock");
    historyDock_->setWidget(historyPanel_);
    historyDock_->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable);
    addDockWidget(Qt::BottomDockWidgetArea, historyDock_);

    progressTimer_ = new QTimer(this);
    progressTimer_->setInterval(50);
    connect(progressTimer_, &QTimer::timeout, this, [this] {
        if (controller_->isCancelling()) return;
        const int p = controller_->progress();
        requestPanel_->setProgress(p, controller_->currentStage());
    });

    buildMenus();
    loadModes(modeTable);

    connect(&loader_, &QFutureWatcher<LoadedScene>::finished, this, &MainWindow::onSceneLoaded);
    connect(requestPanel_, &RequestPanel::requestClicked, this, &MainWindow::requestSnapshot);
    connect(requestPanel_, &RequestPanel::cancelClicked, this, &MainWindow::cancelSnapshot);
    connect(sarPanel_, &SarPanel::noiseEdited, this, &MainWindow::requestSnapshot);
    connect(historyPanel_, &HistoryPanel::recallRequested, this, &MainWindow::recall);
    connect(controller_, &SnapshotController::finished, this, &MainWindow::onSnapshot);
    connect(controller_, &SnapshotController::started, this, [this] {
        requestPanel_->setRunning(true);
        requestPanel_->setProgress(0, controller_->currentStage());
        cancelAct_->setEnabled(!trainee_);
        progressTimer_->start();
    });
    connect(controller_, &SnapshotController::cancelling, this, [this] {
        requestPanel_->setCancelling();
        statusBar()->showMessage(tr("Cancelling…"));
    });
    connect(controller_, &SnapshotController::cancelled, this, [this] {
        if (controller_->busy()) return; // a newer request is running
        setIdle();
        statusBar()->showMessage(tr("Snapshot cancelled; the previous one stays on screen"), 5000);
    });
    connect(controller_, &SnapshotController::failed, this, [this](const QString& msg) {
        setIdle();
        statusBar()->showMessage(tr("Snapshot refused"), 5000);
        requestPanel_->showMessage(msg, RequestPanel::MessageKind::Refusal);
        emit snapshotFailed(msg);
    });

    QSettings s;
    if (s.contains(settings::kGeometry)) restoreGeometry(s.value(settings::kGeometry).toByteArray());
    else resize(1600, 1000);
    restoreState(s.value(settings::kState).toByteArray());
    if (!split_->restoreState(s.value(settings::kSplitter).toByteArray())) split_->setSizes({720, 880});
    requestPanel_->basemapDimSlider()->setValue(s.value(settings::kBasemapDim, 25).toInt());
    rebuildRecentMenu();
    updateActions();
    autosave_ = new SessionAutosave(this, SessionAutosave::defaultPath());
}

MainWindow::~MainWindow()
{
    loader_.waitForFinished();
    // The trainee's windows go before the panels whose exercise controller they listen to.
    traineeLock_.reset();
    traineeScreen_.reset();
}

int MainWindow::addViewPanel(QWidget* panel, const QString& title) { return views_->addTab(panel, title); }

void MainWindow::loadModes(const QString& path)
{
    // A missing or broken table must not stop the workstation: the error is shown, modes are
    // then not checked here (the pipeline reports an unknown mode when it runs).
    try {
        const core::RadarModeTable modes =
            path.isEmpty() ? core::RadarModeTable::loadDefault() : core::RadarModeTable::load(path.toStdString());
        model_->setModeTable(&modes);
        sarPanel_->setModes(&modes);
    } catch (const std::exception& e) {
        model_->setModeTable(nullptr);
        sarPanel_->setModes(nullptr);
        modeError_ = tr("The radar mode table could not be read: %1").arg(QString::fromStdString(e.what()));
        requestPanel_->setStandingMessage(modeError_);
    }
}

std::shared_ptr<const core::Scene> MainWindow::scene() const { return model_->scene(); }
const core::SnapshotRequest& MainWindow::currentRequest() const { return model_->request(); }
std::shared_ptr<const core::Snapshot> MainWindow::currentSnapshot() const { return sarPanel_->snapshot(); }

QString MainWindow::sceneName() const
{
    if (!model_->scene()) return {};
    return isDefault(model_->sceneRef()) ? tr("default scene") : QString::fromStdString(model_->scene()->name());
}

void MainWindow::buildMenus()
{
    fileMenu_ = menuBar()->addMenu(tr("&File"));
    QAction* open = fileMenu_->addAction(tr("&Open scene…"), this, &MainWindow::openSceneDialog);
    open->setShortcut(QKeySequence::Open);
    open->setToolTip(tr("Open a scene manifest (JSON)"));
    fileMenu_->addAction(tr("Open &DEM…"), this, &MainWindow::openDemDialog)
        ->setToolTip(tr("Open a bare DEM, with optional feature files"));
    fileMenu_->addAction(tr("Open &default scene"), this, [this] { openScene("default"); })
        ->setToolTip(tr("The embedded default scene generated by sarsnap"));
    recentMenu_ = fileMenu_->addMenu(tr("&Recent scenes"));
    fileMenu_->addSeparator();
    QAction* save = fileMenu_->addAction(tr("&Save session…"), this, [this] {
        const QString p = saveFileDialog(this, FileKind::Session, tr("Save session"), tr("Request JSON (*.json)"));
        if (!p.isEmpty()) saveSession(p);
    });
    save->setShortcut(QKeySequence::Save);
    fileMenu_->addAction(tr("&Load session…"), this, [this] {
        const QString p = openFileDialog(this, FileKind::Session, tr("Load session"), tr("Request JSON (*.json)"));
        if (!p.isEmpty()) loadSession(p);
    });
    QAction* exp = fileMenu_->addAction(tr("&Export snapshot…"), this, [this] {
        const QString p = saveFileDialog(this, FileKind::Export, tr("Export snapshot"), tr("PNG image (*.png);;GeoTIFF (*.tif)"));
        if (!p.isEmpty()) exportSnapshot(p);
    });
    exp->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    fileMenu_->addSeparator();
    QAction* quit = fileMenu_->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    snapshotMenu_ = menuBar()->addMenu(tr("&Snapshot"));
    requestAct_ = snapshotMenu_->addAction(tr("&Request snapshot"), this, &MainWindow::requestSnapshot);
    requestAct_->setShortcut(QKeySequence(Qt::Key_F5));
    cancelAct_ = snapshotMenu_->addAction(tr("&Cancel snapshot"), this, &MainWindow::cancelSnapshot);
    cancelAct_->setShortcut(QKeySequence(Qt::Key_Escape));
    cancelAct_->setEnabled(false);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    traineeAct_ = view->addAction(tr("&Trainee view"));
    traineeAct_->setCheckable(true);
    traineeAct_->setShortcut(QKeySequence(Qt::Key_F11));
    traineeAct_->setToolTip(tr("Full-screen trainee display of the sensors the trainee may see (View > Trainee sees) with only "
                               "their display controls, locked: leaving it (F11) needs the instructor's PIN"));
    connect(traineeAct_, &QAction::triggered, this, [this](bool on) {
        if (on) enterTraineeViewAsking();
        else leaveTraineeViewAsking();
        traineeAct_->setChecked(trainee_);
    });
    // What the trainee view may show: the instructor's choice, remembered across sessions.
    QMenu* sees = view->addMenu(tr("Trainee &sees"));
    for (const QString& name : {tr("SAR"), tr("Visual"), tr("Infrared")}) {
        QAction* a = sees->addAction(name);
        a->setCheckable(true);
        traineeSensorActs_ << a;
        connect(a, &QAction::triggered, this, [this] { setTraineeSensors(traineeSensors()); });
    }
    {
        const QStringList saved = QSettings().value(settings::kTraineeSensors, QStringList{"sar"}).toStringList();
        const char* keys[] = {"sar", "visual", "ir"};
        for (int i = 0; i < 3; ++i) {
            const QSignalBlocker b(traineeSensorActs_[i]);
            traineeSensorActs_[i]->setChecked(saved.contains(keys[i]));
        }
        if (traineeSensors().empty()) traineeSensorActs_[0]->setChecked(true);
    }
    instructorActions_ << sees->menuAction();
    // The trainee's display as a second window, on a screen of its own beside the station.
    traineeScreenMenu_ = view->addMenu(tr("Trainee &display"));
    connect(traineeScreenMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildTraineeScreenMenu);
    rebuildTraineeScreenMenu();
    instructorActions_ << traineeScreenMenu_->menuAction();
    QAction* pin = view->addAction(tr("Set instructor &PIN…"), this, [this] {
        if (askToSetInstructorPin(this)) statusBar()->showMessage(tr("Instructor PIN set"), 5000);
    });
    pin->setObjectName("setInstructorPin");
    pin->setToolTip(tr("The PIN that leaving the trainee view asks for (stored salted and hashed)"));
    instructorActions_ << pin;
    view->addAction(tr("&Fit snapshot"), sarPanel_->sarView(), &ui::SarView::resetView)->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    historyAct_ = historyDock_->toggleViewAction();
    historyAct_->setText(tr("&History strip"));
    historyAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_H));
    view->addAction(historyAct_);

    // The trainee view disables everything that changes the request or the scene.
    instructorActions_ << fileMenu_->actions();
    instructorActions_ << requestAct_ << historyAct_;
}

void MainWindow::updateActions()
{
    const bool instructor = !trainee_;
    for (QAction* a : instructorActions_) a->setEnabled(instructor);
    requestAct_->setEnabled(instructor && model_->hasScene());
    cancelAct_->setEnabled(instructor && controller_->busy() && !controller_->isCancelling());
    fileMenu_->menuAction()->setVisible(instructor);
    snapshotMenu_->menuAction()->setVisible(instructor);
    requestPanel_->setEnabled(model_->hasScene());
    requestPanel_->requestButton()->setEnabled(model_->hasScene());
}

void MainWindow::openScene(const core::SceneRef& ref, std::optional<core::SnapshotRequest> request)
{
    statusBar()->showMessage(tr("Loading %1…").arg(sceneLabel(ref)));
    pendingSession_ = std::move(request);
    loader_.setFuture(runInBackground([ref] {
        LoadedScene r;
        r.ref = ref;
        try {
            r.scene = core::Scene::load(ref);
            r.map = ui::MapView::renderSceneImage(*r.scene, 1200);
        } catch (const std::exception& e) {
            r.error = QString::fromStdString(e.what());
        }
        return r;
    }));
}

void MainWindow::onSceneLoaded()
{
    const LoadedScene r = loader_.result();
    if (!r.error.isEmpty()) {
        pendingSession_.reset();
        pendingHistory_.clear();
        const QString msg = tr("Cannot open %1: %2").arg(sceneLabel(r.ref), r.error);
        emit sceneFailed(r.error);
        if (model_->hasScene()) {
            statusBar()->showMessage(tr("%1 not opened; %2 stays loaded").arg(sceneLabel(r.ref), sceneName()), 8000);
            // The current scene stays; the user asked for this one and is told why not.
            requestPanel_->showMessage(msg, RequestPanel::MessageKind::Error);
            QMessageBox::warning(this, tr("Cannot open scene"), r.error);
            return;
        }
        statusBar()->showMessage(tr("Scene not loaded"), 5000);
        // Nothing open yet (a bad manifest at start): the last scene that opened, else the
        // default scene, with the error kept in the window.
        failedAtStart_ << r.ref;
        startError_ = startError_.isEmpty() ? msg : startError_ + "\n" + msg;
        std::optional<core::SceneRef> next;
        const auto last = sceneRefFromJson(QSettings().value(settings::kLastGoodScene).toString());
        const core::SceneRef def{"default", "", {}};
        if (last && !failedAtStart_.contains(*last)) next = last;
        else if (!failedAtStart_.contains(def)) next = def;
        if (next) {
            requestPanel_->showMessage(startError_ + "\n" + tr("Opening %1 instead.").arg(sceneLabel(*next)),
                                       RequestPanel::MessageKind::Error);
            openScene(*next);
        } else {
            requestPanel_->showMessage(startError_, RequestPanel::MessageKind::Error);
            sarPanel_->clear(tr("No scene could be opened"));
        }
        return;
    }
    // A new scene: what belonged to the old one goes (its image, its history).
    const QString pipelineError = controller_->setScene(r.scene);
    historyPanel_->clear();
    for (const auto& e : pendingHistory_) // a crashed session's history: requests, re-made on recall
        for (const auto& v : e.variants)
            historyPanel_->model()->addRestored(v.request, v.time, v.totalMs, v.sigma, v.centerRangeM, e.number);
    pendingHistory_.clear();
    sarPanel_->clear(restoredFrom_.isEmpty()
                         ? QString()
                         : tr("Session restored after an unexpected exit: request a snapshot (F5) or pick one from the history"));
    requestPanel_->mapView()->setScene(r.scene, r.map);
    core::SnapshotRequest req;
    if (pendingSession_) {
        req = *pendingSession_;
        pendingSession_.reset();
    } else {
        const auto& d = r.scene->defaults();
        const core::SnapshotRequest& keep = model_->request();
        req.params = keep.params;
        req.mode = keep.mode;
        req.seed = keep.seed;
        req.fidelity = keep.fidelity;
        req.patch.center = d.patchCenter;
        req.patch.scaleNmi = d.scaleNmi;
        req.patch.grid = d.grid;
        req.patch.ownship = d.ownship;
    }
    // Conditions that still hold stand (they come back after every cleared message); the
    // start's failures are said once.
    QStringList standing;
    if (!modeError_.isEmpty()) standing << modeError_;
    if (!pipelineError.isEmpty()) standing << tr("Snapshots cannot run: %1").arg(pipelineError);
    requestPanel_->setStandingMessage(standing.join('\n'));
    if (!failedAtStart_.isEmpty() || !startError_.isEmpty()) {
        QStringList all{startError_ + (failedAtStart_.isEmpty() ? QString() : "\n" + tr("Showing %1 instead.").arg(sceneLabel(r.ref)))};
        all << standing;
        requestPanel_->showMessage(all.join('\n'), RequestPanel::MessageKind::Error);
        failedAtStart_.clear();
        startError_.clear();
    }
    model_->setScene(r.scene, r.ref, req);
    updateActions();
    setWindowTitle(tr("sarsnap — %1").arg(sceneName()));
    statusBar()->showMessage(tr("Scene %1: %2 features").arg(sceneName()).arg(r.scene->features().size()), 5000);
    QSettings().setValue(settings::kLastGoodScene, sceneRefToJson(r.ref));
    if (!isDefault(r.ref)) addRecent(r.ref);
    if (!restoredFrom_.isEmpty()) {
        statusBar()->showMessage(restoredFrom_, 15000);
        restoredFrom_.clear();
    }
    emit sceneLoaded();
}

void MainWindow::restoreSession(const AutosavedSession& session)
{
    pendingHistory_ = session.history;
    restoredFrom_ = tr("Restored the session autosaved at %1 (the workstation did not exit cleanly)")
                        .arg(session.written.toLocalTime().toString("yyyy-MM-dd HH:mm:ss"));
    if (session.viewTab >= 0 && session.viewTab < views_->count()) views_->setCurrentIndex(session.viewTab);
    if (session.exercise) {
        exercise_->controller()->restore(session.exercise->exercise, session.exercise->file, session.exercise->resultsBase);
        restoredFrom_ += tr("; exercise '%1' with %n trial(s)%2", nullptr, static_cast<int>(session.exercise->exercise.trials.size()))
                             .arg(QString::fromStdString(session.exercise->exercise.name),
                                  session.exercise->file.isEmpty() ? tr(", not saved yet") : QString());
    }
    openScene(session.request.scene, session.request);
}

void MainWindow::requestSnapshot()
{
    if (trainee_) return;
    if (!model_->hasScene()) {
        requestPanel_->showMessage(tr("No scene is loaded yet."), RequestPanel::MessageKind::Refusal);
        return;
    }
    controller_->request(model_->request());
}

void MainWindow::cancelSnapshot() { controller_->cancel(); }

void MainWindow::setIdle()
{
    progressTimer_->stop();
    requestPanel_->setRunning(false);
    cancelAct_->setEnabled(false);
}

void MainWindow::onSnapshot(std::shared_ptr<const core::Snapshot> snap)
{
    setIdle();
    if (!(snap->request.scene == model_->sceneRef())) return; // made for a scene that has gone
    requestPanel_->clearMessage();                            // an earlier refusal or error no longer applies
    const HistoryModel::Place at = historyPanel_->add(snap, QDateTime::currentDateTime());
    const auto& variant = historyPanel_->model()->variant(at.row, at.variant);
    sarPanel_->showSnapshot(variant.snapshot, variant.time, sceneName());
    double cached = 0;
    for (const auto& t : snap->timings) cached += t.cached;
    statusBar()->showMessage(
        at.added ? tr("Snapshot in %1 ms (%2 stages reused)").arg(Labels::num(snap->totalMs, 1)).arg(cached)
                 : tr("The same request as history entry #%1: shown again, not added").arg(historyPanel_->model()->entry(at.row).number),
        8000);
    emit snapshotShown();
}

void MainWindow::recall(int row, int variant)
{
    const HistoryModel::Variant& v = historyPanel_->model()->variant(row, variant);
    // The entry's request back into the panel and the map; the operator's gain stays.
    core::SnapshotRequest r = v.request;
    r.params.gain = model_->request().params.gain;
    if (!v.snapshot) {
        // Let go to the memory budget (or restored after a crash): re-made, the same bytes.
        model_->setRequest(r);
        requestPanel_->mapView()->frameRequest();
        statusBar()->showMessage(tr("Re-making history entry #%1…").arg(historyPanel_->model()->entry(row).number));
        requestSnapshot();
        return;
    }
    sarPanel_->showSnapshot(v.snapshot, v.time, sceneName());
    model_->setRequest(r);
    requestPanel_->mapView()->frameRequest();
    emit snapshotShown();
}

std::unique_ptr<TraineeView> MainWindow::makeTraineeView()
{
    auto v = std::make_unique<TraineeView>(exercise_->controller());
    v->setSensors(traineeSensors());
    const auto& gain = model_->request().params.gain;
    v->setSarGain(gain.slope, gain.intercept); // from the instructor's; the trainee's own after
    v->showSnapshot(currentSnapshot());
    v->showSensorViews(correlation_->sensorViews());
    return v;
}

QList<TraineeView*> MainWindow::traineeViews() const
{
    QList<TraineeView*> all;
    if (traineeLock_) all << traineeLock_.get();
    if (traineeScreen_) all << traineeScreen_.get();
    return all;
}

void MainWindow::updateSensorWork()
{
    // Visual and IR are worked out for each snapshot while a trainee's window shows them.
    bool wanted = false;
    for (TraineeView* v : traineeViews())
        for (int i : v->sensors()) wanted = wanted || i != 0;
    correlation_->setComputeWhileHidden(wanted);
}

namespace {

/// Closes a trainee window that may be the sender of the signal being handled: deleted later.
void dropTraineeView(std::unique_ptr<TraineeView>& v)
{
    if (!v) return;
    v->release();
    v->close();
    v.release()->deleteLater();
}

} // namespace

bool MainWindow::setTraineeView(bool on)
{
    if (on == trainee_) {
        traineeAct_->setChecked(on);
        return true;
    }
    if (on && !instructorPinIsSet()) {
        // Without a PIN there would be no way out that the trainee could not take too.
        traineeAct_->setChecked(false);
        statusBar()->showMessage(tr("Set the instructor PIN first (View > Set instructor PIN…): leaving the trainee view asks for it"),
                                 10000);
        return false;
    }
    trainee_ = on;
    traineeAct_->setChecked(on);
    if (on) {
        wasMaximized_ = isMaximized();
        traineeLock_ = makeTraineeView();
        connect(traineeLock_.get(), &TraineeView::leaveRequested, this, [this] { setTraineeView(false); });
        // The trainee's window on this window's screen, then this one out of sight: nothing of
        // the instructor's is left to reach by key, mouse or menu.
        if (QScreen* here = screen()) traineeLock_->setGeometry(here->geometry());
        traineeLock_->showFullScreen();
        traineeLock_->raise();
        traineeLock_->activateWindow();
        // Every other window of the station goes too: hiding this one leaves its own windows
        // (a floating history strip, a sweep dialog) on screen. The trainee's display stays.
        hiddenForLock_.clear();
        for (QWidget* top : QApplication::topLevelWidgets())
            if (top != this && top->isVisible() && top != traineeLock_.get() && top != traineeScreen_.get() &&
                top->windowType() != Qt::ToolTip) {
                hiddenForLock_ << top;
                top->hide();
            }
        hide();
    } else {
        if (wasMaximized_) showMaximized();
        else showNormal();
        for (const QPointer<QWidget>& top : std::as_const(hiddenForLock_))
            if (top) top->show();
        hiddenForLock_.clear();
        raise();
        activateWindow();
        dropTraineeView(traineeLock_);
    }
    updateSensorWork();
    emit traineeViewChanged(on);
    updateActions();
    return true;
}

bool MainWindow::enterTraineeViewAsking()
{
    if (trainee_) return true;
    if (!instructorPinIsSet() && !askToSetInstructorPin(this)) {
        activateWindow(); // the keys come back here, not to wherever the dialog left them
        return false;
    }
    return setTraineeView(true);
}

bool MainWindow::showTraineeScreen(int index)
{
    const QList<QScreen*> screens = QGuiApplication::screens();
    if (index < 0 || index >= screens.size()) {
        statusBar()->showMessage(
            tr("There is no screen %1 (this display has %n screen(s))", nullptr, static_cast<int>(screens.size())).arg(index + 1), 10000);
        return false;
    }
    if (!traineeScreen_) {
        traineeScreen_ = makeTraineeView();
        connect(traineeScreen_.get(), &TraineeView::leaveRequested, this, &MainWindow::closeTraineeScreen);
        if (exercise_->controller()->running()) traineeScreen_->showTrial();
    }
    traineeScreenIndex_ = index;
    traineeScreen_->setScreen(screens[index]);
    traineeScreen_->setGeometry(screens[index]->geometry());
    traineeScreen_->showFullScreen();
    updateSensorWork();
    return true;
}

void MainWindow::closeTraineeScreen()
{
    dropTraineeView(traineeScreen_);
    traineeScreenIndex_ = -1;
    updateSensorWork();
}

void MainWindow::rebuildTraineeScreenMenu()
{
    traineeScreenMenu_->clear();
    const QList<QScreen*> screens = QGuiApplication::screens();
    for (int i = 0; i < screens.size(); ++i) {
        const QRect g = screens[i]->geometry();
        QAction* a = traineeScreenMenu_->addAction(
            tr("Trainee display on screen %1 (%2, %3 × %4)").arg(i + 1).arg(screens[i]->name()).arg(g.width()).arg(g.height()));
        a->setCheckable(true);
        a->setChecked(traineeScreen_ && traineeScreenIndex_ == i);
        connect(a, &QAction::triggered, this, [this, i] { showTraineeScreen(i); });
    }
    traineeScreenMenu_->addSeparator();
    QAction* off = traineeScreenMenu_->addAction(tr("No trainee display"), this, &MainWindow::closeTraineeScreen);
    off->setEnabled(traineeScreen_ != nullptr);
}

std::vector<int> MainWindow::traineeSensors() const
{
    std::vector<int> s;
    for (int i = 0; i < traineeSensorActs_.size(); ++i)
        if (traineeSensorActs_[i]->isChecked()) s.push_back(i);
    return s;
}

void MainWindow::setTraineeSensors(const std::vector<int>& sensors)
{
    for (int i = 0; i < traineeSensorActs_.size(); ++i)
        traineeSensorActs_[i]->setChecked(std::find(sensors.begin(), sensors.end(), i) != sensors.end());
    if (traineeSensors().empty()) traineeSensorActs_[0]->setChecked(true); // at least one: the SAR stays
    QStringList names;
    const char* keys[] = {"sar", "visual", "ir"};
    for (int i : traineeSensors()) names << keys[i];
    QSettings().setValue(settings::kTraineeSensors, names);
    for (TraineeView* v : traineeViews()) v->setSensors(traineeSensors());
    updateSensorWork();
}

bool MainWindow::leaveTraineeViewAsking()
{
    if (!trainee_) return true;
    // The PIN, and nothing about what is behind it. A wrong or empty one keeps the lock.
    if (!askForInstructorPin(traineeLock_.get())) return false;
    return setTraineeView(false);
}

bool MainWindow::saveSession(const QString& given)
{
    const QString path = withJsonSuffix(given);
    try {
        core::writeRequestFile(model_->request(), path.toStdString());
        rememberFolder(FileKind::Session, path);
        statusBar()->showMessage(tr("Session saved to %1").arg(path), 5000);
        requestPanel_->clearMessage();
        return true;
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Cannot save session"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::loadSession(const QString& path)
{
    try {
        core::SnapshotRequest r = core::readRequestFile(path.toStdString(), model_->request());
        rememberFolder(FileKind::Session, path);
        if (r.scene.manifest.empty() && r.scene.dem.empty()) r.scene = model_->sceneRef();
        // A manifest named relative to the session file, as the CLI reads it.
        const std::filesystem::path m(r.scene.manifest);
        if (!r.scene.manifest.empty() && r.scene.manifest != "default" && m.is_relative())
            r.scene.manifest = (std::filesystem::path(path.toStdString()).parent_path() / m).string();
        if (r.scene == model_->sceneRef() && model_->hasScene()) {
            model_->setRequest(r);
            emit sceneLoaded();
        } else {
            openScene(r.scene, r);
        }
        return true;
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Cannot load session"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::exportSnapshot(const QString& prefixOrFile)
{
    const auto shown = currentSnapshot();
    if (!shown) {
        requestPanel_->showMessage(tr("There is no snapshot to export yet."), RequestPanel::MessageKind::Refusal);
        return false;
    }
    QString prefix = prefixOrFile;
    for (const char* ext : {".png", ".tif", ".json"})
        if (prefix.endsWith(QLatin1String(ext))) prefix.chop(static_cast<int>(std::strlen(ext)));
    try {
        core::Snapshot s = *shown;
        s.request.params.gain = model_->request().params.gain;
        // Never over the scene's own files (the export is all or nothing: output/SnapshotWriter.h).
        std::vector<std::string> inputs;
        if (const auto scene = model_->scene()) {
            inputs.push_back(scene->sourcePath());
            for (const auto& d : scene->dems()) inputs.push_back(d->path());
            for (const auto& r : scene->featureReports()) inputs.push_back(r.path);
        }
        // The visual and IR views made on this snapshot's plan view join the same all-or-nothing
        // set, as `sarsnap-cli snapshot --sensors sar,visual,ir` writes them.
        const auto views = correlation_->sensorViews();
        const bool withSensors = views && views->planView == shown->planView && !views->visual.empty();
        std::vector<std::string> outputs = core::snapshotOutputPaths(prefix.toStdString(), false);
        if (withSensors)
            for (const auto& p : core::sensorOutputPaths(prefix.toStdString(), core::SensorSet{false, true, true})) outputs.push_back(p);
        core::refuseOutputsThatAreInputs(outputs, inputs);
        core::AtomicFiles set;
        core::addSnapshotFiles(s, prefix.toStdString(), false, set);
        if (withSensors) core::addSensorFiles(*views, prefix.toStdString(), set);
        set.commit();
        rememberFolder(FileKind::Export, prefix);
        statusBar()->showMessage(withSensors ? tr("Exported %1.png, .tif and .json with the visual and IR views (_visual, _ir)").arg(prefix)
                                             : tr("Exported %1.png, .tif and .json").arg(prefix),
                                 5000);
        requestPanel_->clearMessage();
        return true;
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Cannot export"), QString::fromStdString(e.what()));
        return false;
    }
}

void MainWindow::openSceneDialog()
{
    const QString path = openFileDialog(this, FileKind::Scene, tr("Open scene"), tr("Scene manifests (*.json)"));
    if (!path.isEmpty()) openScene(core::SceneRef{path.toStdString(), "", {}});
}

void MainWindow::openDemDialog()
{
    const QString dem =
        openFileDialog(this, FileKind::Dem, tr("Open DEM"), tr("DEMs (*.dt0 *.dt1 *.dt2 *.hgt *.zip *.tif *.tiff *.vrt);;All files (*)"));
    if (dem.isEmpty()) return;
    // The DEM is checked before the feature files are asked for (a wrong file is said at once).
    if (const QString problem = demFileProblem(dem); !problem.isEmpty()) {
        statusBar()->showMessage(tr("DEM not opened"), 5000);
        requestPanel_->showMessage(problem, RequestPanel::MessageKind::Error);
        QMessageBox::warning(this, tr("Cannot open DEM"), problem);
        return;
    }
    const QStringList features = openFilesDialog(this, FileKind::Features, tr("Feature files (optional)"),
                                                 tr("Features (*.gpkg *.shp *.geojson *.json *.osm *.pbf *.gz *.sqlite);;All files (*)"),
                                                 QFileInfo(dem).absolutePath());
    core::SceneRef ref;
    ref.dem = dem.toStdString();
    for (const QString& f : features) ref.features.push_back(f.toStdString());
    openScene(ref);
}

void MainWindow::addRecent(const core::SceneRef& ref)
{
    QSettings s;
    QStringList recent = s.value(settings::kRecentScenes).toStringList();
    const QString entry = sceneRefToJson(ref);
    recent.removeAll(entry);
    recent.prepend(entry);
    while (recent.size() > settings::kMaxRecent) recent.removeLast();
    s.setValue(settings::kRecentScenes, recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    recentMenu_->clear();
    const QStringList recent = QSettings().value(settings::kRecentScenes).toStringList();
    for (const QString& entry : recent) {
        const auto ref = sceneRefFromJson(entry);
        if (!ref) continue;
        QAction* a = recentMenu_->addAction(sceneLabel(*ref), this, [this, r = *ref] { openScene(r); });
        QStringList tip{QString::fromStdString(ref->dem.empty() ? ref->manifest : ref->dem)};
        for (const auto& f : ref->features) tip << QString::fromStdString(f);
        a->setToolTip(tip.join('\n'));
    }
    recentMenu_->setEnabled(!recentMenu_->isEmpty() && !trainee_);
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (trainee_) setTraineeView(false); // the instructor's layout is what is remembered
    closeTraineeScreen();
    QSettings s;
    s.setValue(settings::kGeometry, saveGeometry());
    s.setValue(settings::kState, saveState());
    s.setValue(settings::kSplitter, split_->saveState());
    s.setValue(settings::kBasemapDim, requestPanel_->basemapDimSlider()->value());
    s.setValue(settings::kLastRequest, QString::fromStdString(core::requestToJson(model_->request()).dump()));
    controller_->cancel();
    autosave_->markClean();
    QMainWindow::closeEvent(e);
}

} // namespace sarsnap::app
