// The allocator's settings for pilsim's processes (issue 16). Each rendered frame, sensor
// image and detector temporary is a megabyte or more; with glibc's defaults such blocks are
// mapped and unmapped each time (and the heap trimmed between frames), so every frame paid
// for fresh zeroed pages: in a profile of the default run the kernel's page faults took ~9 %
// of the time, and the run took 6.2-7.2 s instead of 4.9-5.0 s (docs/performance.md). Kept
// mapped, the blocks are reused; the peak memory stays the same (~228 MB).
#pragma once

#include <malloc.h>

namespace app {

inline void tune_allocator() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // blocks below 32 MB (its most) come from the heap
  mallopt(M_TRIM_THRESHOLD, 512 << 20);  // and the heap is not given back between frames
}

}  // namespace app
