#include "base/OpenCvThreads.h"

#include "base/Error.h"

#include <opencv2/core/utility.hpp>

#include <cstdlib>
#include <string>

namespace sarsnap::core {

int applyOpenCvThreadsVariable()
{
    const char* raw = std::getenv("OPENCV_FOR_THREADS_NUM");
    if (!raw || !*raw) return 0;
    const std::string value = raw;
    char* end = nullptr;
    const long n = std::strtol(raw, &end, 10);
    if (*end != '\0' || n < 0 || n > 1024)
        throw InputError(describe("environment", "OPENCV_FOR_THREADS_NUM",
                                  "'" + value + "' is not a whole number of threads from 0 to 1024 (0: OpenCV's default)"));
    if (n == 0) return 0;
    cv::setNumThreads(static_cast<int>(n));
    return static_cast<int>(n);
}

} // namespace sarsnap::core
