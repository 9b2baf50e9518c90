#include "IncidencePage.h"

#include "CurveEditor.h"
#include "RequestModel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace sarsnap::app {

IncidencePage::IncidencePage(RequestModel* model, Commit offer, QWidget* parent)
    : WorkbenchPage(model, std::move(offer), {core::EffectSection::Incidence}, parent)
{
    auto* v = new QVBoxLayout(this);
    auto* f = new QFormLayout;
    f->addRow(tr("k1 (ambient)"), fields().number("params.incidence.k1"));
    f->addRow(tr("k2 (multiplicative)"), fields().number("params.incidence.k2"));
    f->addRow(fields().check("params.incidence.collimated", tr("Collimated illumination (one direction for the patch, as gdaldem)")));
    v->addLayout(f);
    v->addWidget(note(tr("Ro = Ri (k1 + TLU(k2 I.N)); I.N is the cosine of the angle between the surface normal and the direction "
                         "to the antenna (on flat ground the sine of the grazing angle).")));
    tlu_ = new ui::CurveEditor;
    tlu_->setObjectName("params.incidence.tlu");
    tlu_->setMinimumHeight(420);
    v->addWidget(tlu_, 1);
    connect(tlu_, &ui::CurveEditor::curveEdited, this, [this](const std::vector<double>& t) {
        core::SnapshotRequest q = request();
        q.params.incidence.tlu = t;
        commit(q);
    });
}

void IncidencePage::sync()
{
    WorkbenchPage::sync();
    const core::SnapshotRequest& r = request();
    tlu_->setCurve(r.params.incidence.tlu);
    tlu_->setIllumination(r.params.incidence.k1, r.params.incidence.k2);
}

} // namespace sarsnap::app
