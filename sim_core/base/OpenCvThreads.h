#pragma once
// OpenCV's thread count from its own environment variable. OpenCV documents OPENCV_FOR_THREADS_NUM
// for the number of threads its parallel_for_ loops use, but Debian 12's OpenCV 4.6 runs them on
// TBB, and with TBB the variable is ignored (measured: two worker threads with it set to 1). The
// ThreadSanitizer run needs the loops on the calling thread (TBB is not instrumented: TSan sees
// neither its hand-offs nor its joins, and reports every loop body as a race), so every program
// and test executable applies the variable itself at start.
namespace sarsnap::core {

/// Reads OPENCV_FOR_THREADS_NUM and, when it is set to a whole number from 1 to 1024, calls
/// cv::setNumThreads with it (1: loops run on the calling thread). Unset, empty or 0 leaves
/// OpenCV's default (all cores). Returns the thread count applied, or 0 when none was.
/// Throws InputError naming the variable, its value and the allowed range for anything else.
int applyOpenCvThreadsVariable();

} // namespace sarsnap::core
