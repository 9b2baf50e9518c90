#pragma once
// Keeping freed layer memory in the process. A snapshot allocates tens of megabytes of layers;
// glibc returns blocks above its mmap threshold to the kernel on free, so the next snapshot
// page-faults all of it in again, which on virtual machines can cost more than the simulation
// itself (figures in docs/performance.md). Applications call this
// once at start-up.
namespace sarsnap::core {

/// Takes every allocation from the heap (no mmap) and raises the trim threshold to 1 GB, so
/// layers are recycled from the heap instead of being faulted in anew. The price: the process
/// keeps up to a gigabyte it no longer uses until it exits. Also puts cv::Mat buffers of 2 MB
/// and more on transparent huge pages (useHugePagesForLayers, base/HugePageLayers.h).
void retainLayerMemory();

} // namespace sarsnap::core
