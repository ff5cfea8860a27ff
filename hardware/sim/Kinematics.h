#pragma once

#include <cstdint>
#include <random>

#include "core/Pose.h"
#include "core/Twist.h"

/// Exact kinematics of a unicycle / differential-drive base, shared by the simulated robot and the
/// serial firmware emulators.
namespace retrace::sim {

/// Moves `pose` along an arc of length ds_m (negative: backwards) while the heading changes by
/// dheading_deg (> 0 turns right). Exact for constant curvature; ds = 0 is a turn in place.
Pose2D integrateArc(const Pose2D& pose, double ds_m, double dheading_deg);

/// `current` moved toward `target` by at most max_rate * dt_s; max_rate <= 0 means no limit.
double rampToward(double current, double target, double max_rate, double dt_s);

/// Time `current` needs to reach `target` at max_rate (0 when no limit or already there).
double rampDuration(double current, double target, double max_rate);

enum class Wheel { None, Left, Right };

/// A unicycle command in the units of Robot::command() (core/Twist.h).
using Twist = retrace::Twist;

/// The motion a differential drive with wheel base `wheel_base_m` makes for `twist` when `stalled`
/// does not turn: the other wheel keeps its speed, so the base curves around the stalled wheel.
/// With w > 0 turning right, the left wheel runs at v + w*b/2 and the right one at v - w*b/2.
Twist stalledWheelMotion(const Twist& twist, Wheel stalled, double wheel_base_m);

/// Seeded, portable Gaussian noise (mt19937_64 with Box-Muller): the same seed gives the same
/// numbers on every platform and standard library.
class SeededGaussian {
 public:
  explicit SeededGaussian(std::uint64_t seed = 1) : engine_(seed) {}
  void reseed(std::uint64_t seed) { engine_.seed(seed); }
  /// Two independent standard normal numbers.
  void pair(double* a, double* b);
  /// Uniform in [0, 1).
  double uniform();

 private:
  std::mt19937_64 engine_;
};

}  // namespace retrace::sim
