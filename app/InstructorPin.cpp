#include "InstructorPin.h"

#include "Settings.h"

#include <algorithm>

#include <QCryptographicHash>
#include <QDeadlineTimer>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRandomGenerator>
#include <QSettings>
#include <QTimer>
#include <QVBoxLayout>

namespace sarsnap::app {

namespace {

// Iterated so that trying every 4-to-6-digit PIN against a copied settings file takes a while
// (about 20 ms per try here), while one check at the station stays unnoticeable.
constexpr int kRounds = 20000;

// The hold after wrong answers: per run of the program (a restart is the instructor's).
int gHoldTries = 5, gHoldMs = 60000, gWrongInARow = 0;
QDeadlineTimer gHold{0};

QByteArray pinHash(const QByteArray& salt, const QString& pin)
{
    QByteArray h = salt + pin.toUtf8();
    for (int i = 0; i < kRounds; ++i) h = QCryptographicHash::hash(salt + h, QCryptographicHash::Sha256);
    return h;
}

/// Equal bytes, in a time that does not depend on where they first differ.
bool sameBytes(const QByteArray& a, const QByteArray& b)
{
    if (a.size() != b.size()) return false;
    unsigned char d = 0;
    for (qsizetype i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ b[i]);
    return d == 0;
}

QLineEdit* pinEdit(QWidget* parent, const char* name)
{
    auto* e = new QLineEdit(parent);
    e->setObjectName(name);
    e->setEchoMode(QLineEdit::Password);
    e->setInputMethodHints(Qt::ImhHiddenText | Qt::ImhNoPredictiveText | Qt::ImhSensitiveData);
    return e;
}

} // namespace

bool instructorPinIsSet()
{
    const QSettings s;
    return !s.value(settings::kInstructorPinSalt).toByteArray().isEmpty() && !s.value(settings::kInstructorPinHash).toByteArray().isEmpty();
}

bool setInstructorPin(const QString& pin)
{
    if (pin.size() < kMinPinLength) return false;
    QByteArray salt(16, '\0');
    QRandomGenerator::system()->fillRange(reinterpret_cast<quint32*>(salt.data()), salt.size() / 4);
    QSettings s;
    s.setValue(settings::kInstructorPinSalt, salt.toHex());
    s.setValue(settings::kInstructorPinHash, pinHash(salt, pin).toHex());
    s.sync();
    return true;
}

bool checkInstructorPin(const QString& pin)
{
    if (pin.isEmpty() || !instructorPinIsSet()) return false;
    const QSettings s;
    const QByteArray salt = QByteArray::fromHex(s.value(settings::kInstructorPinSalt).toByteArray());
    const QByteArray want = QByteArray::fromHex(s.value(settings::kInstructorPinHash).toByteArray());
    return sameBytes(pinHash(salt, pin), want);
}

void clearInstructorPin()
{
    QSettings s;
    s.remove(settings::kInstructorPinSalt);
    s.remove(settings::kInstructorPinHash);
}

bool askToSetInstructorPin(QWidget* parent)
{
    QDialog d(parent);
    d.setObjectName("setInstructorPinDialog");
    d.setWindowTitle(QDialog::tr("Set instructor PIN"));
    auto* form = new QFormLayout;
    QLineEdit* current = nullptr;
    if (instructorPinIsSet()) {
        current = pinEdit(&d, "currentPin");
        form->addRow(QDialog::tr("Current PIN"), current);
    }
    QLineEdit* pin = pinEdit(&d, "newPin");
    QLineEdit* again = pinEdit(&d, "repeatPin");
    form->addRow(QDialog::tr("New PIN"), pin);
    form->addRow(QDialog::tr("Repeat"), again);
    auto* note = new QLabel(QDialog::tr("At least %1 characters. Leaving the trainee view asks for it.").arg(kMinPinLength), &d);
    note->setWordWrap(true);
    auto* error = new QLabel(&d);
    error->setObjectName("pinError");
    error->setStyleSheet("color: #b03030;");
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &d);
    auto* col = new QVBoxLayout(&d);
    col->addLayout(form);
    col->addWidget(note);
    col->addWidget(error);
    col->addWidget(buttons);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &d, &QDialog::reject);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &d, [&] {
        if (current && !checkInstructorPin(current->text())) error->setText(QDialog::tr("The current PIN is not right."));
        else if (pin->text().size() < kMinPinLength)
            error->setText(QDialog::tr("The PIN needs at least %1 characters.").arg(kMinPinLength));
        else if (pin->text() != again->text()) error->setText(QDialog::tr("The two entries differ."));
        else if (setInstructorPin(pin->text())) d.accept();
    });
    return d.exec() == QDialog::Accepted;
}

void setWrongPinHoldOff(int tries, int holdMs)
{
    gHoldTries = std::max(1, tries);
    gHoldMs = std::max(0, holdMs);
    gWrongInARow = 0;
    gHold = QDeadlineTimer(0);
}

bool askForInstructorPin(QWidget* parent)
{
    QDialog d(parent);
    d.setObjectName("instructorPinDialog");
    d.setWindowTitle(QDialog::tr("Instructor"));
    auto* col = new QVBoxLayout(&d);
    auto* form = new QFormLayout;
    QLineEdit* pin = pinEdit(&d, "pin");
    form->addRow(QDialog::tr("Instructor PIN"), pin);
    col->addLayout(form);
    auto* wait = new QLabel(&d);
    wait->setObjectName("pinWait");
    col->addWidget(wait);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &d);
    col->addWidget(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &d, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &d, &QDialog::reject);
    // While held, the question stands but takes no PIN; it opens again when the hold is over.
    QTimer tick;
    auto showHold = [&] {
        const bool held = !gHold.hasExpired();
        pin->setEnabled(!held);
        buttons->button(QDialogButtonBox::Ok)->setEnabled(!held);
        wait->setVisible(held);
        if (held) wait->setText(QDialog::tr("Too many wrong PINs: wait %1 s").arg((gHold.remainingTime() + 999) / 1000));
        else {
            tick.stop();
            pin->setFocus();
        }
    };
    QObject::connect(&tick, &QTimer::timeout, &d, showHold);
    tick.start(250);
    showHold();
    pin->setFocus();
    if (d.exec() != QDialog::Accepted || !gHold.hasExpired()) return false;
    if (checkInstructorPin(pin->text())) {
        gWrongInARow = 0;
        return true;
    }
    if (++gWrongInARow >= gHoldTries) {
        gWrongInARow = 0;
        gHold = QDeadlineTimer(gHoldMs);
    }
    return false;
}

} // namespace sarsnap::app
