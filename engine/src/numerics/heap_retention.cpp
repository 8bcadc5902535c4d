#include "rotorstudio/numerics/heap_retention.hpp"

#include <cstdlib>  // defines __GLIBC__ with glibc (through features.h)

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace rotorstudio::numerics {

bool retainFreedHeap() {
#if defined(__GLIBC__)
  constexpr int kMmapThreshold = 32 << 20;   // glibc's largest allowed value on 64-bit systems
  constexpr int kTrimThreshold = 256 << 20;  // free heap top kept before trimming
  const bool mmap = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
  const bool trim = mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
  return mmap && trim;
#else
  return false;
#endif
}

}  // namespace rotorstudio::numerics
