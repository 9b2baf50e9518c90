#pragma once
// Freeing a cancelled stage's large buffers off the cancelling thread. Why: a stop inside the plan
// view unwinds through hundreds of megabytes (at 4096 x 4096 the per-pixel coordinates alone are
// 470 MB, the row layers 90 to 190 MB more), and giving those pages back to the kernel is what the
// stop would wait for: tens of milliseconds of munmap on a normal build without
// retainLayerMemory(), and seconds under ThreadSanitizer, which also releases its shadow of every
// page. Only unwinding takes this path; a finished stage frees on its own thread, so nothing
// changes for runs that are not cancelled.
#include <exception>
#include <system_error>
#include <thread>
#include <tuple>
#include <utility>

namespace sarsnap::core {

/// Frees `buffers` (moved in: vectors, cv::Mat, structs of them) on a detached thread and returns
/// at once. Falls back to freeing them here should no thread be available.
template <class... T> void releaseInBackground(T&&... buffers)
{
    try {
        std::thread([](std::decay_t<T>... held) { (void)sizeof...(held); }, std::forward<T>(buffers)...).detach();
    } catch (const std::system_error&) {
        // No thread: the buffers (moved into the failed thread's arguments) are freed here.
    }
}

/// Holds references to a scope's large buffers; when the scope is left by an exception (a
/// Cancelled), the buffers go to releaseInBackground() instead of being freed by the unwinding.
/// Declare it after the buffers it names.
template <class... T> class ReleaseOnUnwind {
public:
    explicit ReleaseOnUnwind(T&... held) : held_(held...), exceptions_(std::uncaught_exceptions()) {}
    ReleaseOnUnwind(const ReleaseOnUnwind&) = delete;
    ReleaseOnUnwind& operator=(const ReleaseOnUnwind&) = delete;
    ~ReleaseOnUnwind()
    {
        if (std::uncaught_exceptions() > exceptions_) std::apply([](T&... h) { releaseInBackground(std::move(h)...); }, held_);
    }

private:
    std::tuple<T&...> held_;
    int exceptions_;
};

} // namespace sarsnap::core
