#include "Startup.h"

#include "MainWindow.h"
#include "sar/SnapshotRequest.h"
#include "SessionAutosave.h"
#include "Settings.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QSettings>

#include <nlohmann/json.hpp>

namespace sarsnap::app {

namespace {

/// The last session's scene and request from QSettings, if any and readable.
std::optional<core::SnapshotRequest> lastRequest()
{
    const QString req = QSettings().value(settings::kLastRequest).toString();
    if (req.isEmpty()) return std::nullopt;
    try {
        const auto r = core::requestFromJson(nlohmann::json::parse(req.toStdString()), "settings");
        if (r.scene.manifest.empty() && r.scene.dem.empty()) return std::nullopt;
        return r;
    } catch (const std::exception&) {
        return std::nullopt; // stale settings never stop the workstation from starting
    }
}

} // namespace

void addStartOptions(QCommandLineParser& parser)
{
    parser.setApplicationDescription(QCoreApplication::translate("main", "SAR snapshot simulation workstation"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOption({"lang", QCoreApplication::translate("main", "User interface language (de, en)."), "code"});
    parser.addOption({"default-scene", QCoreApplication::translate("main", "Open the embedded default scene, not the last session.")});
    parser.addOption({"trainee-screen",
                      QCoreApplication::translate("main", "Also show the trainee's display, full screen on screen N (counted from 1, as "
                                                          "View > Trainee display lists them), beside this instructor station."),
                      "N"});
    parser.addPositionalArgument("scene", QCoreApplication::translate("main", "Scene manifest to open"));
}

QStringList withoutQtOptions(const QStringList& arguments)
{
    // QGuiApplication's and QApplication's options (see their documentation), with or without a value.
    static const QStringList withValue{"platform",
                                       "platformpluginpath",
                                       "platformtheme",
                                       "plugin",
                                       "qwindowgeometry",
                                       "qwindowicon",
                                       "qwindowtitle",
                                       "session",
                                       "display",
                                       "geometry",
                                       "title",
                                       "name",
                                       "style",
                                       "stylesheet",
                                       "fn",
                                       "font",
                                       "bg",
                                       "background",
                                       "fg",
                                       "foreground",
                                       "btn",
                                       "button",
                                       "visual",
                                       "ncols",
                                       "cmap",
                                       "im",
                                       "inputstyle"};
    static const QStringList flags{"reverse", "dograb", "nograb", "sync", "widgetcount", "testability", "qmljsdebugger"};
    QStringList out;
    for (int i = 0; i < arguments.size(); ++i) {
        const QString& a = arguments[i];
        if (i == 0 || !a.startsWith('-') || a == "-" || a == "--") {
            out << a;
            continue;
        }
        QString name = a.mid(a.startsWith("--") ? 2 : 1);
        const bool inlineValue = name.contains('=');
        name = name.section('=', 0, 0);
        if (flags.contains(name)) continue;
        if (withValue.contains(name)) {
            if (!inlineValue) ++i; // its value is the next argument
            continue;
        }
        out << a;
    }
    return out;
}

std::optional<StartOptions> startOptions(const QCommandLineParser& parser, QString* error)
{
    StartOptions o;
    o.language = parser.value("lang");
    o.defaultSceneOnly = parser.isSet("default-scene");
    o.scenes = parser.positionalArguments();
    if (parser.isSet("trainee-screen")) {
        bool ok = false;
        o.traineeScreen = parser.value("trainee-screen").toInt(&ok);
        if (!ok || o.traineeScreen < 1) {
            if (error)
                *error = QCoreApplication::translate("main", "--trainee-screen needs a screen number from 1, not '%1'")
                             .arg(parser.value("trainee-screen"));
            return std::nullopt;
        }
    }
    return o;
}

QString startSession(MainWindow& w, const QStringList& positional, bool defaultSceneOnly)
{
    if (!positional.isEmpty()) {
        w.openScene(positional.first());
        return {};
    }
    if (defaultSceneOnly) {
        w.openScene("default");
        return {};
    }
    QString error;
    if (auto crashed = SessionAutosave::readCrashed(w.autosave()->path(), &error)) {
        w.restoreSession(*crashed);
        return {};
    }
    if (auto last = lastRequest()) w.openScene(last->scene, *last);
    else w.openScene("default");
    return error;
}

} // namespace sarsnap::app
