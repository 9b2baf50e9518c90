#pragma once
// The incidence page: Ro = Ri (k1 + TLU(k2 I.N)) with k1, k2, collimated illumination and the
// TLU as an editable curve.
#include "WorkbenchPage.h"

namespace sarsnap::ui {
class CurveEditor;
}

namespace sarsnap::app {

class IncidencePage : public WorkbenchPage {
    Q_OBJECT
public:
    IncidencePage(RequestModel* model, Commit offer, QWidget* parent = nullptr);
    void sync() override;

    ui::CurveEditor* tluEditor() const { return tlu_; }

private:
    ui::CurveEditor* tlu_ = nullptr;
};

} // namespace sarsnap::app
