#include "FarShorePage.h"

#include "RequestModel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>

#include <algorithm>

namespace sarsnap::app {

FarShorePage::FarShorePage(RequestModel* model, Commit offer, QWidget* parent)
    : WorkbenchPage(model, std::move(offer), {core::EffectSection::FarShore}, parent)
{
    auto* f = new QFormLayout(this);
    f->addRow(fields().check("params.farShore.enabled", tr("Enhance land behind water-to-land transitions")));
    auto* shift = fields().integer("params.farShore.shift");
    factor_ = new QLabel;
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("2^")));
    row->addWidget(shift);
    row->addWidget(factor_, 1);
    f->addRow(tr("Factor"), row);
    f->addRow(tr("Pixels behind the transition"), fields().integer("params.farShore.pixels"));
    waterSource_ = narrow(
        fields().choice("params.farShore.waterSource", {tr("water flag or reflectivity test"), tr("water flag only (features, sea rule)"),
                                                        tr("pre-shadow reflectivity only (the report's test)")}));
    f->addRow(tr("Water source"), waterSource_);
    f->addRow(tr("Water threshold (pre-shadow reflectivity)"), fields().integer("params.farShore.waterThreshold"));
    overlay_ = new QCheckBox(tr("Mark the pixels it touched (cyan)"));
    overlay_->setObjectName("shoreOverlay");
    overlay_->setChecked(true);
    connect(overlay_, &QCheckBox::toggled, this, &WorkbenchPage::previewChanged);
    f->addRow(overlay_);
    f->addRow(note(tr("Water is, by the source chosen, where the plan view's water flag is set (water features, the sea rule) "
                      "and/or where the pre-shadow reflectivity is at most the threshold (the report's 0..3: dark land such as "
                      "asphalt counts too); the land pixels behind a transition, away from the radar, are multiplied by the factor "
                      "and limited to 255.")));
}

void FarShorePage::sync()
{
    WorkbenchPage::sync();
    factor_->setText(tr("= × %1").arg(1 << std::clamp(request().params.farShore.shift, 0, 30)));
}

} // namespace sarsnap::app
