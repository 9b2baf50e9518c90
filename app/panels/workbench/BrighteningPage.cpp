#include "BrighteningPage.h"

#include "RequestModel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>

#include <algorithm>

namespace sarsnap::app {

BrighteningPage::BrighteningPage(RequestModel* model, Commit offer, QWidget* parent)
    : WorkbenchPage(model, std::move(offer), {core::EffectSection::Brightening}, parent)
{
    auto* f = new QFormLayout(this);
    f->addRow(fields().check("params.brightening.enabled", tr("Brighten beyond the leading edges of features")));
    f->addRow(tr("Height step"), fields().number("params.brightening.stepM"));
    f->addRow(tr("Pixels"), fields().integer("params.brightening.pixels"));
    auto* shift = fields().integer("params.brightening.shift");
    factor_ = new QLabel;
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("2^")));
    row->addWidget(shift);
    row->addWidget(factor_, 1);
    f->addRow(tr("Factor"), row);
    overlay_ = new QCheckBox(tr("Mark the pixels it touched (magenta)"));
    overlay_->setObjectName("brightOverlay");
    overlay_->setChecked(true);
    connect(overlay_, &QCheckBox::toggled, this, &WorkbenchPage::previewChanged);
    f->addRow(overlay_);
    f->addRow(note(tr("A rise of the feature height of at least the step, seen from the radar, is a leading edge (a wall facing the "
                      "radar); the pixels beyond it are multiplied by the factor and limited to 255.")));
}

void BrighteningPage::sync()
{
    WorkbenchPage::sync();
    factor_->setText(tr("= × %1").arg(1 << std::clamp(request().params.brightening.shift, 0, 30)));
}

} // namespace sarsnap::app
