#pragma once
// The workstation's main window. For now: the scene's terrain overview, the scene menu and a
// status bar; the map, SAR display and tuning panels of later issues slot into its docks.
#include <QFutureWatcher>
#include <QMainWindow>

#include <memory>

namespace sarsnap::core { class Scene; }
namespace sarsnap::ui { class TerrainOverview; }

namespace sarsnap::app {

struct LoadedScene {
    std::shared_ptr<core::Scene> scene;
    QImage overview;
    QString error;
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Loads a scene manifest (or "default") off the GUI thread; sceneLoaded() or an error
    /// dialog follows. The current scene stays until the new one is ready.
    void openScene(const QString& manifestOrDefault);
    std::shared_ptr<core::Scene> scene() const { return scene_; }
    ui::TerrainOverview* overview() const { return overview_; }

signals:
    void sceneLoaded();
    void sceneFailed(const QString& message);

private:
    void openSceneDialog();
    void onLoaded();

    ui::TerrainOverview* overview_ = nullptr;
    std::shared_ptr<core::Scene> scene_;
    QFutureWatcher<LoadedScene> loader_;
};

} // namespace sarsnap::app
