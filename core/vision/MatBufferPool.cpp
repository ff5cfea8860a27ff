#include "core/vision/MatBufferPool.h"

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <list>
#include <mutex>
#include <opencv2/core.hpp>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/asan_interface.h>
#define RETRACE_POISON(p, n) ASAN_POISON_MEMORY_REGION((p), (n))
#define RETRACE_UNPOISON(p, n) ASAN_UNPOISON_MEMORY_REGION((p), (n))
#else
#define RETRACE_POISON(p, n) ((void)(p), (void)(n))
#define RETRACE_UNPOISON(p, n) ((void)(p), (void)(n))
#endif

namespace retrace::vision {

namespace {

constexpr std::size_t kAutoStep = 0x7fffffff;  // CV_AUTOSTEP of OpenCV's C API (types_c.h)

struct Block {
  void* data;
  std::size_t bytes;
};

// OpenCV's own StdMatAllocator (modules/core/src/matrix.cpp), with large buffers taken from and
// given back to a list of kept blocks, the most recently released first.
class PooledMatAllocator final : public cv::MatAllocator {
 public:
  cv::UMatData* allocate(int dims, const int* sizes, int type, void* data0, std::size_t* step,
                         cv::AccessFlag, cv::UMatUsageFlags) const override {
    std::size_t total = CV_ELEM_SIZE(type);
    for (int i = dims - 1; i >= 0; --i) {
      if (step) {
        if (data0 && step[i] != kAutoStep) {
          CV_Assert(total <= step[i]);
          total = step[i];
        } else {
          step[i] = total;
        }
      }
      total *= std::size_t(sizes[i]);
    }
    void* data = data0;
    if (!data) data = total >= kMatBufferPoolMinBytes ? take(total) : cv::fastMalloc(total);
    auto* u = new cv::UMatData(this);
    u->data = u->origdata = static_cast<uchar*>(data);
    u->size = total;
    if (data0) u->flags |= cv::UMatData::USER_ALLOCATED;
    return u;
  }

  bool allocate(cv::UMatData* u, cv::AccessFlag, cv::UMatUsageFlags) const override {
    return u != nullptr;
  }

  void deallocate(cv::UMatData* u) const override {
    if (!u) return;
    CV_Assert(u->urefcount == 0);
    CV_Assert(u->refcount == 0);
    if (!(u->flags & cv::UMatData::USER_ALLOCATED)) {
      if (u->size >= kMatBufferPoolMinBytes) {
        give(u->origdata, u->size);
      } else {
        cv::fastFree(u->origdata);
      }
      u->origdata = nullptr;
    }
    delete u;
  }

  MatBufferPoolStats stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
  }

 private:
  void* take(std::size_t bytes) const {
    {
      std::lock_guard lock(mutex_);
      for (auto it = kept_.begin(); it != kept_.end(); ++it) {
        if (it->bytes != bytes) continue;
        void* data = it->data;
        kept_.erase(it);
        stats_.keptBytes -= bytes;
        ++stats_.reused;
        RETRACE_UNPOISON(data, bytes);
        return data;
      }
      ++stats_.allocated;
    }
    return cv::fastMalloc(bytes);
  }

  void give(void* data, std::size_t bytes) const {
    if (bytes > kMatBufferPoolCapacityBytes) {
      cv::fastFree(data);
      return;
    }
    std::list<Block> evicted;
    {
      std::lock_guard lock(mutex_);
      while (stats_.keptBytes + bytes > kMatBufferPoolCapacityBytes && !kept_.empty()) {
        stats_.keptBytes -= kept_.back().bytes;
        ++stats_.evicted;
        evicted.splice(evicted.begin(), kept_, std::prev(kept_.end()));
      }
      RETRACE_POISON(data, bytes);
      kept_.push_front(Block{data, bytes});
      stats_.keptBytes += bytes;
    }
    for (const Block& b : evicted) {
      RETRACE_UNPOISON(b.data, b.bytes);
      cv::fastFree(b.data);
    }
  }

  mutable std::mutex mutex_;
  mutable std::list<Block> kept_;
  mutable MatBufferPoolStats stats_;
};

PooledMatAllocator* pool() {
  // Never destroyed: Mats may be released after main() returns.
  static PooledMatAllocator* const instance = new PooledMatAllocator;
  return instance;
}

std::once_flag installed;
std::atomic<bool> isInstalled{false};

}  // namespace

void installMatBufferPool() {
  std::call_once(installed, [] {
    // For measuring what the pool saves (docs/benchmarks.md): RETRACE_MAT_BUFFER_POOL=off.
    if (const char* v = std::getenv("RETRACE_MAT_BUFFER_POOL"); v && std::strcmp(v, "off") == 0)
      return;
    cv::Mat::setDefaultAllocator(pool());
    isInstalled = true;
  });
}

MatBufferPoolStats matBufferPoolStats() {
  if (!isInstalled) return {};
  return pool()->stats();
}

}  // namespace retrace::vision
