#include "panels/SweepDialog.h"

#include "BackgroundJobs.h"
#include "base/Error.h"
#include "FileDialogs.h"
#include "RequestModel.h"

#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QTimer>
#include <QVBoxLayout>

#include <opencv2/imgproc.hpp>

namespace sarsnap::app {

SweepDialog::SweepDialog(RequestModel* model, QWidget* parent) : QDialog(parent), model_(model)
{
    setWindowTitle(tr("Parameter sweep"));
    resize(760, 640);
    auto* v = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Every combination of the values below on the current request and seed (as sarsnap-cli sweep): "
                                "each image, a labelled contact sheet and a CSV of statistics and differences from the base run. "
                                "One FIELD=V1,V2,... per line, e.g. farShore.pixels=1,3,5 or noise.sigma=5,10,20."));
    intro->setWordWrap(true);
    v->addWidget(intro);
    auto* f = new QFormLayout;
    axes_ = new QPlainTextEdit;
    axes_->setObjectName("sweepAxes");
    axes_->setPlainText("farShore.pixels=1,3,6\nnoise.sigma=5,15");
    axes_->setMaximumHeight(90);
    f->addRow(tr("Vary"), axes_);
    auto* folderRow = new QHBoxLayout;
    folder_ = new QLineEdit(QDir::home().filePath("sarsnap-sweep"));
    folder_->setObjectName("sweepFolder");
    auto* browse = new QPushButton(tr("Browse…"));
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, tr("Sweep output folder"), folder_->text());
        if (!d.isEmpty()) folder_->setText(d);
    });
    folderRow->addWidget(folder_, 1);
    folderRow->addWidget(browse);
    f->addRow(tr("Output folder"), folderRow);
    v->addLayout(f);
    auto* runRow = new QHBoxLayout;
    run_ = new QPushButton(tr("Run"));
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->setEnabled(false);
    bar_ = new QProgressBar;
    bar_->setRange(0, 100);
    bar_->setValue(0);
    runRow->addWidget(run_);
    runRow->addWidget(cancel_);
    runRow->addWidget(bar_, 1);
    v->addLayout(runRow);
    status_ = new QLabel;
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(status_);
    auto* scroll = new QScrollArea;
    sheet_ = new QLabel;
    sheet_->setAlignment(Qt::AlignCenter);
    scroll->setWidget(sheet_);
    scroll->setWidgetResizable(true);
    v->addWidget(scroll, 1);
    timer_ = new QTimer(this);
    timer_->setInterval(100);
    connect(timer_, &QTimer::timeout, this, [this] {
        if (progress_) bar_->setValue(progress_->percent.load());
    });
    connect(run_, &QPushButton::clicked, this, &SweepDialog::start);
    connect(cancel_, &QPushButton::clicked, this, &SweepDialog::cancel);
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &SweepDialog::onDone);
}

SweepDialog::~SweepDialog()
{
    if (progress_) progress_->cancel.store(true);
    watcher_.waitForFinished();
}

bool SweepDialog::start()
{
    if (running()) return false;
    const auto scene = model_->scene();
    if (!scene) {
        status_->setText(tr("No scene is loaded."));
        return false;
    }
    std::vector<core::SweepAxis> axes;
    const core::SnapshotRequest base = model_->request();
    try {
        for (const QString& line : axes_->toPlainText().split('\n', Qt::SkipEmptyParts))
            if (!line.trimmed().isEmpty()) axes.push_back(core::parseSweepAxis(line.trimmed().toStdString()));
        // Every combination checked before any run (the same refusal as the CLI's).
        core::sweepCombinations(base, axes, model_->modeTable());
    } catch (const std::exception& e) {
        status_->setText(tr("Not started: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    const QString dir = folder_->text().trimmed();
    if (dir.isEmpty() || !QDir().mkpath(dir)) {
        status_->setText(tr("Not started: the output folder %1 cannot be made").arg(dir));
        return false;
    }
    result_.reset();
    sheet_->clear();
    progress_ = std::make_shared<AtomicProgress>();
    bar_->setValue(0);
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    status_->setText(tr("Running…"));
    timer_->start();
    watcher_.setFuture(runInBackground([scene, base, axes, dir = dir.toStdString(), progress = progress_] {
        Outcome o;
        try {
            o.result = std::make_shared<core::SweepResult>(core::runSweep(scene, base, axes, dir, {}, progress.get()));
        } catch (const core::Cancelled&) {
            o.cancelled = true;
        } catch (const std::exception& e) {
            o.error = QString::fromStdString(e.what());
        }
        return o;
    }));
    return true;
}

void SweepDialog::cancel()
{
    if (!progress_ || !running()) return;
    progress_->cancel.store(true);
    status_->setText(tr("Cancelling…"));
}

void SweepDialog::onDone()
{
    timer_->stop();
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    const Outcome o = watcher_.result();
    if (o.cancelled) {
        status_->setText(tr("Cancelled; the images written so far stay in %1.").arg(folder_->text()));
        emit finished(false);
        return;
    }
    if (!o.error.isEmpty()) {
        status_->setText(tr("Failed: %1").arg(o.error));
        emit finished(false);
        return;
    }
    result_ = o.result;
    bar_->setValue(100);
    status_->setText(tr("%1 runs in %2 s; %3 and sweep.csv in %4")
                         .arg(result_->runs.size())
                         .arg(result_->totalMs / 1000.0, 0, 'f', 1)
                         .arg("contact_sheet.png", folder_->text()));
    cv::Mat rgb;
    cv::cvtColor(result_->contactSheet, rgb, cv::COLOR_BGR2RGB);
    const QImage img(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888);
    sheet_->setPixmap(QPixmap::fromImage(img.copy()));
    emit finished(true);
}

} // namespace sarsnap::app
