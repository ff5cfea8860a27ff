#pragma once

#include "core/Pose.h"
#include "core/teach/ReferenceSelector.h"
#include "hardware/sim/World.h"

namespace retrace::sim {

/// How the scripted operator drives while teaching.
struct ScriptedOperatorSettings {
  double speed_mps = 0.1;         ///< teaching speed (the paper: 10 cm/s)
  double turn_dps = 4.0;          ///< teaching turn rate (the paper: 4°/s)
  double steer_gain_per_s = 1.0;  ///< heading correction while driving, deg/s per deg
  double position_tolerance_m = 0.005;
  double heading_tolerance_deg = 0.2;
  double pause_s = 1.0;  ///< stands still this long at each waypoint before turning
};

/// What the operator does at one control step.
struct OperatorAction {
  double v_mps = 0.0;
  double w_dps = 0.0;
  teach::TeachMotion motion = teach::TeachMotion::Halted;
  bool markStop = false;  ///< arrived at a route waypoint to turn at: capture a stop waypoint
  bool finish = false;    ///< arrived at the last route waypoint: capture the final waypoint
  bool done = false;      ///< nothing more to do
};

/// A person teaching the world's route: drives each leg at the teaching speed, stops at each
/// route waypoint, turns on the spot towards the next at the teaching turn rate, and finishes at
/// the last one. It watches the robot's true pose, as a person watches the robot.
class ScriptedOperator {
 public:
  ScriptedOperator(RouteSpec route, ScriptedOperatorSettings settings = {});

  OperatorAction step(const Pose2D& truePose, double t_s);
  int nextWaypoint() const { return next_; }

 private:
  enum class Phase { Turn, Drive, Pause, Done };
  OperatorAction turnTowards(const Pose2D& pose, const Vec2& target, double t_s);

  RouteSpec route_;
  ScriptedOperatorSettings s_;
  Phase phase_ = Phase::Turn;
  int next_ = 0;
  double pauseUntil_s_ = 0.0;
  Vec2 legStart_;
};

}  // namespace retrace::sim
