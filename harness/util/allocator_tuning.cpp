#include "util/allocator_tuning.hpp"

#include <malloc.h>

namespace glint {

void keep_freed_memory() {
#if defined(__GLIBC__)
    // Allocations below 32 MiB (glibc's largest) come from the heap, and the
    // heap is trimmed only once 1 GiB lies free at its top: the peak stays
    // resident (about the peak in use, a little over 100 MiB for a check).
    ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
    ::mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace glint
