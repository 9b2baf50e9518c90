#pragma once
// The shadows and fidelity page: a fidelity preset as a starting point, the accuracy knobs of
// the shadow engine and the plan view, and the low-pass kernel on the shadow mask.
#include "WorkbenchPage.h"

class QComboBox;

namespace sarsnap::ui {
class KernelEditor;
}

namespace sarsnap::app {

class ShadowPage : public WorkbenchPage {
    Q_OBJECT
public:
    ShadowPage(RequestModel* model, Commit offer, QWidget* parent = nullptr);
    void sync() override;

    ui::KernelEditor* smoothKernel() const { return smooth_; }
    QComboBox* fidelityCombo() const { return fidelity_; }
    QComboBox* sweepCombo() const { return sweep_; }

private:
    ui::KernelEditor* smooth_ = nullptr;
    QComboBox *fidelity_ = nullptr, *sweep_ = nullptr;
};

} // namespace sarsnap::app
