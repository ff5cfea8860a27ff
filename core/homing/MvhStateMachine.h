#pragma once

#include <vector>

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
  const char* reason = "";  ///< why the replay is lost or stopped; empty otherwise
};

/// Multi-waypoint visual homing as the paper's Fig. 5: search (rotate in steps until the target
/// matches), approach (drive along φ at a speed proportional to mean |Δv| until its local
/// minimum), and at the last waypoint align the heading on mean |Δu|. Pure decisions on motion
/// estimates; no images, no time source of its own.
class MvhStateMachine {
 public:
  /// `searchDirections[i]` is +1 to search waypoint i turning right, -1 turning left (e.g. the
  /// sign of the taught turn there); missing entries mean +1.
  MvhStateMachine(const MvhParameters& parameters, double pixelScale, int waypointCount,
                  std::vector<int> searchDirections = {});

  /// Decides the command for the frame taken at t_s, given its estimate against the current
  /// target waypoint's reference image.
  HomingDecision step(double t_s, const vision::MotionEstimate& estimate);

  /// Operator stop: the machine stays stopped and commands zero.
  void stop();

  HomingState state() const { return state_; }
  int target() const { return target_; }
  int waypointCount() const { return waypointCount_; }
  const MvhParameters& parameters() const { return p_; }

 private:
  enum class SearchPhase { Evaluate, Rotate, Settle };

  void enterSearch(double t_s, bool afterLoss);
  void enterApproach();
  void enterAlign(const vision::MotionEstimate& estimate);
  HomingDecision searchStep(double t_s, const vision::MotionEstimate& e);
  HomingDecision approachStep(double t_s, const vision::MotionEstimate& e);
  HomingDecision alignStep(double t_s, const vision::MotionEstimate& e);
  HomingDecision decision(DriveCommand command, const char* reason = "") const;
  LocalMinimumDetector::Settings minimumSettings(double threshold_px) const;
  LocalMinimumDetector::Settings alignmentSettings() const;
  double approachSignal(const vision::MotionEstimate& e) const;
  double dvSignal(const vision::MotionEstimate& e) const;
  int searchDirection() const;

  MvhParameters p_;
  double scale_;
  int waypointCount_;
  std::vector<int> searchDirections_;

  HomingState state_ = HomingState::Search;
  int target_ = 0;

  // Search.
  SearchPhase searchPhase_ = SearchPhase::Evaluate;
  double phaseUntil_s_ = 0.0;
  double searchTurned_deg_ = 0.0;

  // Approach.
  LocalMinimumDetector arrival_;
  bool moving_ = false;
  double lastGood_s_ = 0.0;
  double lastPhiHeld_deg_ = 0.0;

  // Align.
  LocalMinimumDetector alignment_;
  int alignDirection_ = 1;
  double alignTurned_deg_ = 0.0;
  double lastStep_s_ = -1.0;
};

}  // namespace retrace::homing
