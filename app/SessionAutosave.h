#pragma once
// Crash-safe sessions: the workstation's session (scene, request, history metadata, the current
// view) is written after every change to one JSON file, by
// write-to-temp-and-rename (QSaveFile), so a crash or a kill at any moment leaves either the
// previous or the new file, never half of one. A clean exit marks the file clean; at the next
// start a file not marked clean is a crashed session, restored by app/Startup. The exercise being
// edited (trials and targets, saved or not, its file and where its results go) is in it; its
// answers are not: each is appended atomically to the exercise's results files when confirmed.
//
// Cost: one small file (a few kB plus about 1 kB per history variant) per change, coalesced to
// one write per event-loop turn however many changes arrive in it. The JSON is made on the GUI
// thread (well under a millisecond) and written on a thread of its own: QSaveFile's commit
// syncs the file to disk, which on a busy disk takes tens of milliseconds (seen in
// tests/test_soak_gui). While one write is under way the newest text waits; older ones are
// dropped, so the file always ends at the latest state.
#include "exercise/Exercise.h"
#include "sar/SnapshotRequest.h"

#include <QDateTime>
#include <QFuture>
#include <QMutex>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <QTimer>

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

namespace sarsnap::app {

class MainWindow;

/// What a crashed session left: enough to bring the window back as it was.
struct AutosavedSession {
    core::SnapshotRequest request; ///< scene included
    struct HistoryVariant {
        core::SnapshotRequest request;
        QDateTime time;
        double totalMs = 0, sigma = 0, centerRangeM = 0;
    };
    struct HistoryEntry {
        int number = 0;
        std::vector<HistoryVariant> variants;
    };
    std::vector<HistoryEntry> history;
    /// The exercise being edited (a trial may have no target yet), when it had trials or a file.
    struct ExerciseState {
        core::Exercise exercise;
        QString file;        ///< empty: never saved
        QString resultsBase; ///< where an unsaved exercise's answers went
    };
    std::optional<ExerciseState> exercise;
    int viewTab = 0;
    QDateTime written;
};

class SessionAutosave : public QObject {
    Q_OBJECT
public:
    /// Where the session is kept: $SARSNAP_AUTOSAVE, else <AppDataLocation>/autosave.json.
    static QString defaultPath();
    /// The session a crash left at `path`, if any (a clean file or none: nullopt). A file that
    /// cannot be read is moved aside to `path`.corrupt and reported in `error`; it never stops
    /// the workstation from starting.
    static std::optional<AutosavedSession> readCrashed(const QString& path, QString* error = nullptr);

    /// Watches `window` and writes after every change from now on.
    SessionAutosave(MainWindow* window, const QString& path);

    /// Writes now with the clean-exit mark and waits for it (closeEvent).
    void markClean();
    /// Queues a write of the current state now (normally coalesced by a zero timer).
    void writeNow(bool clean = false);
    /// Waits until every queued write is on disk.
    void flush();
    QString path() const { return path_; }
    /// Writes completed (for tests).
    int writes() const;
    QString lastError() const;

    ~SessionAutosave() override;

public slots:
    void schedule();

private:
    nlohmann::json toJson(bool clean) const;
    void writeQueued(); ///< on the writer thread
    MainWindow* window_;
    QString path_;
    QTimer timer_;
    QThreadPool writer_;   ///< one thread
    mutable QMutex mutex_; ///< guards the three below
    std::optional<std::string> queued_;
    int writes_ = 0;
    QString error_;
};

} // namespace sarsnap::app
