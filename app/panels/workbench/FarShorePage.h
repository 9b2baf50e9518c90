#pragma once
// The far-shore page: the enhancement of land behind water-to-land transitions (its switch,
// factor 2^shift, reach in pixels, the water test) and the preview's overlay of the pixels it
// touched.
#include "WorkbenchPage.h"

class QCheckBox;
class QComboBox;

namespace sarsnap::app {

class FarShorePage : public WorkbenchPage {
    Q_OBJECT
public:
    FarShorePage(RequestModel* model, Commit offer, QWidget* parent = nullptr);
    void sync() override;

    QCheckBox* overlay() const { return overlay_; }
    QComboBox* waterSourceCombo() const { return waterSource_; }

private:
    QCheckBox* overlay_ = nullptr;
    QComboBox* waterSource_ = nullptr;
    QLabel* factor_ = nullptr;
};

} // namespace sarsnap::app
