#pragma once
// Keeping freed layer memory in the process. A snapshot allocates tens of megabytes of layers;
// glibc returns blocks above its mmap threshold to the kernel on free, so the next snapshot
// page-faults all of it in again, which on this class of virtual machine costs more than the
// simulation itself (measured: about 100 ms of a 1024 x 1024 snapshot). Applications call this
// once at start-up.
namespace sarsnap::core {

/// Raises glibc's mmap threshold to its maximum (32 MB) and its trim threshold to 1 GB, so
/// layers of up to 32 MB are recycled from the heap instead of being faulted in anew.
void retainLayerMemory();

} // namespace sarsnap::core
