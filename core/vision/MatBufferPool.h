#pragma once

#include <cstddef>

namespace retrace::vision {

/// OpenCV's SIFT builds its image pyramids anew for every frame (tens of MB at 640x480) and the
/// renderer allocates a frame's buffers each time. Every buffer of 128 KiB or more is mmap'ed by
/// the allocator and handed back to the kernel on release, so the next frame faults each page in
/// again: a third of a homing step in a Release build with glibc's defaults, and most of a test's
/// time under AddressSanitizer, whose allocator maps every large block afresh whatever the
/// settings (docs/benchmarks.md).
///
/// installMatBufferPool() makes OpenCV's default Mat allocator keep released pixel buffers of at
/// least kMatBufferPoolMinBytes, up to kMatBufferPoolCapacityBytes in all (the least recently
/// released go first), and hand one of exactly the requested size back out. Smaller buffers and
/// user-provided data are unchanged. Under AddressSanitizer a kept buffer is poisoned until it is
/// handed out again, so a use after release is still reported.
///
/// With the environment variable RETRACE_MAT_BUFFER_POOL=off it installs nothing (to measure
/// what it saves). Idempotent and thread-safe; the feature extractor and the renderer call it, so
/// every process that homes or renders (command line, window, tests) reuses buffers. The pool is
/// never destroyed: Mats may be released during static destruction.
void installMatBufferPool();

inline constexpr std::size_t kMatBufferPoolMinBytes = 128 * 1024;
inline constexpr std::size_t kMatBufferPoolCapacityBytes = 512u * 1024 * 1024;

struct MatBufferPoolStats {
  std::size_t reused = 0;     ///< large allocations served from the pool
  std::size_t allocated = 0;  ///< large allocations that needed new memory
  std::size_t keptBytes = 0;  ///< bytes held for reuse now
  std::size_t evicted = 0;    ///< buffers freed to stay within the capacity
};

/// The pool's counters since installation (all zero if it is not installed).
MatBufferPoolStats matBufferPoolStats();

}  // namespace retrace::vision
