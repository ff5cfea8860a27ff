#pragma once

#include <deque>

namespace retrace::homing {

/// Detects that a noisy, mostly decreasing signal has passed a local minimum below a threshold:
/// the running median of the last few values rejects single bad frames, and the minimum is
/// confirmed only when the signal has risen clearly above it for several consecutive frames, so
/// the first noisy dip does not trigger it.
class LocalMinimumDetector {
 public:
  struct Settings {
    double threshold = 4.0;  ///< the minimum must lie below this
    int medianWindow = 3;
    int confirmFrames = 3;
    double rise = 0.3;           ///< absolute rise above the minimum that counts
    double riseFraction = 0.15;  ///< relative rise (of the minimum) that counts, if larger
  };

  explicit LocalMinimumDetector(Settings settings);

  void reset();
  /// Adds one value; true once a local minimum below the threshold is confirmed.
  bool add(double value);

  double minimum() const { return minimum_; }
  /// Values added since the smoothed minimum was seen.
  int samplesSinceMinimum() const { return sinceMinimum_; }
  double smoothed() const { return smoothed_; }

 private:
  Settings settings_;
  std::deque<double> window_;
  double minimum_;
  double smoothed_ = 0.0;
  int sinceMinimum_ = 0;
  int risen_ = 0;
};

}  // namespace retrace::homing
