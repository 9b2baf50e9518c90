#pragma once
// The squint-dependent blur page: the two squint thresholds on a dial showing the current
// geometry's squint, the large and small kernels as editable tables, and their point-spread
// functions with the one that applies now highlighted.
#include "WorkbenchPage.h"

namespace sarsnap::ui {
class KernelEditor;
class PsfPreview;
class SquintDial;
} // namespace sarsnap::ui

namespace sarsnap::app {

class BlurPage : public WorkbenchPage {
    Q_OBJECT
public:
    BlurPage(RequestModel* model, Commit offer, QWidget* parent = nullptr);
    void sync() override;

    ui::KernelEditor* largeKernel() const { return large_; }
    ui::KernelEditor* smallKernel() const { return small_; }
    ui::PsfPreview* psfPreview() const { return psf_; }
    ui::SquintDial* squintDial() const { return dial_; }

private:
    ui::KernelEditor *large_ = nullptr, *small_ = nullptr;
    ui::PsfPreview* psf_ = nullptr;
    ui::SquintDial* dial_ = nullptr;
    QLabel* now_ = nullptr; ///< which kernel applies at the current geometry
};

} // namespace sarsnap::app
