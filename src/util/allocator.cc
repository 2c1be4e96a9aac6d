#include "src/util/allocator.h"

#include <malloc.h>

namespace bench {

bool keepFreedMemory() {
  constexpr int kMmapThreshold = 32 << 20;  // DEFAULT_MMAP_THRESHOLD_MAX on 64-bit: the largest it takes
  constexpr int kTrimThreshold = 256 << 20;
  // Either setting alone turns off glibc's adjustment of both, and is slower than neither.
  const bool mmap_set = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
  const bool trim_set = mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
  return mmap_set && trim_set;
}

}  // namespace bench
