#include "base/HugePageLayers.h"

#include <opencv2/core.hpp>

#include <map>
#include <mutex>
#include <sys/mman.h>

namespace sarsnap::core {

namespace {

constexpr std::size_t kHuge = std::size_t(2) << 20;
constexpr std::size_t kAutoStep = 0x7fffffff; // CV_AUTOSTEP (core_c.h, the C API)

/// cv::Mat's StdMatAllocator for small buffers and user data; own mappings for large ones
/// (UMatData::allocatorFlags_ holds 1 for those, their length rounded up to 2 MB).
class HugePageAllocator final : public cv::MatAllocator {
public:
    explicit HugePageAllocator(std::size_t poolBytes) : poolCap_(poolBytes), std_(cv::Mat::getStdAllocator()) {}

    cv::UMatData* allocate(int dims, const int* sizes, int type, void* data0, std::size_t* step, cv::AccessFlag flags,
                           cv::UMatUsageFlags usage) const override
    {
        std::size_t total = CV_ELEM_SIZE(type);
        for (int i = dims - 1; i >= 0; --i) {
            if (step) {
                if (data0 && step[i] != kAutoStep) total = step[i];
                else step[i] = total;
            }
            total *= static_cast<std::size_t>(sizes[i]);
        }
        if (data0 || total < kHuge) return std_->allocate(dims, sizes, type, data0, step, flags, usage);
        const std::size_t length = (total + kHuge - 1) / kHuge * kHuge;
        void* p = take(length);
        if (!p) {
            p = map(length);
            if (!p) return std_->allocate(dims, sizes, type, data0, step, flags, usage);
        }
        auto* u = new cv::UMatData(this);
        u->data = u->origdata = static_cast<uchar*>(p);
        u->size = total;
        u->allocatorFlags_ = 1;
        return u;
    }

    bool allocate(cv::UMatData* u, cv::AccessFlag, cv::UMatUsageFlags) const override { return u != nullptr; }

    void deallocate(cv::UMatData* u) const override
    {
        if (!u) return;
        if (u->allocatorFlags_ != 1) {
            // Made by the standard allocator on our behalf: its own deallocation.
            u->currAllocator = std_;
            std_->deallocate(u);
            return;
        }
        const std::size_t length = (u->size + kHuge - 1) / kHuge * kHuge;
        give(u->origdata, length);
        u->origdata = nullptr;
        delete u;
    }

    HugePageStats stats() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return {mapped_, reused_, pooled_};
    }

private:
    void* map(std::size_t length) const
    {
        // One huge page more than asked, then the unaligned ends given back: the start lands on
        // a 2 MB boundary, which transparent huge pages need.
        void* raw = mmap(nullptr, length + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (raw == MAP_FAILED) return nullptr;
        const auto a = reinterpret_cast<std::uintptr_t>(raw);
        const std::uintptr_t start = (a + kHuge - 1) / kHuge * kHuge;
        if (start > a) munmap(raw, start - a);
        const std::uintptr_t end = start + length, rawEnd = a + length + kHuge;
        if (rawEnd > end) munmap(reinterpret_cast<void*>(end), rawEnd - end);
        void* p = reinterpret_cast<void*>(start);
        madvise(p, length, MADV_HUGEPAGE); // advice: ignored where THP is off
        std::lock_guard<std::mutex> lock(mutex_);
        ++mapped_;
        return p;
    }

    void* take(std::size_t length) const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = pool_.find(length);
        if (it == pool_.end()) return nullptr;
        void* p = it->second;
        pool_.erase(it);
        pooled_ -= length;
        ++reused_;
        return p;
    }

    void give(void* p, std::size_t length) const
    {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (pooled_ + length <= poolCap_) {
                pool_.emplace(length, p);
                pooled_ += length;
                return;
            }
        }
        munmap(p, length);
    }

    const std::size_t poolCap_;
    cv::MatAllocator* std_;
    mutable std::mutex mutex_;
    mutable std::multimap<std::size_t, void*> pool_; ///< freed mappings by length, resident
    mutable std::size_t pooled_ = 0, mapped_ = 0, reused_ = 0;
};

HugePageAllocator* instance = nullptr;
std::once_flag once;

} // namespace

void useHugePagesForLayers(std::size_t poolBytes)
{
    std::call_once(once, [poolBytes] {
        instance = new HugePageAllocator(poolBytes); // lives as long as the process: Mats outlive any scope
        cv::Mat::setDefaultAllocator(instance);
    });
}

HugePageStats hugePageStats() { return instance ? instance->stats() : HugePageStats{}; }

} // namespace sarsnap::core
