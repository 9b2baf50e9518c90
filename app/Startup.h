#pragma once
// What the workstation opens at start, in order: a scene named on the command line; else a
// session a crash left (restored, see SessionAutosave); else the last session's request from the
// settings; else the embedded default scene. `--default-scene` skips the two sessions. One
// function so the crash-restore test starts exactly as main() does.
#include <QString>
#include <QStringList>

namespace sarsnap::app {

class MainWindow;

/// Opens what the start should open in `window`; returns a message for the user when the
/// autosaved session could not be read (empty otherwise).
QString startSession(MainWindow& window, const QStringList& positionalScenes, bool defaultSceneOnly);

} // namespace sarsnap::app
