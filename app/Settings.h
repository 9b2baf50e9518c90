#pragma once
// Every QSettings key of the workstation and its default, in one place.
#include <QString>

namespace sarsnap::app::settings {

inline const QString kGeometry = QStringLiteral("window/geometry");
inline const QString kState = QStringLiteral("window/state");
inline const QString kRecentScenes = QStringLiteral("scene/recent");     ///< list of manifest/DEM paths
inline const QString kLastRequest = QStringLiteral("request/last");      ///< the whole request JSON, scene included
inline const QString kLanguage = QStringLiteral("ui/language");          ///< "" (system) or "de", "en"
inline constexpr int kMaxRecent = 8;

} // namespace sarsnap::app::settings
