#pragma once
// The workstation's main window: it composes the panels and owns the menus, scene loading,
// sessions and settings. Left: the request panel (map and request controls); right, in a
// remembered splitter: the view tabs, whose first is the SAR panel; bottom: the history strip
// (a dock that can be hidden). The request and its rules live in the RequestModel, not here.
//
// Where the next panels go: addViewPanel() adds a tab beside the SAR display (visual/IR
// correlation, experimenter tuning, exercises); a panel takes the RequestModel (and the
// SnapshotController's results through snapshotShown) as the SAR panel does.
//
// The trainee view is a lock: a window of its own (TraineeView) with only what the aircraft's
// display would show (the allowed sensors, their display controls, a range/azimuth cursor),
// full screen while this window is hidden; leaving it needs the instructor's PIN
// (InstructorPin.h), and it cannot be entered before a PIN is set. The same window can also run
// beside this one on a second screen (showTraineeScreen), following the snapshots live.
#include "SessionAutosave.h"
#include "sar/Snapshot.h"
#include "sar/SnapshotRequest.h"

#include <QFutureWatcher>
#include <QList>
#include <QMainWindow>
#include <QPointer>

#include <memory>
#include <optional>

class QAction;
class QDockWidget;
class QMenu;
class QSplitter;
class QTabWidget;
class QTimer;

namespace sarsnap::app {

class CorrelationPanel;
class ExercisePanel;
class HistoryPanel;
class RequestModel;
class RequestPanel;
class SarPanel;
class SnapshotController;
class TraineeView;

struct LoadedScene {
    std::shared_ptr<core::Scene> scene;
    core::SceneRef ref;
    QImage map;
    QString error;
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// `modeTable`: the radar mode table to offer (empty: resources/radar_modes.json). A table
    /// that cannot be read is reported in the window, which keeps running.
    explicit MainWindow(QWidget* parent = nullptr, const QString& modeTable = {});
    ~MainWindow() override;

    /// Loads a scene off the GUI thread; sceneLoaded() or sceneFailed() follows. The current
    /// scene and snapshot stay until the new scene is ready; then the old scene's image and
    /// history go. With `request`, that request (a loaded session) is applied instead of the
    /// scene's defaults. When no scene is open yet (at start) a failure falls back to the last
    /// scene that opened, else the default scene, with the error shown in the window.
    void openScene(const core::SceneRef& ref, std::optional<core::SnapshotRequest> request = std::nullopt);
    void openScene(const QString& manifestOrDefault) { openScene(core::SceneRef{manifestOrDefault.toStdString(), "", {}}); }

    /// Requests a snapshot of the current request (F5).
    void requestSnapshot();
    void cancelSnapshot();

    /// Enters or leaves the locked trainee view without asking. Entering is refused (false)
    /// while no instructor PIN is set: the lock would have no way out the trainee lacks.
    bool setTraineeView(bool on);
    bool traineeView() const { return trainee_; }
    /// F11's way in: asks the instructor to set a PIN first when none is set.
    bool enterTraineeViewAsking();
    /// Asks for the instructor's PIN, then leaves the trainee view; a wrong or empty PIN stays.
    bool leaveTraineeViewAsking();
    /// The locked trainee view's window while it is on (else nullptr).
    TraineeView* traineeWindow() const { return traineeLock_.get(); }
    /// The trainee's display as a second window, full screen on screen `index` (0-based; the
    /// menu and --trainee-screen count from 1); false when there is no such screen.
    bool showTraineeScreen(int index);
    void closeTraineeScreen();
    TraineeView* traineeScreen() const { return traineeScreen_.get(); }

    /// Saves the request as a session file (".json" added when missing).
    bool saveSession(const QString& path);
    bool loadSession(const QString& path);
    bool exportSnapshot(const QString& prefix);
    /// Brings back a session a crash left (SessionAutosave::readCrashed): its scene, request,
    /// history (as requests, re-made when recalled) and view.
    void restoreSession(const AutosavedSession& session);
    SessionAutosave* autosave() const { return autosave_; }

    /// Adds a panel as a tab beside the SAR display; returns its tab index.
    int addViewPanel(QWidget* panel, const QString& title);

    RequestModel* model() const { return model_; }
    RequestPanel* requestPanel() const { return requestPanel_; }
    SarPanel* sarPanel() const { return sarPanel_; }
    HistoryPanel* historyPanel() const { return historyPanel_; }
    QDockWidget* historyDock() const { return historyDock_; }
    QTabWidget* views() const { return views_; }
    QSplitter* splitter() const { return split_; }
    SnapshotController* controller() const { return controller_; }
    std::shared_ptr<const core::Scene> scene() const;
    const core::SnapshotRequest& currentRequest() const;
    std::shared_ptr<const core::Snapshot> currentSnapshot() const;
    QString sceneName() const;
    QAction* requestAction() const { return requestAct_; }
    QAction* cancelAction() const { return cancelAct_; }
    QAction* traineeAction() const { return traineeAct_; }
    /// The sensors the trainee view shows (0 SAR, 1 visual, 2 IR), the instructor's choice in
    /// View > Trainee sees; with more than the SAR the trainee's window shows them linked.
    std::vector<int> traineeSensors() const;
    void setTraineeSensors(const std::vector<int>& sensors);
    CorrelationPanel* correlationPanel() const { return correlation_; }
    ExercisePanel* exercisePanel() const { return exercise_; }
    QMenu* fileMenu() const { return fileMenu_; }
    QMenu* snapshotMenu() const { return snapshotMenu_; }
    QMenu* recentMenu() const { return recentMenu_; }

signals:
    void sceneLoaded();
    void sceneFailed(const QString& message);
    void snapshotShown();
    void snapshotFailed(const QString& message);
    void traineeViewChanged(bool on);

protected:
    void closeEvent(QCloseEvent*) override;

private:
    void buildMenus();
    void loadModes(const QString& path);
    void onSceneLoaded();
    void onSnapshot(std::shared_ptr<const core::Snapshot> snap);
    void recall(int row, int variant);
    void setIdle();
    void addRecent(const core::SceneRef& ref);
    void rebuildRecentMenu();
    void openSceneDialog();
    void openDemDialog();
    void updateActions();
    std::unique_ptr<TraineeView> makeTraineeView();
    QList<TraineeView*> traineeViews() const;
    void updateSensorWork();
    void rebuildTraineeScreenMenu();

    RequestModel* model_ = nullptr;
    SnapshotController* controller_ = nullptr;
    RequestPanel* requestPanel_ = nullptr;
    SarPanel* sarPanel_ = nullptr;
    CorrelationPanel* correlation_ = nullptr;
    ExercisePanel* exercise_ = nullptr;
    QList<QAction*> traineeSensorActs_; ///< SAR, visual, IR
    HistoryPanel* historyPanel_ = nullptr;
    QDockWidget* historyDock_ = nullptr;
    QTabWidget* views_ = nullptr;
    QSplitter* split_ = nullptr;
    QFutureWatcher<LoadedScene> loader_;
    std::optional<core::SnapshotRequest> pendingSession_;
    std::vector<AutosavedSession::HistoryEntry> pendingHistory_; ///< applied when the scene opens
    QString restoredFrom_;
    QList<core::SceneRef> failedAtStart_; ///< refs tried while no scene is open
    QString startError_;                  ///< shown once the fallback scene is open
    QString modeError_;                   ///< the mode table could not be read: stands until restart
    bool trainee_ = false;
    std::unique_ptr<TraineeView> traineeLock_, traineeScreen_;
    QList<QPointer<QWidget>> hiddenForLock_; ///< the station's other windows, shown again on leaving
    int traineeScreenIndex_ = -1;
    QMenu* traineeScreenMenu_ = nullptr;
    bool wasMaximized_ = false;
    QMenu *fileMenu_ = nullptr, *snapshotMenu_ = nullptr, *recentMenu_ = nullptr;
    QAction *requestAct_ = nullptr, *cancelAct_ = nullptr, *traineeAct_ = nullptr, *historyAct_ = nullptr;
    QList<QAction*> instructorActions_; ///< every action the trainee view disables
    QTimer* progressTimer_ = nullptr;
    SessionAutosave* autosave_ = nullptr;
};

} // namespace sarsnap::app
