#pragma once
// A std::vector whose resize() leaves new elements uninitialised (default-initialised, which for
// double and float means no write at all). For per-pixel work arrays that are filled right
// after: zero-filling them first wrote every byte twice (28 MB at 1024 x 1024 for the plan view's
// pixel coordinates, 470 MB at 4096) and touched every page on the allocating thread.
#include <memory>
#include <vector>

namespace sarsnap::core {

template <typename T> struct DefaultInitAllocator : std::allocator<T> {
    template <typename U> struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    DefaultInitAllocator() = default;
    template <typename U> DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
    /// Value-initialisation (resize(n), emplace_back()) becomes default-initialisation.
    template <typename U> void construct(U* p) noexcept(noexcept(::new (static_cast<void*>(p)) U)) { ::new (static_cast<void*>(p)) U; }
    template <typename U, typename... Args> void construct(U* p, Args&&... args)
    {
        std::allocator_traits<std::allocator<T>>::construct(static_cast<std::allocator<T>&>(*this), p, std::forward<Args>(args)...);
    }
};

template <typename T> using UninitializedVector = std::vector<T, DefaultInitAllocator<T>>;

} // namespace sarsnap::core
