#pragma once

#include <QString>
#include <cstdint>
#include <optional>

#include "core/CameraModel.h"
#include "core/Pose.h"
#include "core/Twist.h"
#include "core/run/CameraPort.h"
#include "core/run/RobotPort.h"
#include "core/run/StepTiming.h"

namespace retrace::run {

/// What the camera delivered, on the rig's clock: for the status bar's frame rate and stalls.
struct CameraDelivery {
  double lastGrab_s = 0.0;   ///< the last time a frame was asked for
  double lastFrame_s = 0.0;  ///< the last time a new one came
  std::uint64_t frames = 0;  ///< new frames since the connection
};

/// The robot and camera a teach or replay run drives, with the time they live in: the one seam
/// between the runs (core/run) and the backends (hardware). The simulator (simulated time, ground
/// truth) is one implementation, real hardware (the wall clock, no ground truth) another; tests
/// add their own. Used from one thread.
class Rig {
 public:
  virtual ~Rig() = default;

  virtual RobotPort& robot() = 0;
  virtual const RobotPort& robot() const = 0;
  virtual CameraModel cameraModel() const = 0;
  /// The rig's clock: simulated seconds, or wall-clock seconds since the connection.
  virtual double time_s() const = 0;
  /// Lets time pass until t_s. The simulator integrates the world up to it; on real hardware time
  /// passes by itself and this returns at once (whoever steps the run paces it).
  virtual void advanceTo(double t_s) = 0;
  /// True for the simulator: time moves only in advanceTo().
  virtual bool simulated() const = 0;
  /// The robot's true pose where it is known (the simulator).
  virtual std::optional<Pose2D> groundTruth() const { return std::nullopt; }
  /// Collisions with the world so far (0 on real hardware: its bumper is a fault).
  virtual int collisionCount() const { return 0; }
  /// The world file of a simulation; empty on real hardware.
  virtual QString worldPath() const { return {}; }
  /// True when the camera has delivered nothing for longer than its watchdog allows (a live
  /// camera on real hardware); a run stops the robot until frames come again.
  virtual bool cameraStalled() const { return false; }
  /// The base's measured motion: the simulator's actual twist, a real robot's wheel speeds.
  virtual Twist measuredTwist() const;
  /// Puts the robot at `pose` at rest, with its odometry there too, where that is possible (the
  /// simulator); a real robot stays where it stands. False with *error when the camera could not
  /// be mounted again.
  virtual bool placeRobot(const Pose2D& pose, QString* error);

  /// The newest frame (nothing when the camera has no new one), counted in delivery(): a frozen
  /// camera that hands out its last frame again delivers nothing new.
  std::optional<Frame> grab();
  /// Sends a command now, and remembers it (commanded()).
  void command(double v_mps, double w_dps);
  void command(const Twist& twist) { command(twist.v_mps, twist.w_dps); }
  const Twist& commanded() const { return commanded_; }
  /// True when the base is not moving (measuredTwist() below 0.1 mm/s and 0.001 °/s).
  bool atRest() const;
  const CameraDelivery& delivery() const { return delivery_; }
  /// Starts the delivery count afresh (a new connection).
  void startCounting();

 protected:
  Rig() = default;
  /// The camera's newest frame (grab() counts it).
  virtual std::optional<Frame> grabFrame() = 0;
  /// Forgets the last command (the robot was put somewhere else at rest).
  void clearCommanded() { commanded_ = {}; }

 private:
  Twist commanded_;
  CameraDelivery delivery_;
  std::optional<std::uint64_t> lastSeq_;
  double lastFrameStamp_s_ = 0.0;
};

/// Completes a control step that began at t0_s: waits the processing latency, sends `command`
/// when given, and lets the rig's time run to the end of the period (on real hardware the command
/// goes out at once and the caller paces the periods). The teach and replay runs' one way of
/// ending a step.
void finishStep(Rig& rig, const StepTiming& timing, double t0_s,
                const std::optional<Twist>& command);

}  // namespace retrace::run
