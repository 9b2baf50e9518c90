#pragma once
// What the workstation opens at start, in order: a scene named on the command line; else a
// session a crash left (restored, see SessionAutosave); else the last session's request from the
// settings; else the embedded default scene. `--default-scene` skips the two sessions. One
// function so the crash-restore test starts exactly as main() does.
//
// The command line is read before any QApplication exists (addStartOptions, startOptions), so
// --help, --version and a mistyped option print and exit without needing a display.
#include <QString>
#include <QStringList>

#include <optional>

class QCommandLineParser;

namespace sarsnap::app {

class MainWindow;

/// What the workstation's command line asks for.
struct StartOptions {
    QString language;              ///< --lang de|en; empty: the system's
    bool defaultSceneOnly = false; ///< --default-scene
    int traineeScreen = 0;         ///< --trainee-screen N: the trainee's display on screen N (from 1); 0: none
    QStringList scenes;            ///< positional: a scene manifest to open
};

/// The options, help and version of the workstation's command line.
void addStartOptions(QCommandLineParser& parser);
/// The arguments without Qt's own (-platform xcb, -style Fusion, -reverse, ...), which
/// QApplication takes when it starts: what addStartOptions' parser reads before that.
QStringList withoutQtOptions(const QStringList& arguments);
/// The options of a parsed command line; nothing, with `error` set, for a value that is wrong.
std::optional<StartOptions> startOptions(const QCommandLineParser& parser, QString* error);

/// Opens what the start should open in `window`; returns a message for the user when the
/// autosaved session could not be read (empty otherwise).
QString startSession(MainWindow& window, const QStringList& positionalScenes, bool defaultSceneOnly);

} // namespace sarsnap::app
