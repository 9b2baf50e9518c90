#include "FileDialogs.h"

#include "Settings.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>

#include <cmath>

namespace sarsnap::app {

namespace {
QString kindName(FileKind k)
{
    switch (k) {
    case FileKind::Scene: return "scene";
    case FileKind::Dem: return "dem";
    case FileKind::Features: return "features";
    case FileKind::Session: return "session";
    case FileKind::Export: return "export";
    }
    return "other";
}
} // namespace

QString lastFolder(FileKind kind)
{
    const QString f = QSettings().value(settings::kDialogFolder + kindName(kind)).toString();
    return !f.isEmpty() && QDir(f).exists() ? f : QDir::homePath();
}

void rememberFolder(FileKind kind, const QString& path)
{
    if (path.isEmpty()) return;
    QSettings().setValue(settings::kDialogFolder + kindName(kind), QFileInfo(path).absolutePath());
}

QString openFileDialog(QWidget* parent, FileKind kind, const QString& title, const QString& filter)
{
    const QString p = QFileDialog::getOpenFileName(parent, title, lastFolder(kind), filter);
    rememberFolder(kind, p);
    return p;
}

QStringList openFilesDialog(QWidget* parent, FileKind kind, const QString& title, const QString& filter, const QString& startFolder)
{
    const QString from = !startFolder.isEmpty() && QDir(startFolder).exists() ? startFolder : lastFolder(kind);
    const QStringList p = QFileDialog::getOpenFileNames(parent, title, from, filter);
    if (!p.isEmpty()) rememberFolder(kind, p.front());
    return p;
}

QString saveFileDialog(QWidget* parent, FileKind kind, const QString& title, const QString& filter)
{
    const QString p = QFileDialog::getSaveFileName(parent, title, lastFolder(kind), filter);
    rememberFolder(kind, p);
    return p;
}

QString demFileProblem(const QString& path)
{
    const QFileInfo fi(path);
    if (!fi.exists()) return QCoreApplication::translate("sarsnap::app::FileDialogs", "%1 does not exist.").arg(path);
    if (!fi.isFile()) return QCoreApplication::translate("sarsnap::app::FileDialogs", "%1 is not a file.").arg(path);
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return QCoreApplication::translate("sarsnap::app::FileDialogs", "%1 cannot be read: %2").arg(path, f.errorString());
    const QByteArray head = f.read(16);
    const QString ext = fi.suffix().toLower();
    bool looks = true;
    if (ext == "tif" || ext == "tiff")
        looks = head.startsWith("II*") || head.startsWith("MM\0*") || head.startsWith("II+") || head.startsWith("MM\0+");
    else if (ext == "zip") looks = head.startsWith("PK");
    else if (ext == "vrt") looks = head.trimmed().startsWith("<VRTDataset");
    else if (ext == "dt0" || ext == "dt1" || ext == "dt2") looks = head.startsWith("UHL");
    else if (ext == "hgt") {
        // SRTM: a square of 16-bit posts (1201 or 3601 a side, or others GDAL knows).
        const auto side = static_cast<qint64>(std::llround(std::sqrt(fi.size() / 2.0)));
        looks = fi.size() > 0 && side * side * 2 == fi.size();
    }
    if (!looks)
        return QCoreApplication::translate("sarsnap::app::FileDialogs", "%1 is not a DEM: its contents are not %2 data.").arg(path, ext);
    return {};
}

QString withJsonSuffix(const QString& path)
{
    return path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive) ? path : path + QLatin1String(".json");
}

QString sceneRefToJson(const core::SceneRef& ref)
{
    QJsonObject o;
    if (!ref.manifest.empty()) o["manifest"] = QString::fromStdString(ref.manifest);
    if (!ref.dem.empty()) o["dem"] = QString::fromStdString(ref.dem);
    QJsonArray f;
    for (const auto& s : ref.features) f.append(QString::fromStdString(s));
    if (!f.isEmpty()) o["features"] = f;
    return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

std::optional<core::SceneRef> sceneRefFromJson(const QString& text)
{
    core::SceneRef ref;
    if (!text.trimmed().startsWith('{')) {
        if (text.isEmpty()) return std::nullopt;
        if (text.endsWith(QLatin1String(".json"), Qt::CaseInsensitive) || text == "default") ref.manifest = text.toStdString();
        else ref.dem = text.toStdString();
        return ref;
    }
    const QJsonDocument d = QJsonDocument::fromJson(text.toUtf8());
    if (!d.isObject()) return std::nullopt;
    const QJsonObject o = d.object();
    ref.manifest = o.value("manifest").toString().toStdString();
    ref.dem = o.value("dem").toString().toStdString();
    for (const auto& v : o.value("features").toArray()) ref.features.push_back(v.toString().toStdString());
    if (ref.manifest.empty() && ref.dem.empty()) return std::nullopt;
    return ref;
}

} // namespace sarsnap::app
