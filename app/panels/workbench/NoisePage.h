#pragma once
// The noise page: Rayleigh speckle by radar mode. The radar modes in a table (pick a mode by its
// row; sigma and threshold editable, see RadarModeTableModel), the seed, and the histogram of
// the noise the last snapshot added against the Rayleigh density.
#include "WorkbenchPage.h"

class QPushButton;
class QSpinBox;
class QTableView;

namespace sarsnap::ui {
class NoiseHistogram;
}

namespace sarsnap::app {

class RadarModeTableModel;

class NoisePage : public WorkbenchPage {
    Q_OBJECT
public:
    NoisePage(RequestModel* model, Commit offer, QWidget* parent = nullptr);
    void sync() override;
    void showSnapshot(const std::shared_ptr<const core::Snapshot>& snapshot) override;

    QTableView* modeView() const { return view_; }
    RadarModeTableModel* modeModel() const { return modes_; }
    QSpinBox* seedSpin() const { return seed_; }
    QPushButton* modeValuesButton() const { return modeValues_; }
    ui::NoiseHistogram* noiseHistogram() const { return histogram_; }

private:
    RadarModeTableModel* modes_ = nullptr;
    QTableView* view_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QPushButton* modeValues_ = nullptr;
    ui::NoiseHistogram* histogram_ = nullptr;
};

} // namespace sarsnap::app
