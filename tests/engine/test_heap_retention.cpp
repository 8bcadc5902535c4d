// retainFreedHeap: with glibc's allocator both settings are accepted (a value beyond glibc's
// limits would be refused and the function would return false); under AddressSanitizer, whose
// allocator replaces glibc's and refuses mallopt, and without glibc, it reports that it did
// nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "rotorstudio/numerics/heap_retention.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define ROTORSTUDIO_OWN_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ROTORSTUDIO_OWN_ALLOCATOR 1
#endif
#endif

TEST(HeapRetention, TheAllocatorSettingsAreAccepted) {
#if defined(__GLIBC__) && !defined(ROTORSTUDIO_OWN_ALLOCATOR)
  EXPECT_TRUE(rotorstudio::numerics::retainFreedHeap());
#else
  EXPECT_FALSE(rotorstudio::numerics::retainFreedHeap());
#endif
  // Allocation still works across the new thresholds (below and above the old defaults).
  std::vector<double> small(1000, 1.0), large(1 << 20, 2.0);
  EXPECT_EQ(small.back() + large.back(), 3.0);
}
