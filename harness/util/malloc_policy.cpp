#include "util/malloc_policy.h"

#include <malloc.h>

namespace sheen {

void keep_freed_heap_for_reuse() {
  // M_MMAP_THRESHOLD first: setting either value disables glibc's dynamic
  // adjustment of both, and without a fixed mmap threshold every large block
  // would be mmapped (and faulted in) anew.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

void few_heap_arenas() { mallopt(M_ARENA_MAX, 2); }

}  // namespace sheen
