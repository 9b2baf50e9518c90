#pragma once
// Every QSettings key of the workstation and its default, in one place.
#include <QString>

namespace sarsnap::app::settings {

inline const QString kGeometry = QStringLiteral("window/geometry");
inline const QString kState = QStringLiteral("window/state");
inline const QString kLastScene = QStringLiteral("scene/last");          ///< a SceneRef as request JSON "scene"
inline const QString kRecentScenes = QStringLiteral("scene/recent");     ///< list of manifest/DEM paths
inline const QString kLastRequest = QStringLiteral("request/last");      ///< the whole request JSON
inline const QString kLanguage = QStringLiteral("ui/language");          ///< "" (system) or "de", "en"
inline constexpr int kMaxRecent = 8;

} // namespace sarsnap::app::settings
