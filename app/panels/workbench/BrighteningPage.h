#pragma once
// The vertical-surface brightening page: beyond a leading edge of the feature heights (a wall
// facing the radar) the pixels are multiplied by 2^shift; the preview marks the pixels it
// touched.
#include "WorkbenchPage.h"

class QCheckBox;

namespace sarsnap::app {

class BrighteningPage : public WorkbenchPage {
    Q_OBJECT
public:
    BrighteningPage(RequestModel* model, Commit offer, QWidget* parent = nullptr);
    void sync() override;

    QCheckBox* overlay() const { return overlay_; }

private:
    QCheckBox* overlay_ = nullptr;
    QLabel* factor_ = nullptr;
};

} // namespace sarsnap::app
