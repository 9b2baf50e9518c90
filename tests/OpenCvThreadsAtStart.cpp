// Linked into every test executable (sarsnap_add_test): applies OPENCV_FOR_THREADS_NUM before
// main(), as the application and the command line tool do at start (base/OpenCvThreads.h: the
// Debian OpenCV ignores it). The ThreadSanitizer run sets it to 1. A test that calls
// cv::setNumThreads itself overrides it from then on.
#include "base/Error.h"
#include "base/OpenCvThreads.h"

#include <cstdio>
#include <cstdlib>

namespace {

[[maybe_unused]] const int kOpenCvThreads = [] {
    try {
        return sarsnap::core::applyOpenCvThreadsVariable();
    } catch (const sarsnap::core::InputError& e) {
        std::fprintf(stderr, "test setup: %s\n", e.what());
        std::exit(2);
    }
}();

} // namespace
