#include "core/homing/LocalMinimumDetector.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace retrace::homing {

LocalMinimumDetector::LocalMinimumDetector(Settings settings) : settings_(settings) { reset(); }

void LocalMinimumDetector::reset() {
  window_.clear();
  minimum_ = std::numeric_limits<double>::infinity();
  smoothed_ = 0.0;
  sinceMinimum_ = 0;
  risen_ = 0;
}

bool LocalMinimumDetector::add(double value) {
  window_.push_back(value);
  while (int(window_.size()) > std::max(1, settings_.medianWindow)) window_.pop_front();
  std::vector<double> sorted(window_.begin(), window_.end());
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  smoothed_ = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);

  if (smoothed_ < minimum_) {
    minimum_ = smoothed_;
    sinceMinimum_ = 0;
    risen_ = 0;
    return false;
  }
  ++sinceMinimum_;
  const double margin = std::max(settings_.rise, settings_.riseFraction * minimum_);
  if (minimum_ < settings_.threshold && smoothed_ > minimum_ + margin) {
    ++risen_;
  } else {
    risen_ = 0;
  }
  return risen_ >= std::max(1, settings_.confirmFrames);
}

}  // namespace retrace::homing
