#pragma once

#include <QString>
#include <cstdint>
#include <deque>
#include <vector>

#include "hardware/Robot.h"
#include "hardware/sim/Kinematics.h"
#include "hardware/sim/World.h"

namespace retrace {
class Clock;
}

namespace retrace::sim {

struct Contact;

/// Settings of the simulated base that the world file does not describe.
struct SimRobotSettings {
  double wheel_base_m = 0.3;        ///< differential-drive track, used when a wheel stalls
  std::uint64_t odometry_seed = 1;  ///< seeds the odometry noise
  double max_substep_s = 0.005;     ///< longest integration sub-step
  QString uri = QStringLiteral("sim:");
};

/// The simulated robot: a unicycle driven by Robot::command() with the world's speed,
/// acceleration and turn limits, actuation latency and command watchdog, an exact ground-truth
/// pose, noisy odometry beside it, collisions with the world and injectable failures.
///
/// It does not own time. Commands are stamped with `clock.now_s()` and take effect latency_s
/// later; advanceTo(t) integrates from the last integrated time to t in sub-steps of at most
/// max_substep_s, split at every event (a command taking effect, the watchdog, the end of an
/// acceleration ramp), so speeds are piecewise linear and each sub-step is integrated exactly.
///
/// - Acceleration: v and w each ramp toward their target at max_accel_mps2 / max_turn_accel_dps2
///   (<= 0: no limit), braking included.
/// - Watchdog: the robot's own; it counts from when the last command took effect and, after
///   watchdog_s (<= 0: off), sets the targets to zero (the robot then brakes at its limits).
/// - Odometry: each increment of distance ds and heading dh gets Gaussian noise with variance
///   sigma^2 * |ds| * 1 m and sigma^2 * |dh| * 1 rad (sigma = RobotSpec::odometry_noise), so the
///   error does not depend on the sub-step: after 1 m its standard deviation is sigma * 1 m.
/// - Collision: the footprint is a circle of radius_m. On contact the robot stops at the last
///   collision-free pose of the sub-step (found by bisection), the fault is Collision and
///   faultRaised names the obstacle once. Until clearFault() or a motion away from the contact
///   (which clears the fault), translation toward the obstacle is refused; turning is allowed.
/// - Emergency stop: zero speed at once, the queue dropped, commands ignored until cleared.
class SimRobot final : public hw::Robot {
  Q_OBJECT

 public:
  /// `world` and `clock` must outlive the robot. It starts at the world's route start, if any.
  SimRobot(const World& world, const Clock& clock, SimRobotSettings settings = {},
           QObject* parent = nullptr);
  ~SimRobot() override;

  QString uri() const override { return settings_.uri; }
  bool open(QString* error) override;
  void close() override;
  void command(double v_mps, double w_dps) override;
  void emergencyStop() override;
  void clearEmergencyStop() override;
  hw::OdometrySample odometry() const override;
  hw::RobotStatus status() const override;

  /// Integrates the motion up to t_s (nothing when t_s is not later than time_s()).
  void advanceTo(double t_s);
  /// Integrates up to the clock's present time.
  void advance();
  /// The time up to which the motion is integrated.
  double time_s() const { return t_s_; }

  Pose2D groundTruth() const { return truth_; }
  /// The speed and turn rate the base really makes (after limits, latency and a stalled wheel).
  Twist actualTwist() const;
  int collisionCount() const { return collisions_; }
  /// Clears a collision fault (the robot stays where it is).
  void clearFault();

  /// Teleports the robot (ground truth and odometry) and stops it; pending commands are dropped
  /// and a collision fault is cleared.
  void setPose(const Pose2D& pose);
  /// Restarts odometry at `pose` without moving the robot.
  void resetOdometry(const Pose2D& pose);

  /// Failure injection: a wheel that does not turn (Wheel::None repairs it).
  void setStalledWheel(Wheel wheel);
  Wheel stalledWheel() const { return stalled_; }
  /// Failure injection: a lost link ignores commands and reports connected=false; the watchdog
  /// then stops the robot.
  void setLinkLost(bool lost);
  bool linkLost() const { return linkLost_; }

  const SimRobotSettings& settings() const { return settings_; }
  void setWheelBase(double wheel_base_m) { settings_.wheel_base_m = wheel_base_m; }
  void setOdometrySeed(std::uint64_t seed);

 private:
  struct PendingCommand {
    double t_effective_s;
    Twist twist;
  };
  struct PendingFault {
    hw::RobotFault fault;
    QString message;
  };

  double substepEnd(double t_target_s) const;
  void applyDueEvents();
  /// Moves by (ds, dh) ending at t1; false when the translation was refused or hit something.
  bool moveBy(double ds_m, double dh_deg, double t1_s);
  void collide(const Contact& contact);
  void updateOdometry(double ds_m, double dh_deg);
  void stopNow();
  void raise(hw::RobotFault fault, const QString& message);
  void flushSignals();

  const World& world_;
  const Clock& clock_;
  SimRobotSettings settings_;

  double t_s_ = 0.0;
  Pose2D truth_;
  Pose2D odom_;
  Twist current_;  ///< ramped unicycle speeds (before a stalled wheel)
  Twist target_;
  std::deque<PendingCommand> queue_;
  bool watchdogArmed_ = false;
  double watchdogDeadline_s_ = 0.0;
  Twist lastMotion_;  ///< mean speeds of the last sub-step, as measured

  bool open_ = false;
  bool linkLost_ = false;
  bool estop_ = false;
  Wheel stalled_ = Wheel::None;
  hw::RobotFault fault_ = hw::RobotFault::None;
  QString faultMessage_;
  double contactNormalX_ = 0.0;  ///< unit vector from the obstacle to the robot
  double contactNormalZ_ = 0.0;
  int collisions_ = 0;
  int faultObstacleKind_ = -1;
  int faultObstacleIndex_ = -1;

  SeededGaussian noise_;
  bool loggedSpeedClamp_ = false;
  bool loggedTurnClamp_ = false;
  bool loggedNotOpen_ = false;
  bool loggedEstopIgnore_ = false;

  bool statusDirty_ = false;
  std::vector<PendingFault> pendingFaults_;
};

}  // namespace retrace::sim
