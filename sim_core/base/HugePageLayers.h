#pragma once
// Layer buffers on transparent huge pages. A snapshot's layers are new buffers of megabytes
// each (the history keeps the old ones, so the heap cannot recycle them), and every 4 KB page of
// a new buffer is a page fault on first touch. On virtual machines a fault can cost more than
// the late stages' whole computation on that layer (figures in docs/performance.md). Advised
// for huge pages, the same buffer takes two 2 MB faults instead of a thousand. Freed buffers are kept for reuse up to a bound, so a workbench edit that
// replaces its layers takes the ones the history let go.
#include <cstddef>

namespace sarsnap::core {

/// Makes cv::Mat's default allocator give buffers of at least 2 MB their own 2 MB-aligned
/// anonymous mapping advised MADV_HUGEPAGE (Linux; where transparent huge pages are off the
/// advice does nothing and they are ordinary pages), and keep up to `poolBytes` of freed
/// mappings for reuse. Smaller buffers as before. Idempotent; changes no value, only where
/// the bytes live.
void useHugePagesForLayers(std::size_t poolBytes = std::size_t(128) << 20);

/// Statistics of the large-buffer allocator (zero before useHugePagesForLayers).
struct HugePageStats {
    std::size_t mapped = 0; ///< mappings made
    std::size_t reused = 0; ///< allocations served from the pool
    std::size_t pooledBytes = 0;
};
HugePageStats hugePageStats();

} // namespace sarsnap::core
