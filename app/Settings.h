#pragma once
// Every QSettings key of the workstation and its default, in one place.
#include <QString>

namespace sarsnap::app::settings {

inline const QString kGeometry = QStringLiteral("window/geometry");
inline const QString kState = QStringLiteral("window/state");
inline const QString kSplitter = QStringLiteral("window/splitter");      ///< map | views splitter
inline const QString kBasemapDim = QStringLiteral("map/basemapDim");     ///< 0..90 (percent)
inline const QString kRecentScenes = QStringLiteral("scene/recentRefs"); ///< list of SceneRef JSON
inline const QString kLastGoodScene = QStringLiteral("scene/lastGood");  ///< SceneRef JSON of the last scene that opened
inline const QString kLastRequest = QStringLiteral("request/last");      ///< the whole request JSON, scene included
/// The sensors the trainee view shows: a list of "sar", "visual", "ir" (default: SAR only).
inline const QString kTraineeSensors = QStringLiteral("trainee/sensors");
/// The instructor's PIN (InstructorPin.h): a random salt and the iterated SHA-256 of salt + PIN,
/// both hex; absent until the instructor sets one (the trainee view cannot be entered before).
inline const QString kInstructorPinSalt = QStringLiteral("instructor/pinSalt");
inline const QString kInstructorPinHash = QStringLiteral("instructor/pinHash");
inline const QString kLanguage = QStringLiteral("ui/language"); ///< "" (system) or "de", "en"
/// The last folder of each kind of file dialog: kDialogFolder + "scene", "dem", "features",
/// "session", "export".
inline const QString kDialogFolder = QStringLiteral("dialogs/folder/");
inline constexpr int kMaxRecent = 8;
/// Bytes of snapshot layers the history keeps (about 18 snapshots at 1024 x 1024); older
/// variants keep their request and are re-made when recalled.
inline constexpr double kHistoryBudgetBytes = 1024.0 * 1024.0 * 1024.0;

} // namespace sarsnap::app::settings
