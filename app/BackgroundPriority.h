#pragma once
// The GUI thread first: snapshots and scene loads run on worker threads (QtConcurrent's pool and
// OpenCV's, which is TBB's on Debian) that would otherwise compete for the two cores on equal
// terms with the GUI thread, which then waits 100 ms and more for a core while a snapshot runs
// (measured by tests/test_soak_gui with the GUI thread's own work under 30 ms an event). Those
// threads run at a lower priority (Linux per-thread nice 10: the GUI thread's scheduler weight is
// then about nine times theirs), so the window answers at once and the simulation takes what is
// left, which is nearly everything.
namespace sarsnap::app {

/// Lowers the calling thread's priority (call at the start of every background job).
void lowerThisThreadPriority();

/// Lowers OpenCV's worker threads once per process (called from a background job).
void lowerOpenCvWorkerPriority();

} // namespace sarsnap::app
