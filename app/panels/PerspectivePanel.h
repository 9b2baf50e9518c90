#pragma once
// The out-the-window tab: the perspective view (widgets/PerspectiveView, VTK in Qt 6) of the
// request's patch from the ownship, with the experimenter's polygon budget of the visual
// database's terrain (the AVTS had 4,000; up to 1,000,000), the report's correlation mode
// (high-density or correlated: the radar's terrain from this very mesh) and a button that puts the
// camera back at the ownship after orbiting. The mesh, the ground colours and the patch drape are
// prepared off the GUI thread whenever the geometry or the budget changes and the tab is shown.
#include "sar/SnapshotRequest.h"

#include <QFutureWatcher>
#include <QWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTimer;

namespace sarsnap::ui {
class PerspectiveView;
struct OtwInputs;
struct DrapeImage;
} // namespace sarsnap::ui

namespace sarsnap::app {

class RequestModel;

class PerspectivePanel : public QWidget {
    Q_OBJECT
public:
    PerspectivePanel(RequestModel* model, QWidget* parent = nullptr);
    ~PerspectivePanel() override;

    ui::PerspectiveView* view() const { return view_; }
    QSpinBox* polygonsBox() const { return polygons_; }
    QComboBox* correlationBox() const { return correlation_; }
    QPushButton* ownshipButton() const { return ownship_; }
    /// Whether a scene preparation is running (tests wait for it).
    bool busy() const { return watcher_.isRunning(); }
    /// The key (geometry and budget) of the scene on screen; empty before the first.
    const std::string& shownKey() const { return shownKey_; }

signals:
    void sceneShown();

protected:
    void showEvent(QShowEvent* e) override;

private:
    struct Prepared;
    void requestChanged();
    void rebuildIfNeeded();
    void onPrepared();
    std::string keyOf(const core::SnapshotRequest& r) const;

    RequestModel* model_;
    ui::PerspectiveView* view_ = nullptr;
    QSpinBox* polygons_ = nullptr;
    QComboBox* correlation_ = nullptr;
    QPushButton* ownship_ = nullptr;
    QCheckBox* smooth_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* hostingLabel_ = nullptr;
    QTimer* debounce_ = nullptr;
    QFutureWatcher<std::shared_ptr<Prepared>> watcher_;
    std::string shownKey_, runningKey_;
};

} // namespace sarsnap::app
