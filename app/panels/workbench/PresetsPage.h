#pragma once
// The workbench's first page: the preset bar, what a preset and the parameters hash are, and the
// parameter sweep.
#include "WorkbenchPage.h"

namespace sarsnap::app {

class PresetBar;

class PresetsPage : public WorkbenchPage {
    Q_OBJECT
public:
    PresetsPage(RequestModel* model, Commit offer, QWidget* parent = nullptr);
    void sync() override;

    PresetBar* bar() const { return bar_; }

private:
    PresetBar* bar_ = nullptr;
};

} // namespace sarsnap::app
