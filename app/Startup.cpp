#include "Startup.h"

#include "MainWindow.h"
#include "sar/SnapshotRequest.h"
#include "SessionAutosave.h"
#include "Settings.h"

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
