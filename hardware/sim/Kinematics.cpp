#include "hardware/sim/Kinematics.h"

#include <cmath>
#include <numbers>

namespace retrace::sim {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}  // namespace

Pose2D integrateArc(const Pose2D& pose, double ds_m, double dheading_deg) {
  // The chord of an arc of length ds turning by a is ds * sin(a/2) / (a/2) and points along the
  // mean heading h + a/2; this form is exact and stays well-conditioned for a -> 0.
  const double half = 0.5 * dheading_deg * kDegToRad;
  const double sinc = std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  const double chord = ds_m * sinc;
  const double mid = pose.heading_deg * kDegToRad + half;
  return Pose2D{pose.x_m + chord * std::sin(mid), pose.z_m + chord * std::cos(mid),
                wrapDeg(pose.heading_deg + dheading_deg)};
}

double rampToward(double current, double target, double max_rate, double dt_s) {
  if (max_rate <= 0.0) return target;
  const double step = max_rate * dt_s;
  // A relative tolerance lets a sub-step that ends exactly at the ramp's end land on the target.
  if (std::abs(target - current) <= step * (1.0 + 1e-9)) return target;
  return current + (target > current ? step : -step);
}

double rampDuration(double current, double target, double max_rate) {
  if (max_rate <= 0.0) return 0.0;
  return std::abs(target - current) / max_rate;
}

Twist stalledWheelMotion(const Twist& twist, Wheel stalled, double wheel_base_m) {
  if (stalled == Wheel::None || wheel_base_m <= 0.0) return twist;
  const double w_rps = twist.w_dps * kDegToRad;
  double left = twist.v_mps + w_rps * wheel_base_m / 2.0;
  double right = twist.v_mps - w_rps * wheel_base_m / 2.0;
  (stalled == Wheel::Left ? left : right) = 0.0;
  return Twist{(left + right) / 2.0, (left - right) / wheel_base_m / kDegToRad};
}

void SeededGaussian::pair(double* a, double* b) {
  const double u1 = 1.0 - uniform();  // (0, 1]: log() stays finite
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  *a = r * std::cos(2.0 * std::numbers::pi * u2);
  *b = r * std::sin(2.0 * std::numbers::pi * u2);
}

double SeededGaussian::uniform() { return double(engine_() >> 11) * 0x1.0p-53; }

}  // namespace retrace::sim
