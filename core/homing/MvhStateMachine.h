#pragma once

#include <deque>
#include <optional>
#include <vector>

#include "core/Pose.h"

#include "core/homing/LocalMinimumDetector.h"
#include "core/homing/MvhParameters.h"
#include "core/homing/Telemetry.h"
#include "core/vision/MotionEstimate.h"

namespace retrace::homing {

/// A unicycle command: forward speed and turn rate (w_dps > 0 turns right).
struct DriveCommand {
  double v_mps = 0.0;
  double w_dps = 0.0;
};

/// What the state machine decided for one frame.
struct HomingDecision {
  DriveCommand command;
  HomingState state = HomingState::Search;
  int waypoint = 0;      ///< target after this step
  bool arrived = false;  ///< this step detected the arrival at the previous target
  int arrivedWaypoint = -1;
  /// This step ended the backtrack at this stop waypoint (MvhParameters::stop_backtrack): the
  /// robot stands where it will turn, which is where the waypoint is measured.
  int settledWaypoint = -1;
  const char* reason = "";  ///< why the replay is lost or stopped; empty otherwise
  double signal_px = -1.0;  ///< the arrival (or alignment) signal of this frame; < 0 if none
};

/// What the state machine knows of the taught route besides the images.
struct MvhRouteHints {
  /// +1 to search waypoint i turning right, -1 turning left (e.g. the sign of the taught turn
  /// there); missing entries mean +1.
  std::vector<int> searchDirections;
  /// Taught distance from waypoint i-1 to waypoint i, metres (entry 0 unused); missing or
  /// non-positive entries mean unknown.
  std::vector<double> legLengths_m;
  /// True for waypoint i when the taught route stops there to turn (a stop waypoint); missing
  /// entries mean false.
  std::vector<bool> stops;
  /// The taught odometry pose of each waypoint; empty: unknown (the fallbacks on the taught
  /// odometry are then off).
  std::vector<Pose2D> taughtPoses;
  /// Where the teaching run started, in the taught poses' frame; none: unknown. The replay
  /// starts there, so it places the taught poses in the replay's odometry until the first
  /// waypoint is reached.
  std::optional<Pose2D> taughtStart;
  /// True for waypoint i when its reference image has fewer than odometry_poor_features
  /// features; missing entries mean false.
  std::vector<bool> poorViews;
};

/// What the robot's odometry says at a frame, for the fallbacks on the taught odometry.
struct OdometryInput {
  Pose2D pose;
  /// The current target's reference heading in the odometry's frame (homing::YawTracker), when
  /// the frames have measured it.
  std::optional<double> targetHeading_deg;
};

/// Multi-waypoint visual homing as the paper's Fig. 5: search (rotate in steps until the target
/// matches), approach (drive along φ at a speed proportional to mean |Δv| until its local
/// minimum), and at the last waypoint align the heading on mean |Δu|. Pure decisions on motion
/// estimates; no images, no time source of its own.
class MvhStateMachine {
 public:
  MvhStateMachine(const MvhParameters& parameters, double pixelScale, int waypointCount,
                  MvhRouteHints hints = {});

  /// Decides the command for the frame taken at t_s, given its estimate against the current
  /// target waypoint's reference image and, when known, the robot's odometry then.
  HomingDecision step(double t_s, const vision::MotionEstimate& estimate,
                      const std::optional<OdometryInput>& odometry = std::nullopt);

  /// Operator stop: the machine stays stopped and commands zero.
  void stop();

  HomingState state() const { return state_; }
  int target() const { return target_; }
  int waypointCount() const { return waypointCount_; }
  const MvhParameters& parameters() const { return p_; }

 private:
  enum class SearchPhase { Evaluate, Rotate, Settle, ReturnToBest, Window };
  enum class DrivePhase { Turn, Drive, Reverse, Align };
  enum class AlignPhase { Backtrack, Rotate, TurnBack };
  struct StepMotion {
    double moved_m = 0.0;     ///< v·dt of the step
    double turned_deg = 0.0;  ///< w·dt of the step
  };

  void enterSearch(double t_s, bool afterLoss);
  void enterApproach();
  void enterAlign(const vision::MotionEstimate& estimate, double backtrack_m);
  HomingDecision searchStep(double t_s, const vision::MotionEstimate& e);
  HomingDecision approachStep(double t_s, const vision::MotionEstimate& e);
  /// No usable view of the target for lostFor_s: finish the leg on odometry when it is near,
  /// else stop, and search after lost_after_s.
  HomingDecision viewLost(double t_s, const vision::MotionEstimate& e, double lostFor_s);
  HomingDecision alignStep(double t_s, const vision::MotionEstimate& e);
  HomingDecision odometryStep(double t_s, const vision::MotionEstimate& e);
  HomingDecision recoverStep(double t_s, const vision::MotionEstimate& e);
  /// After an arrival (or at a loss): the next target is reached on odometry when its view is
  /// poor, else searched for, first around its taught heading.
  void beginTarget(double t_s, bool afterLoss);
  /// The arrival at the target: the decision, and the switch to the next target or alignment.
  HomingDecision arrive(double t_s, const vision::MotionEstimate& e, double overshoot_m);
  /// Where waypoint i's taught pose lies in the odometry's frame; none when unknown.
  std::optional<Pose2D> predicted(int i) const;
  /// Waypoint i reached by sight at the current odometry: it places the taught poses from here
  /// on.
  void anchorAt(int i, const vision::MotionEstimate& e);
  bool poorView(int i) const;
  /// Drives to goal_ on odometry (state Odometry); `alignOnly` turns to its heading in place.
  void enterOdometry(const Pose2D& goal, bool alignOnly);
  /// Whether a failed search may go back to the last match instead; enters Recover if so.
  bool tryRecover();
  HomingDecision decision(DriveCommand command, const char* reason = "") const;
  LocalMinimumDetector::Settings minimumSettings(double threshold_px) const;
  LocalMinimumDetector::Settings alignmentSettings() const;
  double approachSignal(const vision::MotionEstimate& e) const;
  double dvSignal(const vision::MotionEstimate& e) const;
  int searchDirection() const;
  /// The steering bearing: the median of the recent bearings relative to the reference heading
  /// plus the current yaw; `fresh` adds this frame's φ to the median first.
  double steeringBearing(double phi_deg, double yaw_deg, bool fresh);
  /// The target's predicted pose in the robot's frame (x right, z ahead) where the taught
  /// odometry is reliable: placed at most odometry_max_m from it (blind driving included).
  std::optional<Pose2D> reliablePrediction() const;
  /// The target's predicted pose in the robot's frame, however far from its anchor.
  std::optional<Pose2D> targetInRobotFrame() const;
  /// The target's predicted pose (odometry frame) when the robot may drive there blind: it lies
  /// within odometry_max_m, counting what was driven blind since the last waypoint seen.
  std::optional<Pose2D> reachableTarget() const;
  bool arrivalGateOpen() const;
  /// What the commands did since the frame of the detector's smoothed minimum.
  StepMotion motionSinceMinimum(const LocalMinimumDetector& detector, int medianWindow) const;

  MvhParameters p_;
  double scale_;
  int waypointCount_;
  MvhRouteHints hints_;

  HomingState state_ = HomingState::Search;
  int target_ = 0;

  // Search.
  SearchPhase searchPhase_ = SearchPhase::Evaluate;
  double phaseUntil_s_ = 0.0;
  double searchTurned_deg_ = 0.0;
  double searchAngle_deg_ = 0.0;  ///< turned since the search began (dead-reckoned), signed
  int bestInliers_ = 0;           ///< best view short of a match, and where it was
  double bestAngle_deg_ = 0.0;
  bool returnedToBest_ = false;
  bool returnUsed_ = false;         ///< the return to the best view was tried for this waypoint
  double searchBacktrack_m_ = 0.0;  ///< left to back up before searching (stop_backtrack)
  int searchesAfterLoss_ = 0;       ///< for this waypoint
  std::vector<double> window_deg_;  ///< odometry headings left to look at (search_taught_heading)
  double windowGoal_deg_ = 0.0;     ///< the heading turned to now
  double bestHeading_deg_ = 0.0;    ///< the odometry heading of the best view in the window
  bool windowBest_ = false;         ///< the window's best view is being returned to
  bool inWindow_ = false;           ///< the look that is settling is one of the window's

  // The taught odometry (issue 17): one taught pose and where it lies in the odometry's frame.
  std::optional<OdometryInput> odo_;  ///< this frame's
  bool frameKnown_ = false;
  Pose2D anchorTaught_, anchorOdom_;
  double blind_m_ = 0.0;  ///< driven on odometry since the last waypoint reached by sight
  Pose2D goal_;           ///< Odometry and Recover: where to go, in the odometry's frame
  DrivePhase drivePhase_ = DrivePhase::Drive;
  double settleUntil_s_ = -1.0;
  std::optional<Pose2D> lastMatch_;  ///< odometry pose of the last frame that matched the target
  bool recoverUsed_ = false;         ///< for this waypoint

  // Approach.
  LocalMinimumDetector arrival_;
  bool moving_ = false;
  double lastGood_s_ = 0.0;
  double lastFresh_s_ = 0.0;             ///< the last frame with a usable bearing
  std::deque<double> bearings_deg_;      ///< φ − yaw of the recent usable frames
  std::deque<StepMotion> recentMotion_;  ///< what the recent commands did, newest last
  double travelled_m_ = 0.0;             ///< since the arrival at the previous waypoint
  int behindFrames_ = 0;                 ///< consecutive frames with the target behind
  bool gateWasOpen_ = false;
  DriveCommand lastCommand_;

  // Align.
  AlignPhase alignPhase_ = AlignPhase::Rotate;
  double backtrackLeft_m_ = 0.0;
  double turnBackLeft_deg_ = 0.0;
  LocalMinimumDetector alignment_;
  int alignDirection_ = 1;
  double alignTurned_deg_ = 0.0;
  double lastStep_s_ = -1.0;
};

}  // namespace retrace::homing
