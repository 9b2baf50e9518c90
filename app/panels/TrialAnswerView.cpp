#include "panels/TrialAnswerView.h"

#include "ExerciseController.h"
#include "TargetImageView.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

namespace sarsnap::app {

TrialAnswerView::TrialAnswerView(ExerciseController* controller, QWidget* parent) : QWidget(parent), controller_(controller)
{
    auto* ts = new QVBoxLayout(this);
    ts->setContentsMargins(0, 0, 0, 0);
    prompt_ = new QLabel(tr("No trial running."), this);
    prompt_->setObjectName("trialPrompt");
    QFont big = prompt_->font();
    big.setPointSizeF(big.pointSizeF() * 1.5);
    big.setBold(true);
    prompt_->setFont(big);
    prompt_->setWordWrap(true);
    view_ = new ui::TargetImageView(this);
    view_->setObjectName("trialImage");
    auto* controls = new QHBoxLayout;
    gain_ = new QSlider(Qt::Horizontal, this);
    gain_->setObjectName("trialGain");
    gain_->setRange(25, 400);
    gain_->setValue(100);
    gain_->setToolTip(tr("Receiver gain (right = brighter)"));
    auto* zoomOut = new QPushButton(tr("Zoom -"), this);
    auto* zoomIn = new QPushButton(tr("Zoom +"), this);
    confirm_ = new QPushButton(tr("Confirm answer"), this);
    confirm_->setObjectName("trialConfirm");
    confirm_->setEnabled(false);
    controls->addWidget(new QLabel(tr("Gain"), this));
    controls->addWidget(gain_, 1);
    controls->addWidget(zoomOut);
    controls->addWidget(zoomIn);
    controls->addWidget(confirm_);
    ts->addWidget(prompt_);
    ts->addWidget(view_, 1);
    ts->addLayout(controls);

    connect(controller_, &ExerciseController::trialReady, this, [this] {
        view_->setImage(controller_->snapshot()->image);
        view_->setGain(gain_->value() / 100.0, 0);
        controller_->imageShown();
        showPrompt();
    });
    connect(controller_, &ExerciseController::trialFailed, this, [this](const QString& m) { prompt_->setText(m); });
    connect(controller_, &ExerciseController::answered, this, [this] {
        // Either copy may have confirmed: both move on to the next target.
        view_->clearAnswer();
        confirm_->setEnabled(false);
        // The controller moves on to the next target after this signal: prompt once it has.
        QMetaObject::invokeMethod(
            this,
            [this] {
                if (controller_->running()) showPrompt();
            },
            Qt::QueuedConnection);
    });
    connect(controller_, &ExerciseController::trialFinished, this, [this] {
        prompt_->setText(forTrainee_ ? tr("Trial complete. Thank you: hand back to the instructor.") : tr("Trial complete."));
        confirm_->setEnabled(false);
    });
    connect(view_, &ui::TargetImageView::answerChanged, this, [this] { confirm_->setEnabled(controller_->running()); });
    connect(gain_, &QSlider::valueChanged, this, [this](int v) { view_->setGain(v / 100.0, 0); });
    connect(zoomIn, &QPushButton::clicked, this, [this] { view_->setZoom(view_->zoom() * 1.5); });
    connect(zoomOut, &QPushButton::clicked, this, [this] { view_->setZoom(view_->zoom() / 1.5); });
    connect(confirm_, &QPushButton::clicked, this, [this] {
        const auto a = view_->answer();
        if (!a) return;
        QString err;
        const auto r = controller_->confirm(a->y(), a->x(), view_->gainSlope(), view_->gainIntercept(), view_->zoom(), &err);
        if (!r) prompt_->setText(err);
    });
}

void TrialAnswerView::preparing()
{
    view_->clear();
    view_->setTruth(std::nullopt);
    confirm_->setEnabled(false);
    prompt_->setText(tr("Preparing the image..."));
}

void TrialAnswerView::showPrompt()
{
    const core::ExerciseTarget* t = controller_->currentTargetInfo();
    if (!t) return;
    const auto& trial = controller_->exercise().trials[controller_->runningTrial()];
    prompt_->setText(tr("Find %1 (target %2 of %3): click it, zoom or adjust the gain if needed, then Confirm.")
                         .arg(QString::fromStdString(t->name))
                         .arg(controller_->currentTarget() + 1)
                         .arg(trial.targets.size()));
}

} // namespace sarsnap::app
