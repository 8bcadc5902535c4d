// retainFreedHeap: with glibc both allocator settings are accepted (a value beyond glibc's
// limits would be refused and the function would return false); elsewhere it reports that it
// did nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "rotorstudio/numerics/heap_retention.hpp"

TEST(HeapRetention, TheAllocatorSettingsAreAccepted) {
#if defined(__GLIBC__)
  EXPECT_TRUE(rotorstudio::numerics::retainFreedHeap());
#else
  EXPECT_FALSE(rotorstudio::numerics::retainFreedHeap());
#endif
  // Allocation still works across the new thresholds (below and above the old defaults).
  std::vector<double> small(1000, 1.0), large(1 << 20, 2.0);
  EXPECT_EQ(small.back() + large.back(), 3.0);
}
