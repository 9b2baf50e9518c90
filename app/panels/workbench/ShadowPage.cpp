#include "ShadowPage.h"

#include "KernelEditor.h"
#include "KernelPresets.h"
#include "RequestModel.h"
#include "sar/RequestFields.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace sarsnap::app {

ShadowPage::ShadowPage(RequestModel* model, Commit offer, QWidget* parent)
    : WorkbenchPage(model, std::move(offer), {core::EffectSection::Shadow, core::EffectSection::PlanView}, parent)
{
    auto* v = new QVBoxLayout(this);
    auto* f = new QFormLayout;
    fidelity_ = narrow(new QComboBox);
    fidelity_->setObjectName("fidelity");
    for (auto fi : {core::Fidelity::Report1989, core::Fidelity::Fast, core::Fidelity::Default, core::Fidelity::Reference})
        fidelity_->addItem(QString::fromStdString(core::fidelityName(fi)), static_cast<int>(fi));
    fidelity_->setToolTip(tr("A preset of the accuracy knobs below, as a starting point"));
    connect(fidelity_, &QComboBox::activated, this, [this](int i) {
        core::SnapshotRequest c = request();
        c.fidelity = static_cast<core::Fidelity>(fidelity_->itemData(i).toInt());
        core::applyFidelity(c.fidelity, c.params);
        commit(c);
    });
    f->addRow(tr("Start from preset"), fidelity_);
    f->addRow(tr("Intervening rays"), fields().integer("params.shadow.rays"));
    f->addRow(tr("Intrapatch grid"), fields().integer("params.shadow.intrapatchGrid"));
    sweep_ = narrow(fields().choice("params.shadow.sweep", {tr("parallel (the report's columns)"), tr("radial (rays from the radar)"),
                                                            tr("radial in row order (fast, the default)")}));
    f->addRow(tr("Sweep"), sweep_);
    f->addRow(fields().check("params.shadow.reportDistance", tr("The report's range-only distance in the sweep's tangent")));
    f->addRow(fields().check("params.shadow.curvature", tr("Earth curvature with refraction")));
    f->addRow(tr("k-factor"), fields().number("params.shadow.kFactor"));
    f->addRow(tr("Ray samples per DEM post"), fields().number("params.shadow.raySamplesPerPost"));
    f->addRow(tr("Plan-view supersampling"), fields().integer("params.planView.supersample"));
    f->addRow(fields().check("params.planView.texture", tr("Material texture (SAR only)")));
    f->addRow(fields().check("params.planView.smoothNormals", tr("Terrain normals continuous across DEM post lines")));
    v->addLayout(f);
    v->addWidget(note(tr("<b>Shadow smoothing kernel</b> (low-pass on the shadow mask before it is merged)")));
    smooth_ = new ui::KernelEditor;
    smooth_->setObjectName("params.shadow.smoothKernel");
    smooth_->setSizeLimits(static_cast<int>(core::requestField("params.shadow.smoothRows").max),
                           static_cast<int>(core::requestField("params.shadow.smoothCols").max));
    smooth_->setPresets(KernelPresets::shadowSmoothing());
    v->addWidget(smooth_);
    v->addStretch(1);
    connect(smooth_, &ui::KernelEditor::kernelEdited, this, [this](int r, int c, const std::vector<double>& k) {
        core::SnapshotRequest q = request();
        q.params.shadow.smoothRows = r;
        q.params.shadow.smoothCols = c;
        q.params.shadow.smoothKernel = k;
        commit(q);
    });
}

void ShadowPage::sync()
{
    WorkbenchPage::sync();
    const core::SnapshotRequest& r = request();
    smooth_->setKernel(r.params.shadow.smoothRows, r.params.shadow.smoothCols, r.params.shadow.smoothKernel);
    QSignalBlocker b(fidelity_);
    fidelity_->setCurrentIndex(fidelity_->findData(static_cast<int>(r.fidelity)));
}

} // namespace sarsnap::app
