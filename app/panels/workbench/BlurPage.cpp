#include "BlurPage.h"

#include "KernelEditor.h"
#include "KernelPresets.h"
#include "PsfPreview.h"
#include "RequestModel.h"
#include "SquintDial.h"
#include "patch/PatchGeometry.h"
#include "sar/RequestFields.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <limits>

namespace sarsnap::app {

BlurPage::BlurPage(RequestModel* model, Commit offer, QWidget* parent)
    : WorkbenchPage(model, std::move(offer), {core::EffectSection::Blur}, parent)
{
    auto* v = new QVBoxLayout(this);
    auto* f = new QFormLayout;
    f->addRow(tr("Large kernel below squint"), fields().number("params.blur.narrowBelowDeg"));
    f->addRow(tr("No blur above squint"), fields().number("params.blur.noneAboveDeg"));
    v->addLayout(f);
    auto* dialRow = new QHBoxLayout;
    dial_ = new ui::SquintDial;
    psf_ = new ui::PsfPreview;
    dialRow->addWidget(dial_, 2);
    dialRow->addWidget(psf_, 3);
    v->addLayout(dialRow);
    now_ = new QLabel;
    now_->setWordWrap(true);
    v->addWidget(now_);
    const core::RequestField& lr = core::requestField("params.blur.largeRows");
    const core::RequestField& lc = core::requestField("params.blur.largeCols");
    v->addWidget(note(tr("<b>Large kernel</b> (squint below the first threshold; report 4 × 8)")));
    large_ = new ui::KernelEditor;
    large_->setObjectName("params.blur.largeKernel");
    large_->setSizeLimits(static_cast<int>(lr.max), static_cast<int>(lc.max));
    large_->setPresets(KernelPresets::blur());
    v->addWidget(large_);
    v->addSpacing(6);
    v->addWidget(note(tr("<b>Small kernel</b> (squint between the thresholds; report 1 × 4)")));
    const core::RequestField& sr = core::requestField("params.blur.smallRows");
    const core::RequestField& sc = core::requestField("params.blur.smallCols");
    small_ = new ui::KernelEditor;
    small_->setObjectName("params.blur.smallKernel");
    small_->setSizeLimits(static_cast<int>(sr.max), static_cast<int>(sc.max));
    small_->setPresets(KernelPresets::blur());
    v->addWidget(small_);
    v->addStretch(1);
    connect(large_, &ui::KernelEditor::kernelEdited, this, [this](int r, int c, const std::vector<double>& k) {
        core::SnapshotRequest q = request();
        q.params.blur.largeRows = r;
        q.params.blur.largeCols = c;
        q.params.blur.largeKernel = k;
        commit(q);
    });
    connect(small_, &ui::KernelEditor::kernelEdited, this, [this](int r, int c, const std::vector<double>& k) {
        core::SnapshotRequest q = request();
        q.params.blur.smallRows = r;
        q.params.blur.smallCols = c;
        q.params.blur.smallKernel = k;
        commit(q);
    });
}

void BlurPage::sync()
{
    WorkbenchPage::sync();
    const core::SnapshotRequest& r = request();
    const core::BlurParams& b = r.params.blur;
    large_->setKernel(b.largeRows, b.largeCols, b.largeKernel);
    small_->setKernel(b.smallRows, b.smallCols, b.smallKernel);
    dial_->setThresholds(b.narrowBelowDeg, b.noneAboveDeg);
    double squint = std::numeric_limits<double>::quiet_NaN();
    if (model()->hasScene()) squint = core::foldSquintDeg(model()->bearingDeg(), r.patch.ownship.headingDeg);
    dial_->setSquint(squint);
    psf_->setKernel(0, b.largeRows, b.largeCols, b.largeKernel, tr("large"));
    psf_->setKernel(1, b.smallRows, b.smallCols, b.smallKernel, tr("small"));
    const int regime = dial_->regime();
    psf_->setActive(regime == 0 ? 0 : regime == 1 ? 1 : -1);
    now_->setText(regime == -2   ? QString()
                  : regime == -1 ? tr("At the current geometry (squint %1°) no blur applies.").arg(dial_->foldedSquintDeg(), 0, 'f', 1)
                                 : tr("At the current geometry (squint %1°) the %2 kernel applies.")
                                       .arg(dial_->foldedSquintDeg(), 0, 'f', 1)
                                       .arg(regime == 0 ? tr("large") : tr("small")));
}

} // namespace sarsnap::app
