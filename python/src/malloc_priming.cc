#include "malloc_priming.h"

#include <cstdlib>  // defines __GLIBC__ on glibc
#include <cstring>

namespace rdfl::python {

bool PrimeMallocThresholds() {
#if defined(__GLIBC__)
  const char* setting = std::getenv("RDFL_MALLOC_PRIMING");
  if (setting && std::strcmp(setting, "0") == 0) return false;
  // Just under DEFAULT_MMAP_THRESHOLD_MAX once glibc adds its header and rounds to pages:
  // a larger chunk is freed without moving the thresholds at all.
  constexpr std::size_t kBytes = (std::size_t{32} << 20) - (std::size_t{64} << 10);
  void* volatile block = std::malloc(kBytes);  // volatile: the pair must not be elided
  std::free(block);
  return true;
#else
  return false;
#endif
}

}  // namespace rdfl::python
