#include "experiments/api/allocator.h"

#include <cstdlib>  // defines __GLIBC__ on glibc (checked below)

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace rdfl::cli {

void ConfigureAllocator() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // blocks below 32 MiB (glibc's maximum) from the heap, reused
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // keep up to 1 GiB of freed heap instead of returning it
  mallopt(M_TOP_PAD, 64 << 20);         // grow the heap in 64 MiB steps
#endif
}

}  // namespace rdfl::cli
