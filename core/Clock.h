#pragma once

namespace retrace {

/// A source of time in seconds. Injected everywhere time matters, so that tests and headless runs
/// use simulated time and never the wall clock.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_s() const = 0;
};

/// Simulated time: starts at zero and moves only when advanced.
class SimulatedClock final : public Clock {
 public:
  double now_s() const override { return now_s_; }
  void advance(double dt_s) { now_s_ += dt_s; }
  void set(double t_s) { now_s_ = t_s; }

 private:
  double now_s_ = 0.0;
};

/// Wall-clock (monotonic) time since construction, for the GUI's real-time mode.
class WallClock final : public Clock {
 public:
  WallClock();
  double now_s() const override;

 private:
  long long start_ns_;
};

}  // namespace retrace
