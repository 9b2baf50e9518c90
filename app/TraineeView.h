#pragma once
// The trainee's display: its own top-level window, built of its own widgets (not the
// instructor's tabs with parts hidden), so no key, shortcut, menu or tab switch in it can reach
// the map, the request, the layer values or the workbench: none of them is in this tree.
//
// What it holds: the sensors the instructor allows (View > Trainee sees: SAR, visual, IR) with
// their display controls only (the SAR's receiver gain and contrast; IR palette, level and gain;
// the view mode when more than one sensor shows), a range/azimuth cursor readout, and the page
// where the trainee answers an exercise trial (TrialAnswerView). It follows the instructor's
// snapshots (showSnapshot, showSensorViews); the trainee's gain is the trainee's own.
//
// Used two ways by MainWindow: the locked trainee view (F11: this window full screen, the
// instructor's window hidden) and a second display beside the instructor's station
// (--trainee-screen N, View > Trainee display on screen N). Either way it closes only after
// release(): F11 here asks for the instructor's PIN and then emits leaveRequested().
#include "sar/Snapshot.h"
#include "sensors/SensorViews.h"

#include <QWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QStackedWidget;

namespace sarsnap::ui {
class GainHistogram;
class LinkedViews;
class SarView;
} // namespace sarsnap::ui

namespace sarsnap::app {

class ExerciseController;
class TrialAnswerView;

class TraineeView : public QWidget {
    Q_OBJECT
public:
    /// `parent` is normally none: the trainee's window is a tree of its own.
    explicit TraineeView(ExerciseController* exercise, QWidget* parent = nullptr);
    ~TraineeView() override;

    /// The sensors shown (0 SAR, 1 visual, 2 IR; at least one).
    void setSensors(const std::vector<int>& allowed);
    const std::vector<int>& sensors() const { return sensors_; }
    /// The instructor's latest snapshot (the image only is used: final layer, no caption).
    void showSnapshot(std::shared_ptr<const core::Snapshot> snapshot);
    /// Visual and IR on a snapshot's plan view (ignored until they match the shown snapshot).
    void showSensorViews(std::shared_ptr<const core::SensorViews> views);
    /// The SAR display gain to start from (the LUT's slope and x-intercept).
    void setSarGain(double slope, double intercept);

    /// The exercise page, "preparing" until the trial's image is ready.
    void showTrial();
    /// Back to the sensors (the next snapshot also brings them back after a finished trial).
    void showSensors();
    bool showingTrial() const;

    /// Lets the window close (the instructor's PIN was given, or the instructor closed it).
    void release() { released_ = true; }

    ui::SarView* sarView() const { return sar_; }
    ui::LinkedViews* linkedViews() const { return linked_; }
    QSlider* sarGainSlider() const { return sarGain_; }
    QDoubleSpinBox* contrastSpin() const { return contrast_; }
    QComboBox* paletteBox() const { return palette_; }
    QComboBox* viewModeBox() const { return mode_; }
    QLabel* readout() const { return readout_; }
    TrialAnswerView* trialView() const { return trial_; }
    std::shared_ptr<const core::Snapshot> snapshot() const { return snap_; }

signals:
    /// The instructor gave the right PIN here (F11): the window may go.
    void leaveRequested();

protected:
    void closeEvent(QCloseEvent*) override;

private:
    void askToLeave();
    void sarGainChanged();
    void refreshImages();
    void fillModes();
    void applyMode();
    void showRangeAzimuth(QPointF imagePoint);

    ExerciseController* exercise_;
    std::vector<int> sensors_{0};
    std::shared_ptr<const core::Snapshot> snap_;
    std::shared_ptr<const core::SensorViews> views_;
    bool released_ = false, finished_ = false;
    int gain_ = 0; ///< the trainee's gain in grey levels (right = brighter): the LUT's x-intercept negated

    QStackedWidget* pages_ = nullptr;
    QWidget* sensorPage_ = nullptr;
    ui::SarView* sar_ = nullptr;
    ui::LinkedViews* linked_ = nullptr;
    QWidget *sarRow_ = nullptr, *irRow_ = nullptr, *viewRow_ = nullptr;
    QSlider* sarGain_ = nullptr;
    QLabel* sarGainValue_ = nullptr;
    QDoubleSpinBox* contrast_ = nullptr;
    QPushButton* sarReset_ = nullptr;
    ui::GainHistogram* histogram_ = nullptr;
    QComboBox *palette_ = nullptr, *mode_ = nullptr;
    QCheckBox* autoGain_ = nullptr;
    QDoubleSpinBox *irLevel_ = nullptr, *irGain_ = nullptr;
    QSlider* mix_ = nullptr;
    QLabel* readout_ = nullptr;
    TrialAnswerView* trial_ = nullptr;
};

} // namespace sarsnap::app
