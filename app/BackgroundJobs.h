#pragma once
// Every background job of the workstation (snapshots, scene loads, coverage, sensor views, the
// perspective mesh) goes through runInBackground(), for two reasons measured by
// tests/test_soak_gui:
// - Its own thread pool, never Qt's global one: Qt 6.4 scales and converts large images (the SAR
//   display, the map) on the global pool from the GUI thread and waits for it, so a snapshot
//   running there held the GUI thread up to its end (stalls of 0.4 to 1.4 s).
// - Lower priority: the job threads and OpenCV's workers (TBB's on Debian) would otherwise
//   compete with the GUI thread on equal terms for the two cores. They run at Linux per-thread
//   nice 10, so the GUI thread's scheduler weight is about nine times theirs: the window answers
//   at once and the simulation takes what is left, which is nearly everything.
#include "base/Progress.h"

#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>
#include <utility>

namespace sarsnap::app {

/// A background job's progress and stop request, shared between the GUI thread (reads percent,
/// sets cancel) and the job (the pipeline's Progress calls).
struct AtomicProgress : core::Progress {
    mutable std::atomic<int> percent{0};
    std::atomic<bool> cancel{false};
    /// The stage now running, as the pipeline names it (a string literal there), or nullptr.
    mutable std::atomic<const char*> stageName{nullptr};
    void update(double p) const override { percent.store(static_cast<int>(p)); }
    bool isCancelRequested() const override { return cancel.load(); }
    void stage(const char* name) const override { stageName.store(name); }
};

/// The pool the workstation's background jobs share (threads: the core count plus two, so a
/// cancelled run finishing does not hold up the next).
QThreadPool* backgroundPool();

/// Lowers the calling thread's priority (once per thread).
void lowerThisThreadPriority();

/// Lowers OpenCV's worker threads (once per process).
void lowerOpenCvWorkerPriority();

/// QtConcurrent::run on backgroundPool() at the lower priority; returns its QFuture.
template <class F> auto runInBackground(F&& f)
{
    return QtConcurrent::run(backgroundPool(), [f = std::forward<F>(f)]() mutable {
        lowerThisThreadPriority();
        lowerOpenCvWorkerPriority();
        return f();
    });
}

} // namespace sarsnap::app
