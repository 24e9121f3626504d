#include "cli/heap.hpp"

#include <malloc.h>

namespace iceplan {

void keep_large_allocations_on_the_heap() {
  constexpr int kOneGiB = 1 << 30;
  mallopt(M_MMAP_THRESHOLD, kOneGiB);
  mallopt(M_TRIM_THRESHOLD, kOneGiB);
  mallopt(M_TOP_PAD, 64 << 20);
}

}  // namespace iceplan
