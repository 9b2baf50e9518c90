#pragma once
// Answering the instructor-PIN dialogs from a GUI test: they run modally (exec), so a short
// timer finds the dialog once it is up and fills it in.
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>

#include <functional>

namespace sarsnap::test {

/// Runs `act` on the next visible dialog named `objectName` (it must close it); `seen` counts it.
inline void onNextDialog(const char* objectName, std::function<void(QDialog*)> act, int* seen = nullptr)
{
    auto* timer = new QTimer;
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, [timer, name = QString(objectName), act, seen] {
        for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* d = qobject_cast<QDialog*>(top); d && d->isVisible() && d->objectName() == name) {
                timer->stop();
                timer->deleteLater();
                if (seen) ++*seen;
                act(d);
                return;
            }
    });
    timer->start();
}

/// Types `pin` into the next "instructor PIN" question and presses OK (cancels when OK is off).
inline void answerNextPin(const QString& pin, int* seen = nullptr)
{
    onNextDialog(
        "instructorPinDialog",
        [pin](QDialog* d) {
            d->findChild<QLineEdit*>("pin")->setText(pin);
            d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
            if (d->isVisible()) d->reject(); // it took no PIN (held after wrong ones)
        },
        seen);
}

/// Sets `pin` in the next "Set instructor PIN" dialog (`current` when one is asked for); when
/// the dialog refuses, it is cancelled so the test goes on.
inline void answerNextSetPin(const QString& pin, const QString& repeat, const QString& current = {}, int* seen = nullptr)
{
    onNextDialog(
        "setInstructorPinDialog",
        [pin, repeat, current](QDialog* d) {
            if (auto* c = d->findChild<QLineEdit*>("currentPin")) c->setText(current);
            d->findChild<QLineEdit*>("newPin")->setText(pin);
            d->findChild<QLineEdit*>("repeatPin")->setText(repeat);
            d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
            if (d->isVisible()) d->reject();
        },
        seen);
}

/// Cancels the next dialog named `objectName`.
inline void cancelNextDialog(const char* objectName, int* seen = nullptr)
{
    onNextDialog(
        objectName, [](QDialog* d) { d->reject(); }, seen);
}

} // namespace sarsnap::test
