#include "SessionAutosave.h"

#include "ExerciseController.h"
#include "panels/ExercisePanel.h"

#include "MainWindow.h"
#include "panels/HistoryModel.h"
#include "panels/HistoryPanel.h"
#include "RequestModel.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTabWidget>

namespace sarsnap::app {

namespace {
constexpr const char* kFormat = "sarsnap-autosave";
constexpr int kVersion = 1;

std::string iso(const QDateTime& t) { return t.toUTC().toString(Qt::ISODateWithMs).toStdString(); }
QDateTime fromIso(const nlohmann::json& j)
{
    return j.is_string() ? QDateTime::fromString(QString::fromStdString(j.get<std::string>()), Qt::ISODateWithMs) : QDateTime();
}
} // namespace

QString SessionAutosave::defaultPath()
{
    const QByteArray env = qgetenv("SARSNAP_AUTOSAVE");
    if (!env.isEmpty()) return QString::fromLocal8Bit(env);
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave.json";
}

SessionAutosave::SessionAutosave(MainWindow* window, const QString& path) : QObject(window), window_(window), path_(path)
{
    writer_.setMaxThreadCount(1);
    timer_.setSingleShot(true);
    timer_.setInterval(0);
    connect(&timer_, &QTimer::timeout, this, [this] { writeNow(false); });
    connect(window->model(), &RequestModel::changed, this, &SessionAutosave::schedule);
    connect(window, &MainWindow::sceneLoaded, this, &SessionAutosave::schedule);
    connect(window, &MainWindow::snapshotShown, this, &SessionAutosave::schedule);
    HistoryModel* h = window->historyPanel()->model();
    connect(h, &QAbstractItemModel::rowsInserted, this, &SessionAutosave::schedule);
    connect(h, &QAbstractItemModel::dataChanged, this, &SessionAutosave::schedule);
    connect(h, &QAbstractItemModel::modelReset, this, &SessionAutosave::schedule);
    connect(window->views(), &QTabWidget::currentChanged, this, &SessionAutosave::schedule);
    connect(window->exercisePanel()->controller(), &ExerciseController::exerciseChanged, this, &SessionAutosave::schedule);
}

void SessionAutosave::schedule() { timer_.start(); }

void SessionAutosave::markClean()
{
    timer_.stop();
    writeNow(true);
    flush();
}

nlohmann::json SessionAutosave::toJson(bool clean) const
{
    nlohmann::json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["clean"] = clean;
    j["written"] = iso(QDateTime::currentDateTimeUtc());
    j["request"] = core::requestToJson(window_->model()->request());
    j["viewTab"] = window_->views()->currentIndex();
    nlohmann::json hist = nlohmann::json::array();
    const HistoryModel* h = window_->historyPanel()->model();
    for (int r = 0; r < h->rowCount(); ++r) {
        const HistoryModel::Entry& e = h->entry(r);
        nlohmann::json variants = nlohmann::json::array();
        for (const HistoryModel::Variant& v : e.variants)
            variants.push_back({{"request", core::requestToJson(v.request)},
                                {"time", iso(v.time)},
                                {"totalMs", v.totalMs},
                                {"sigma", v.sigma},
                                {"centerRangeM", v.centerRangeM}});
        hist.push_back({{"number", e.number}, {"variants", variants}});
    }
    j["history"] = hist;
    // The exercise in its editing state: a trial without a target yet is kept too (the exercise
    // file format refuses one, so trials are written here one by one).
    const ExerciseController* ex = window_->exercisePanel()->controller();
    if (!ex->exercise().trials.empty() || !ex->file().isEmpty()) {
        nlohmann::json trials = nlohmann::json::array();
        for (const core::ExerciseTrial& t : ex->exercise().trials) {
            nlohmann::json targets = nlohmann::json::array();
            for (const core::ExerciseTarget& g : t.targets)
                targets.push_back({{"name", g.name}, {"lat", g.position.latDeg}, {"lon", g.position.lonDeg}});
            trials.push_back(
                {{"name", t.name}, {"request", core::requestToJson(t.request)}, {"targets", targets}, {"correlation", t.correlation}});
        }
        j["exercise"] = {{"name", ex->exercise().name},
                         {"file", ex->file().toStdString()},
                         {"resultsBase", ex->resultsBase().toStdString()},
                         {"trials", trials}};
    }
    return j;
}

void SessionAutosave::writeNow(bool clean)
{
    // Nothing worth keeping before a scene is open (and the crashed file must survive until the
    // restored scene has opened).
    if (!window_->model()->hasScene()) return;
    std::string text = toJson(clean).dump(1);
    QMutexLocker lock(&mutex_);
    const bool idle = !queued_;
    queued_ = std::move(text);
    if (idle) writer_.start([this] { writeQueued(); });
}

void SessionAutosave::writeQueued()
{
    for (;;) {
        std::string text;
        {
            QMutexLocker lock(&mutex_);
            if (!queued_) return;
            text = *queued_;
        }
        QDir().mkpath(QFileInfo(path_).absolutePath());
        QSaveFile f(path_);
        const bool ok = f.open(QIODevice::WriteOnly) &&
                        f.write(text.data(), static_cast<qint64>(text.size())) == static_cast<qint64>(text.size()) && f.commit();
        QMutexLocker lock(&mutex_);
        if (ok) {
            ++writes_;
            error_.clear();
        } else {
            error_ = tr("Cannot autosave the session to %1: %2").arg(path_, f.errorString());
        }
        if (*queued_ == text) {
            queued_.reset(); // nothing newer arrived meanwhile
            return;
        }
    }
}

void SessionAutosave::flush() { writer_.waitForDone(); }

int SessionAutosave::writes() const
{
    QMutexLocker lock(&mutex_);
    return writes_;
}

QString SessionAutosave::lastError() const
{
    QMutexLocker lock(&mutex_);
    return error_;
}

SessionAutosave::~SessionAutosave() { writer_.waitForDone(); }

std::optional<AutosavedSession> SessionAutosave::readCrashed(const QString& path, QString* error)
{
    QFile f(path);
    if (!f.exists()) return std::nullopt;
    auto corrupt = [&](const QString& why) -> std::optional<AutosavedSession> {
        f.close();
        QFile::remove(path + ".corrupt");
        QFile::rename(path, path + ".corrupt");
        if (error) *error = QObject::tr("The autosaved session %1 could not be read (%2); it was moved to %1.corrupt").arg(path, why);
        return std::nullopt;
    };
    if (!f.open(QIODevice::ReadOnly)) return corrupt(f.errorString());
    try {
        const nlohmann::json j = nlohmann::json::parse(f.readAll().toStdString());
        if (j.value("format", "") != kFormat) return corrupt(QObject::tr("not a sarsnap autosave"));
        if (j.value("clean", false)) return std::nullopt;
        const std::string file = path.toStdString();
        AutosavedSession s;
        s.request = core::requestFromJson(j.at("request"), file);
        s.viewTab = j.value("viewTab", 0);
        s.written = fromIso(j.value("written", nlohmann::json()));
        for (const auto& e : j.value("history", nlohmann::json::array())) {
            AutosavedSession::HistoryEntry he;
            he.number = e.value("number", 0);
            for (const auto& v : e.at("variants")) {
                AutosavedSession::HistoryVariant hv;
                hv.request = core::requestFromJson(v.at("request"), file);
                hv.time = fromIso(v.value("time", nlohmann::json()));
                hv.totalMs = v.value("totalMs", 0.0);
                hv.sigma = v.value("sigma", 0.0);
                hv.centerRangeM = v.value("centerRangeM", 0.0);
                he.variants.push_back(std::move(hv));
            }
            s.history.push_back(std::move(he));
        }
        if (j.contains("exercise")) {
            const nlohmann::json& e = j.at("exercise");
            AutosavedSession::ExerciseState es;
            es.exercise.name = e.value("name", std::string());
            es.file = QString::fromStdString(e.value("file", std::string()));
            es.resultsBase = QString::fromStdString(e.value("resultsBase", std::string()));
            for (const auto& t : e.value("trials", nlohmann::json::array())) {
                core::ExerciseTrial trial;
                trial.name = t.at("name").get<std::string>();
                trial.request = core::requestFromJson(t.at("request"), file);
                trial.correlation = t.value("correlation", std::string());
                for (const auto& g : t.value("targets", nlohmann::json::array()))
                    trial.targets.push_back({g.at("name").get<std::string>(), {g.at("lat").get<double>(), g.at("lon").get<double>()}});
                es.exercise.trials.push_back(std::move(trial));
            }
            s.exercise = std::move(es);
        }
        return s;
    } catch (const std::exception& e) {
        return corrupt(QString::fromStdString(e.what()));
    }
}

} // namespace sarsnap::app
