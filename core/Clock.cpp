#include "core/Clock.h"

#include <chrono>

namespace retrace {

namespace {
long long monotonicNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

WallClock::WallClock() : start_ns_(monotonicNs()) {}

double WallClock::now_s() const { return double(monotonicNs() - start_ns_) * 1e-9; }

}  // namespace retrace
