#include "BackgroundJobs.h"

#include <QThread>

#include <opencv2/core/utility.hpp>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <mutex>
#include <thread>

namespace sarsnap::app {

namespace {
constexpr int kNice = 10;
}

QThreadPool* backgroundPool()
{
    static QThreadPool* pool = [] {
        auto* p = new QThreadPool; // lives as long as the process, like Qt's global pool
        p->setMaxThreadCount(QThread::idealThreadCount() + 2);
        return p;
    }();
    return pool;
}

void lowerThisThreadPriority()
{
    // On Linux, PRIO_PROCESS with a thread id sets that thread's nice value alone. Raising nice
    // needs no privilege; a failure only leaves the thread as it was.
    static thread_local bool done = false;
    if (done) return;
    done = setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kNice) == 0;
}

void lowerOpenCvWorkerPriority()
{
    static std::once_flag once;
    std::call_once(once, [] {
        // Enough short stripes that every worker of the pool takes some: each lowers its own
        // thread (the pool's threads live as long as the process).
        const int stripes = 16 * std::max(1, cv::getNumThreads());
        cv::parallel_for_(
            cv::Range(0, stripes),
            [](const cv::Range&) {
                lowerThisThreadPriority();
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
            },
            stripes);
    });
}

} // namespace sarsnap::app
