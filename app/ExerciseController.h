#pragma once
// The navigation-update task without widgets: the exercise being edited (sim_core exercise/),
// recording the current request as a trial, marking targets, running a trial for a trainee (its
// snapshot rendered off the GUI thread, QtConcurrent + QFutureWatcher), scoring each confirmed
// answer (geodesic ground error in metres and in pixels, time, gain and zoom) and appending it to
// the results files beside the exercise file (EXERCISE.results.csv and .jsonl, each rewritten
// whole through a rename, so a killed process keeps every confirmed answer).
#include "exercise/Exercise.h"
#include "exercise/ExerciseResults.h"
#include "sar/Snapshot.h"

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <memory>
#include <optional>

namespace sarsnap::core {
class Scene;
}

namespace sarsnap::app {

class RequestModel;

class ExerciseController : public QObject {
    Q_OBJECT
public:
    explicit ExerciseController(RequestModel* model, QObject* parent = nullptr);
    /// Waits for a trial still rendering (its job writes into this object).
    ~ExerciseController() override;

    const core::Exercise& exercise() const { return exercise_; }
    QString file() const { return file_; }
    void newExercise(const QString& name);
    /// Renames the exercise (results name it).
    void setName(const QString& name) { exercise_.name = name.toStdString(); }
    /// Reads an exercise file; returns the refusal (naming the field) or empty.
    QString open(const QString& path);
    /// Writes the exercise (all or nothing); refuses one with a trial without targets.
    QString save(const QString& path);

    /// Adds the model's current request as a trial named `name` (no targets yet); returns its
    /// index, or -1 with `error` set.
    int recordTrial(const QString& name, QString* error = nullptr);
    /// Adds a target to trial `trial`; refused (returned) when outside that trial's patch.
    QString addTarget(int trial, const QString& name, core::LatLon position);

    /// Where results go: beside the exercise file, else in `fallbackDir`.
    QString resultsCsvPath() const;
    QString resultsJsonlPath() const;
    void setResultsBase(const QString& base) { resultsBase_ = base; }
    QString resultsBase() const { return resultsBase_; }
    /// Brings back an exercise a crash interrupted (app/SessionAutosave), saved or not.
    void restore(const core::Exercise& exercise, const QString& file, const QString& resultsBase);
    /// Where an exercise not saved yet keeps its results (<AppDataLocation>/exercises/unsaved-<time>).
    static QString unsavedResultsBase();

    /// Starts trial `trial` for `trainee`: renders it off the GUI thread, then trialReady().
    void startTrial(int trial, const QString& trainee);
    bool running() const { return runningTrial_ >= 0; }
    int runningTrial() const { return runningTrial_; }
    /// The trial started last (running or finished), -1 before any.
    int lastTrial() const { return lastTrial_; }
    int currentTarget() const { return target_; }
    const core::ExerciseTarget* currentTargetInfo() const;
    std::shared_ptr<const core::Snapshot> snapshot() const { return snapshot_; }
    /// The answer at image position (col, row) (fractional, pixel centres at +0.5): scored,
    /// appended to the results files; moves on to the next target or ends the trial. Returns the
    /// result, or nothing with `error` set (no trial running, a file that cannot be written).
    std::optional<core::TrialResult> confirm(double row, double col, double gainSlope, double gainIntercept, double zoom,
                                             QString* error = nullptr);
    /// Answers of the current (or last) trial run.
    const std::vector<core::TrialResult>& answers() const { return answers_; }
    /// Marks that the image is in front of the trainee now (the answer's clock starts).
    void imageShown() { clock_.start(); }

signals:
    void exerciseChanged();
    void trialReady(); ///< the trial's image is ready (snapshot())
    void trialFailed(const QString& message);
    void answered(const sarsnap::core::TrialResult& result);
    void trialFinished();

private:
    RequestModel* model_;
    core::Exercise exercise_;
    QString file_, resultsBase_;
    QFutureWatcher<std::shared_ptr<const core::Snapshot>> watcher_;
    QString renderError_;
    std::shared_ptr<const core::Snapshot> snapshot_;
    int runningTrial_ = -1, lastTrial_ = -1, target_ = 0;
    QString trainee_;
    QElapsedTimer clock_;
    std::vector<core::TrialResult> answers_;
};

} // namespace sarsnap::app
