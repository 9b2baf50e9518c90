#pragma once
// The correlation panel: the SAR snapshot and the visual and IR plan views of the same
// patch on the same grid, side by side or one at a time (flip), or two overlaid (swipe, blend),
// with a linked cursor (a crosshair at the same ground point in all three and a readout of its
// lat/lon and every layer) and linked zoom and pan. Time of day (a slider: visual and IR follow
// live, computed off the GUI thread on the snapshot's own geometry and plan view; the thermal
// tables are reused within the day), band, palette (white-hot / black-hot), level and gain or
// automatic gain.
#include "sar/Snapshot.h"
#include "sensors/SensorViews.h"

#include <QFutureWatcher>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace sarsnap::core {
class SensorPipeline;
class Scene;
} // namespace sarsnap::core
namespace sarsnap::ui {
class LinkedViews;
}

namespace sarsnap::app {

class FieldEditors;
class RequestModel;

class CorrelationPanel : public QWidget {
    Q_OBJECT
public:
    explicit CorrelationPanel(RequestModel* model, QWidget* parent = nullptr);
    ~CorrelationPanel() override;
    /// The SAR snapshot whose plan view the visual and IR views are made on.
    void showSnapshot(std::shared_ptr<const core::Snapshot> snap);
    ui::LinkedViews* views() const { return views_; }
    QSlider* timeSlider() const { return time_; }
    QComboBox* bandBox() const { return band_; }
    QComboBox* paletteBox() const { return palette_; }
    QComboBox* modeBox() const { return mode_; }
    QLabel* readout() const { return readout_; }
    /// The last views computed (empty before the first).
    std::shared_ptr<const core::SensorViews> sensorViews() const { return current_; }
    /// Local mean solar time of the slider, minutes after midnight.
    int minutesOfDay() const;
    void setMinutesOfDay(int minutes);
    /// Computes visual and IR for each new snapshot even while the panel is hidden (a trainee
    /// display shows them); otherwise only when shown.
    void setComputeWhileHidden(bool on);

signals:
    /// A new pair of visual and IR views is on screen.
    void viewsUpdated();

protected:
    void showEvent(QShowEvent*) override;

private:
    void compute();
    void onComputed();
    void refreshIr();
    void updateReadout(QPointF imagePoint);
    void fillModes(const std::vector<int>& allowed);
    void applyMode();
    core::Environment environment() const;

    RequestModel* model_;
    ui::LinkedViews* views_ = nullptr;
    QSlider* time_ = nullptr;
    QLabel* timeLabel_ = nullptr;
    QComboBox *band_ = nullptr, *palette_ = nullptr, *mode_ = nullptr;
    QDoubleSpinBox *level_ = nullptr, *gain_ = nullptr;
    QCheckBox* autoGain_ = nullptr;
    QSlider* mix_ = nullptr;
    QLabel* readout_ = nullptr;
    QLabel* status_ = nullptr;
    std::shared_ptr<const core::Snapshot> snap_;
    std::shared_ptr<const core::Scene> pipelineScene_;
    std::shared_ptr<core::SensorPipeline> pipeline_;
    std::shared_ptr<const core::SensorViews> current_;
    /// A background computation's outcome: the views, or why there are none.
    struct Computed {
        std::shared_ptr<const core::SensorViews> views;
        QString error;
    };
    QFutureWatcher<Computed>* watcher_ = nullptr;
    bool again_ = false; ///< inputs changed while a job ran: run once more when it ends
    QString error_;
    /// The weather of the request (air, humidity, wind, cloud), bound by field path.
    std::unique_ptr<FieldEditors> weather_;
    bool computeWhileHidden_ = false;
};

} // namespace sarsnap::app
