#pragma once
// The GUI's parameter sweep: the same as `sarsnap-cli sweep`, on the request being
// edited. One "FIELD=V1,V2,..." per line (study/Sweep.h parseSweepAxis), an output folder, Run
// and Cancel with a progress bar; sim_core's runSweep runs off the GUI thread through
// runInBackground() with a Qt-free Progress; when it ends the contact sheet is shown and the
// folder holds every image, contact_sheet.png and sweep.csv. Bad axes are refused before any run
// with the sweep's own message.
#include "BackgroundJobs.h"
#include "study/Sweep.h"

#include <QDialog>
#include <QFutureWatcher>

#include <atomic>
#include <memory>

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTimer;

namespace sarsnap::app {

class RequestModel;

class SweepDialog : public QDialog {
    Q_OBJECT
public:
    explicit SweepDialog(RequestModel* model, QWidget* parent = nullptr);
    ~SweepDialog() override;

    /// Starts the sweep of the axes in the text box into the folder; false (and the reason shown)
    /// when the axes or folder are refused before any run.
    bool start();
    void cancel();
    bool running() const { return watcher_.isRunning(); }

    QPlainTextEdit* axesEdit() const { return axes_; }
    QLineEdit* folderEdit() const { return folder_; }
    QProgressBar* progressBar() const { return bar_; }
    QLabel* statusLabel() const { return status_; }
    QLabel* sheetLabel() const { return sheet_; }
    /// The last finished sweep (null before one ends or after a failure / cancel).
    const core::SweepResult* result() const { return result_.get(); }

signals:
    void finished(bool ok);

private:
    struct Outcome {
        std::shared_ptr<core::SweepResult> result;
        QString error;
        bool cancelled = false;
    };
    void onDone();

    RequestModel* model_;
    QPlainTextEdit* axes_ = nullptr;
    QLineEdit* folder_ = nullptr;
    QProgressBar* bar_ = nullptr;
    QLabel *status_ = nullptr, *sheet_ = nullptr;
    QPushButton *run_ = nullptr, *cancel_ = nullptr;
    QTimer* timer_ = nullptr;
    QFutureWatcher<Outcome> watcher_;
    std::shared_ptr<AtomicProgress> progress_;
    std::shared_ptr<core::SweepResult> result_;
};

} // namespace sarsnap::app
