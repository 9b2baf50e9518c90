#pragma once
// The kernels offered by the workbench's kernel editors: the report's blur and shadow-smoothing
// kernels and a few alternatives to compare them with.
#include "KernelEditor.h"

#include <QCoreApplication>

#include <vector>

namespace sarsnap::app {

struct KernelPresets {
    Q_DECLARE_TR_FUNCTIONS(KernelPresets)
public:
    /// For the squint-dependent blur's large and small kernels.
    static std::vector<ui::KernelEditor::Preset> blur();
    /// For the low-pass on the shadow mask.
    static std::vector<ui::KernelEditor::Preset> shadowSmoothing();
};

} // namespace sarsnap::app
