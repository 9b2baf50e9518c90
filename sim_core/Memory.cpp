#include "Memory.h"

#include <malloc.h>

namespace sarsnap::core {

void retainLayerMemory()
{
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

} // namespace sarsnap::core
