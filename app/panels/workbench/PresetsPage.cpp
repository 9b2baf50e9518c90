#include "PresetsPage.h"

#include "PresetBar.h"
#include "RequestModel.h"
#include "panels/SweepDialog.h"

#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace sarsnap::app {

PresetsPage::PresetsPage(RequestModel* model, Commit offer, QWidget* parent) : WorkbenchPage(model, offer, {}, parent)
{
    auto* v = new QVBoxLayout(this);
    v->addWidget(note(tr("A preset is a named set of the request's effect sections (plan view, shadows, incidence, brightening, "
                         "far shore, blur, noise) as a JSON file. The built-in presets are read-only.")));
    bar_ = new PresetBar(model, std::move(offer));
    v->addWidget(bar_);
    v->addWidget(note(tr("The preset's name and the hash of the effective parameters (noise resolved for the mode) are stored with "
                         "each snapshot (its JSON summary) and shown in the history's variant list; equal hashes mean equal "
                         "simulation parameters. A session saved with File > Save session reproduces the image byte for byte "
                         "with sarsnap-cli snapshot --params FILE.")));
    auto* sweep = new QPushButton(tr("Parameter sweep…"));
    sweep->setObjectName("sweepButton");
    connect(sweep, &QPushButton::clicked, this, [this] {
        auto* d = new SweepDialog(this->model(), this);
        d->setAttribute(Qt::WA_DeleteOnClose);
        d->show();
    });
    v->addWidget(sweep, 0, Qt::AlignLeft);
    v->addStretch(1);
}

void PresetsPage::sync()
{
    WorkbenchPage::sync();
    bar_->sync();
}

} // namespace sarsnap::app
