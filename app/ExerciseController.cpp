#include "ExerciseController.h"
#include "BackgroundJobs.h"

#include "RequestModel.h"
#include "base/Error.h"
#include "base/Geo.h"
#include "sar/SnapshotPipeline.h"
#include "scene/Scene.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QFileInfo>
#include <QtConcurrent>

namespace sarsnap::app {

using namespace core;

ExerciseController::ExerciseController(RequestModel* model, QObject* parent) : QObject(parent), model_(model)
{
    exercise_.name = tr("New exercise").toStdString();
    resultsBase_ = unsavedResultsBase();
    connect(&watcher_, &QFutureWatcher<std::shared_ptr<const Snapshot>>::finished, this, [this] {
        snapshot_ = watcher_.result();
        if (!snapshot_) {
            const int t = runningTrial_;
            runningTrial_ = -1;
            emit trialFailed(tr("Trial %1 could not be rendered: %2").arg(t + 1).arg(renderError_));
            return;
        }
        target_ = 0;
        answers_.clear();
        clock_.start();
        emit trialReady();
    });
}

ExerciseController::~ExerciseController() { watcher_.waitForFinished(); }

QString ExerciseController::unsavedResultsBase()
{
    // An exercise not saved yet keeps its answers in the workstation's data folder, one pair of
    // files per exercise (never a shared /tmp file another exercise appends to, nor one a reboot
    // wipes); saving the exercise moves them beside its file.
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/exercises";
    QDir().mkpath(dir);
    return dir + "/unsaved-" + QDateTime::currentDateTimeUtc().toString("yyyyMMdd-HHmmss-zzz") + ".results";
}

void ExerciseController::newExercise(const QString& name)
{
    exercise_ = {};
    exercise_.name = name.toStdString();
    file_.clear();
    resultsBase_ = unsavedResultsBase();
    emit exerciseChanged();
}

void ExerciseController::restore(const core::Exercise& exercise, const QString& file, const QString& resultsBase)
{
    exercise_ = exercise;
    file_ = file;
    if (!resultsBase.isEmpty()) resultsBase_ = resultsBase;
    emit exerciseChanged();
}

QString ExerciseController::open(const QString& path)
{
    try {
        exercise_ = readExerciseFile(path.toStdString());
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    file_ = path;
    emit exerciseChanged();
    return {};
}

QString ExerciseController::save(const QString& path)
{
    for (const auto& t : exercise_.trials)
        if (t.targets.empty()) return tr("Trial '%1' has no target yet: mark one on the map first.").arg(QString::fromStdString(t.name));
    if (exercise_.trials.empty()) return tr("The exercise has no trial yet: record the current request first.");
    try {
        writeExerciseFile(exercise_, path.toStdString());
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    const QString oldCsv = resultsCsvPath(), oldJsonl = resultsJsonlPath();
    file_ = path;
    // Answers given before the first save follow the exercise (a rename: all or nothing); an
    // existing results file beside it is never overwritten.
    if (oldCsv != resultsCsvPath()) {
        if (QFile::exists(oldCsv) && !QFile::exists(resultsCsvPath())) QFile::rename(oldCsv, resultsCsvPath());
        if (QFile::exists(oldJsonl) && !QFile::exists(resultsJsonlPath())) QFile::rename(oldJsonl, resultsJsonlPath());
    }
    emit exerciseChanged();
    return {};
}

int ExerciseController::recordTrial(const QString& name, QString* error)
{
    const QString n = name.trimmed().isEmpty() ? tr("trial %1").arg(exercise_.trials.size() + 1) : name.trimmed();
    for (const auto& t : exercise_.trials)
        if (t.name == n.toStdString()) {
            if (error) *error = tr("A trial named '%1' exists already.").arg(n);
            return -1;
        }
    if (!model_->hasScene()) {
        if (error) *error = tr("No scene is loaded.");
        return -1;
    }
    ExerciseTrial t;
    t.name = n.toStdString();
    t.request = model_->request();
    exercise_.trials.push_back(t);
    emit exerciseChanged();
    return static_cast<int>(exercise_.trials.size()) - 1;
}

QString ExerciseController::addTarget(int trial, const QString& name, LatLon position)
{
    if (trial < 0 || trial >= static_cast<int>(exercise_.trials.size())) return tr("Select a trial first.");
    auto& t = exercise_.trials[trial];
    if (!targetInPatch(t.request, position))
        return tr("%1, %2 is outside the patch of trial '%3'.")
            .arg(position.latDeg, 0, 'f', 5)
            .arg(position.lonDeg, 0, 'f', 5)
            .arg(QString::fromStdString(t.name));
    const QString n = name.trimmed().isEmpty() ? tr("target %1").arg(t.targets.size() + 1) : name.trimmed();
    t.targets.push_back({n.toStdString(), position});
    emit exerciseChanged();
    return {};
}

QString ExerciseController::resultsCsvPath() const
{
    if (!file_.isEmpty()) return QFileInfo(file_).dir().filePath(QFileInfo(file_).completeBaseName() + ".results.csv");
    return resultsBase_ + ".csv";
}

QString ExerciseController::resultsJsonlPath() const
{
    if (!file_.isEmpty()) return QFileInfo(file_).dir().filePath(QFileInfo(file_).completeBaseName() + ".results.jsonl");
    return resultsBase_ + ".jsonl";
}

void ExerciseController::startTrial(int trial, const QString& trainee)
{
    if (trial < 0 || trial >= static_cast<int>(exercise_.trials.size()) || watcher_.isRunning()) return;
    runningTrial_ = trial;
    lastTrial_ = trial;
    trainee_ = trainee.trimmed().isEmpty() ? QStringLiteral("trainee") : trainee.trimmed();
    snapshot_.reset();
    const SnapshotRequest req = exercise_.trials[trial].request;
    // The scene already open when the trial is on it, else the trial's own (loaded off the GUI thread).
    std::shared_ptr<const Scene> scene = model_->hasScene() && model_->sceneRef() == req.scene ? model_->scene() : nullptr;
    watcher_.setFuture(runInBackground([this, scene, req]() -> std::shared_ptr<const Snapshot> {
        try {
            std::shared_ptr<const Scene> s = scene ? scene : Scene::load(req.scene);
            SnapshotPipeline pipeline(s);
            return std::make_shared<const Snapshot>(pipeline.run(req));
        } catch (const std::exception& e) {
            renderError_ = QString::fromStdString(e.what()); // read on the GUI thread after finished()
            return nullptr;
        }
    }));
}

const ExerciseTarget* ExerciseController::currentTargetInfo() const
{
    if (runningTrial_ < 0) return nullptr;
    const auto& t = exercise_.trials[runningTrial_];
    return target_ < static_cast<int>(t.targets.size()) ? &t.targets[target_] : nullptr;
}

std::optional<TrialResult> ExerciseController::confirm(double row, double col, double gainSlope, double gainIntercept, double zoom,
                                                       QString* error)
{
    const ExerciseTarget* target = currentTargetInfo();
    if (!target || !snapshot_) {
        if (error) *error = tr("No trial is running.");
        return std::nullopt;
    }
    const auto& trial = exercise_.trials[runningTrial_];
    const PatchGeometry& g = *snapshot_->geometry;
    TrialResult r;
    r.trainee = trainee_.toStdString();
    r.exercise = exercise_.name;
    r.trial = trial.name;
    r.target = target->name;
    r.truth = target->position;
    r.answer = g.pixelToLatLon(row, col);
    r.errorM = geodesicInverse(r.answer, r.truth).distanceM;
    r.errorPx = r.errorM / g.pixelSizeM();
    r.timeS = clock_.isValid() ? clock_.elapsed() / 1000.0 : 0;
    r.gainSlope = gainSlope;
    r.gainIntercept = gainIntercept;
    r.zoom = zoom;
    r.paramsHash = requestHash(trial.request);
    r.utc = utcNow();
    try {
        appendResult(r, resultsCsvPath().toStdString(), resultsJsonlPath().toStdString());
    } catch (const InputError& e) {
        if (error) *error = QString::fromStdString(e.what());
        return std::nullopt;
    }
    answers_.push_back(r);
    emit answered(r);
    ++target_;
    clock_.start();
    if (!currentTargetInfo()) {
        runningTrial_ = -1;
        emit trialFinished();
    }
    return r;
}

} // namespace sarsnap::app
