#pragma once
// The instructor's PIN: what it takes to leave the trainee view. Stored in the settings as a
// random salt and an iterated SHA-256 of salt + PIN (never the PIN itself), so reading the
// settings file does not give it away. No PIN set means the trainee view cannot be entered
// (there would be no way out that a trainee could not also take).
#include <QString>

class QWidget;

namespace sarsnap::app {

/// At least this many characters: a PIN of one or two digits is guessed in a minute.
inline constexpr int kMinPinLength = 4;

bool instructorPinIsSet();
/// Stores a new salt and the hash of `pin`; refuses (returns false) a PIN shorter than
/// kMinPinLength.
bool setInstructorPin(const QString& pin);
/// Whether `pin` is the instructor's; always false when no PIN is set or `pin` is empty.
bool checkInstructorPin(const QString& pin);
/// Forgets the PIN (tests; a workstation reset).
void clearInstructorPin();

/// The "Set instructor PIN" dialog: the current PIN first when one is set, then the new one
/// twice. Returns whether a new PIN was stored.
bool askToSetInstructorPin(QWidget* parent);
/// Asks for the instructor's PIN; true only for the right one. The question says nothing of
/// what lies behind it. After `tries` wrong (or empty) answers in a row it takes no PIN for a
/// while (setWrongPinHoldOff), so the PIN cannot be found by trying one after another.
bool askForInstructorPin(QWidget* parent);
/// Wrong answers in a row before the hold, and how long it lasts (default 5, 60 s).
void setWrongPinHoldOff(int tries, int holdMs);

} // namespace sarsnap::app
