#pragma once
// File dialogs that remember the last folder per kind of file (scenes, DEMs, feature files,
// sessions, exports), and the scene reference as JSON for settings (so a recent bare DEM
// reopens with its feature files).
#include "scene/SceneRef.h"

#include <QString>
#include <QStringList>

#include <optional>

class QWidget;

namespace sarsnap::app {

enum class FileKind { Scene, Dem, Features, Session, Export };

/// The folder the last dialog of this kind used (the home folder at first).
QString lastFolder(FileKind kind);
/// Remembers the folder of `path` (a file) for the next dialog of this kind.
void rememberFolder(FileKind kind, const QString& path);

QString openFileDialog(QWidget* parent, FileKind kind, const QString& title, const QString& filter);
/// `startFolder` (when given) instead of the kind's last folder.
QStringList openFilesDialog(QWidget* parent, FileKind kind, const QString& title, const QString& filter, const QString& startFolder = {});
QString saveFileDialog(QWidget* parent, FileKind kind, const QString& title, const QString& filter);

/// A quick check of a file chosen as a DEM, before anything else is asked: it must exist, be a
/// readable file, and for the formats known by their extension (GeoTIFF, zip, VRT, DTED, SRTM
/// .hgt) start like one. Empty when it may be a DEM (GDAL has the last word when it opens).
QString demFileProblem(const QString& path);

/// `path` with ".json" appended unless it already ends so (any case).
QString withJsonSuffix(const QString& path);

QString sceneRefToJson(const core::SceneRef& ref);
/// Also reads the plain paths older settings stored (a manifest if it ends in .json, else a DEM).
std::optional<core::SceneRef> sceneRefFromJson(const QString& json);

} // namespace sarsnap::app
