#pragma once
// The instructor's request panel: the map (ownship, patch, rings; click places the patch, the
// aircraft drags) over the request controls (range, bearing, scale, grid, altitude, heading,
// fidelity, patch centre), a fixed message line for refusals and errors (it never resizes the
// map), the cost estimate, and Request/Cancel with the running stage. Every edit goes to the
// RequestModel; the controls show what the model holds (a refused value springs back). The
// editors' ranges come from sim_core's request field table.
#include "sar/SnapshotRequest.h"

#include <QWidget>

class QComboBox;
class QHBoxLayout;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;

namespace sarsnap::ui {
class MapView;
}

namespace sarsnap::app {

class RequestModel;

class RequestPanel : public QWidget {
    Q_OBJECT
public:
    RequestPanel(RequestModel* model, QWidget* parent = nullptr);

    enum class MessageKind { Info, Refusal, Error };
    /// Shows a message in the panel's fixed message line (empty text clears it).
    void showMessage(const QString& text, MessageKind kind);
    /// Clears the message line; a standing error (a condition that still holds, such as an
    /// unreadable mode table) comes back instead.
    void clearMessage();
    /// An error that stays until it is replaced (empty: none); shown now and after every clear.
    void setStandingMessage(const QString& text);
    MessageKind messageKind() const { return kind_; }

    /// Running state: progress (percent) and stage name, or idle.
    void setRunning(bool running);
    void setProgress(int percent, const QString& stage);
    void setCancelling();

    ui::MapView* mapView() const { return map_; }
    QDoubleSpinBox* rangeSpin() const { return rangeSpin_; }
    QDoubleSpinBox* bearingSpin() const { return bearingSpin_; }
    QDoubleSpinBox* altitudeSpin() const { return altSpin_; }
    QDoubleSpinBox* headingSpin() const { return headingSpin_; }
    QDoubleSpinBox* latitudeSpin() const { return latSpin_; }
    QDoubleSpinBox* longitudeSpin() const { return lonSpin_; }
    QComboBox* scaleCombo() const { return scaleCombo_; }
    QComboBox* gridCombo() const { return gridCombo_; }
    QComboBox* fidelityCombo() const { return fidelityCombo_; }
    QSlider* basemapDimSlider() const { return dim_; }
    QLabel* messageLabel() const { return message_; }
    QLabel* coordinatesLabel() const { return coords_; }
    QLabel* estimateLabel() const { return estimate_; }
    QLabel* cursorLabel() const { return cursor_; }
    QPushButton* requestButton() const { return requestButton_; }
    QPushButton* cancelButton() const { return cancelButton_; }
    QProgressBar* progressBar() const { return progress_; }
    /// Adds a widget after the Request/Cancel buttons' row, under it (the coverage prediction).
    void addBesideRequest(QWidget* w);

signals:
    void requestClicked();
    void cancelClicked();

private:
    void sync(); ///< model -> controls, without feedback
    /// The estimate line from the request and this workstation's calibration (SnapshotController).
    void refreshEstimate();
    RequestModel* model_;
    ui::MapView* map_ = nullptr;
    QDoubleSpinBox *latSpin_ = nullptr, *lonSpin_ = nullptr, *rangeSpin_ = nullptr, *bearingSpin_ = nullptr;
    QDoubleSpinBox *altSpin_ = nullptr, *headingSpin_ = nullptr;
    QComboBox *scaleCombo_ = nullptr, *gridCombo_ = nullptr, *fidelityCombo_ = nullptr;
    QSlider* dim_ = nullptr;
    QLabel *message_ = nullptr, *coords_ = nullptr, *estimate_ = nullptr, *cursor_ = nullptr;
    QPushButton *requestButton_ = nullptr, *cancelButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QHBoxLayout* beside_ = nullptr;
    bool framed_ = false;
    MessageKind kind_ = MessageKind::Info;
    QString standing_;
};

} // namespace sarsnap::app
