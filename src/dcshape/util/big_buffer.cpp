#include "dcshape/util/big_buffer.h"

#include <climits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace dcshape {

void reuse_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);               // large blocks come from the heap, and go back to it
  mallopt(M_TRIM_THRESHOLD, INT_MAX);   // the heap's free top is kept, not returned
#endif
}

}  // namespace dcshape
