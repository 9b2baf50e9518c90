#include "base/Memory.h"

#include "base/HugePageLayers.h"

#include <malloc.h>

namespace sarsnap::core {

void retainLayerMemory()
{
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
    // Layers beyond 32 MB (a 4096 x 4096 float layer is 64 MB) would still be mmap'd afresh:
    // take everything from the heap. A worker thread's arena that cannot hold such a block
    // retries in the main arena (glibc's arena_get_retry), so this is safe off the main thread.
    mallopt(M_MMAP_MAX, 0);
    // Layers of 2 MB and more on their own huge-page mappings, pooled (base/HugePageLayers.h).
    useHugePagesForLayers();
}

} // namespace sarsnap::core
