#pragma once
// The SAR panel: the image (framed, with range marks) under its caption (scene, time, patch,
// range, scale, altitude, heading, preset, mode) and a stale mark when the request changed after
// it; the display controls (layer, the operator's gain with its value, reset and the histogram
// with the LUT over it); the simulation rows (radar mode, noise sigma and threshold with their
// "from mode" state, seed) and the readout under the cursor. The instructor's only: the trainee
// has a window of its own (TraineeView).
#include "Labels.h"
#include "sar/Snapshot.h"

#include <QDateTime>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;

namespace sarsnap::ui {
class GainHistogram;
class SarView;
} // namespace sarsnap::ui

namespace sarsnap::app {

class RequestModel;

class SarPanel : public QWidget {
    Q_OBJECT
public:
    SarPanel(RequestModel* model, QWidget* parent = nullptr);

    /// Fills the mode combo from the table (nullptr: only the request's own mode is offered).
    void setModes(const core::RadarModeTable* modes);
    /// Shows a snapshot made at `time` of the scene called `sceneName`.
    void showSnapshot(std::shared_ptr<const core::Snapshot> snapshot, const QDateTime& time, const QString& sceneName);
    void clear(const QString& placeholder = {});
    std::shared_ptr<const core::Snapshot> snapshot() const { return shown_; }
    bool stale() const { return stale_; }

    void setLayer(SarLayer layer);
    SarLayer layer() const;
    /// The operator's gain in grey levels (right = brighter): the LUT's x-intercept negated.
    int operatorGain() const;
    void setOperatorGain(int gain);
    /// The gain slider is fine in the middle and coarse at the ends: positions within
    /// +-kFineGain are grey levels one for one, beyond that each position is kCoarseStep levels,
    /// up to the intercept field's range.
    static constexpr int kFineGain = 64, kCoarseStep = 3;
    static int gainAtPosition(int position);
    static int positionForGain(int gain);
    /// "range 9.87 nmi  azimuth +1.23° from the line of sight" of image point (row, col)
    /// (fractional, pixel centres at +0.5): what an aircraft's display gives, no layer values.
    static QString rangeAzimuthText(const core::Snapshot& s, double row, double col);
    void resetGain();
    double slope() const;

    ui::SarView* sarView() const { return sar_; }
    ui::GainHistogram* histogram() const { return histogram_; }
    QLabel* caption() const { return caption_; }
    QLabel* staleLabel() const { return staleLabel_; }
    QLabel* readout() const { return readout_; }
    QComboBox* layerCombo() const { return layerCombo_; }
    QSlider* gainSlider() const { return gainSlider_; }
    QLabel* gainValue() const { return gainValue_; }
    QPushButton* gainReset() const { return gainReset_; }
    QDoubleSpinBox* slopeSpin() const { return slopeSpin_; }
    QComboBox* modeCombo() const { return modeCombo_; }
    QDoubleSpinBox* sigmaSpin() const { return sigmaSpin_; }
    QCheckBox* sigmaFromMode() const { return sigmaMode_; }
    QDoubleSpinBox* thresholdSpin() const { return thresholdSpin_; }
    QCheckBox* thresholdFromMode() const { return thresholdMode_; }
    QSpinBox* seedSpin() const { return seedSpin_; }
    QWidget* simulationRow() const { return simRow_; }

signals:
    /// A noise, mode or seed edit was applied to an image on screen that is otherwise current:
    /// re-run (only the noise stage runs).
    void noiseEdited();

private:
    void showLayer();
    void sync(); ///< model -> mode/noise/gain controls
    void updateStale();
    void updateReadout(int row, int col);
    void gainChanged();
    void noiseControlsEdited();

    RequestModel* model_;
    std::shared_ptr<const core::Snapshot> shown_;
    bool stale_ = false;
    ui::SarView* sar_ = nullptr;
    ui::GainHistogram* histogram_ = nullptr;
    QLabel *caption_ = nullptr, *staleLabel_ = nullptr, *readout_ = nullptr, *gainValue_ = nullptr, *layerLabel_ = nullptr;
    QComboBox *layerCombo_ = nullptr, *modeCombo_ = nullptr;
    QSlider* gainSlider_ = nullptr;
    int gain_ = 0; ///< the operator's gain (the slider's position only shows it)
    QPushButton* gainReset_ = nullptr;
    QDoubleSpinBox *slopeSpin_ = nullptr, *sigmaSpin_ = nullptr, *thresholdSpin_ = nullptr;
    QCheckBox *sigmaMode_ = nullptr, *thresholdMode_ = nullptr;
    QSpinBox* seedSpin_ = nullptr;
    QWidget* simRow_ = nullptr;
};

} // namespace sarsnap::app
