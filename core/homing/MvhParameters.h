#pragma once

namespace retrace::homing {

/// Which displacement decides the arrival at a waypoint.
enum class ArrivalSignal {
  MeanAbsDv,   ///< mean |v - v'|: MVH, the paper's method
  MeanAbsDuv,  ///< mean sqrt(Δu² + Δv²): the paper's ablation (Table II, "proposed trajectory")
};

/// Every parameter of multi-waypoint visual homing, with the paper's values as defaults.
/// Pixel values are stated at the paper's camera (320×240, fx = 265.2 px) and are multiplied by
/// pixelScale = fx / reference_fx_px of the camera in use, so a 640×480 camera behaves the same.
struct MvhParameters {
  double reference_fx_px = 265.2;  ///< focal length at which the pixel values below are stated

  // State 1: search by rotating in fixed steps.
  int search_min_matches = 20;    ///< paper: "at least 20 matched SIFT features"
  double search_step_deg = 20.0;  ///< rotation between two looks; must be < HFOV (62.2°)
  double search_turn_dps = 30.0;  ///< turn rate while stepping
  double search_settle_s = 0.2;   ///< wait after each step before judging a frame
  /// 1: after a full turn without a match, turn back to the view that had the most inliers
  /// (at least geometry_min_matches) and approach from there if it still holds; only then lost.
  /// 0: lost after the full turn, as the paper.
  int search_return_to_best = 1;

  // State 2: approach along φ.
  int geometry_min_matches = 8;         ///< paper: 8 matches suffice for the epipolar geometry
  double speed_gain_mps_per_px = 0.03;  ///< v = gain · mean |Δv| (paper: v ∝ mean |Δv|)
  double max_speed_mps = 0.5;           ///< cap (the replay's maximal speed)
  double min_speed_mps = 0.03;          ///< floor, so the robot never stalls short of a waypoint
  double steer_gain_per_s = 1.0;        ///< w_dps = gain · φ_deg
  double max_steer_dps = 30.0;
  /// A forward camera sees a waypoint ahead: |φ| beyond this is a bad estimate; hold the heading.
  double max_steer_phi_deg = 60.0;
  double turn_in_place_deg = 12.0;  ///< |φ| beyond this at the start: turn before driving
  /// Frames in the running median of the waypoint's bearing relative to the reference heading
  /// (φ − yaw), which rejects single bad φ estimates; the robot steers on that median plus the
  /// current yaw, so a held bearing stays right while the robot turns. 1: raw φ, as the paper.
  int steer_median_window = 5;
  /// Below this mean |Δv| the baseline is too short for a reliable φ: hold the heading.
  double hold_heading_dv_px = 5.0;
  double arrival_dv_px = 4.0;  ///< paper: local minimum of mean |Δv| below 4 px
  /// Arrival on passing: this many consecutive frames (unknown φ neither counts nor breaks the
  /// run) whose valid φ puts the target more than arrival_passed_phi_deg off the heading, i.e.
  /// behind, once the arrival gate is open: the robot has passed the waypoint, whether or not
  /// the detector has confirmed the minimum of Δv yet (near a waypoint of a camera that sees
  /// the floor close by, Δv dips for a frame or two and its median's minimum is confirmed
  /// 10 cm late). 0: the minimum of Δv alone, as the paper.
  int arrival_passed_frames = 3;
  double arrival_passed_phi_deg = 120.0;
  ArrivalSignal arrival_signal = ArrivalSignal::MeanAbsDv;
  /// After an arrival, the next arrival needs at least this fraction of the taught distance
  /// between the two waypoints driven (dead-reckoned from the commanded speeds), so that a noisy
  /// dip right after the switch is not taken for the next waypoint. 0: off, as the paper.
  double arrival_min_travel_fraction = 0.5;
  /// 1: measure mean |Δv| after undoing the rotation estimated from E, so that a heading
  /// difference does not lift its minimum (our refinement of the paper; see docs/methods.md).
  /// 0: the paper's raw mean |Δv|. Speed and arrival both use the chosen signal.
  int arrival_derotate = 1;
  /// 1: the geometry's model selection (issue 16, docs/methods.md "Geometry on real cameras"):
  /// a frame that a general motion or one plane explains better than the planar fit gives no φ.
  /// 0: the planar fit alone, as before.
  int model_selection = 1;
  /// 1: the geometry's floor-alias check (vision::MotionParams::floorAliasCheck): when the
  /// matches above the horizon disagree with the fit to all, a repeating floor outvoted them,
  /// and their motion is taken. 0: the fit to all stands, as before.
  int floor_alias_check = 1;
  /// 1: track the target's heading in the odometry's frame (homing::YawTracker: each frame's
  /// yaw plus the odometry's heading, the median of the last 15) and, while approaching, fit φ
  /// with the yaw it predicts held fixed (vision::MotionParams::knownYaw_deg); the free fit stands
  /// when the prediction explains fewer than 80 % of its inliers. With few matches, or all of
  /// them on one wall, the free two-parameter fit trades yaw for sideways translation (issue 16:
  /// a tilted, distorting camera). 0: φ and yaw from each frame alone, as in the paper.
  int track_yaw = 1;

  // Local-minimum detection (arrival and alignment).
  int minimum_median_window = 5;   ///< frames in the running median that rejects single bad frames
  int minimum_confirm_frames = 6;  ///< consecutive frames above the minimum that confirm it
  double minimum_rise_px = 0.3;    ///< a rise must exceed this (and minimum_rise_fraction · min)
  double minimum_rise_fraction = 0.5;

  // State 3: final heading alignment.
  /// 1: before aligning, back up by the distance driven since the minimum of the arrival signal
  /// (the detector confirms it a few frames late), at backtrack_speed_mps; and after aligning,
  /// turn back by the angle turned since the minimum of mean |Δu|. 0: stop where each minimum
  /// was confirmed, as the paper.
  int final_backtrack = 1;
  /// 1: at a stop waypoint (where the taught route stops to turn), back up the same way by the
  /// distance driven since the arrival signal's minimum before searching for the next waypoint:
  /// the overshoot would otherwise be an error of the waypoint and an offset across the next
  /// leg. 0: search from where the minimum was confirmed, as the paper.
  int stop_backtrack = 1;
  double backtrack_speed_mps = 0.03;
  double align_turn_dps = 4.0;  ///< fixed angular velocity (the teaching turn rate)
  double align_du_px = 10.0;    ///< paper: local minimum of mean |Δu| below 10 px
  /// Frames of the running median and of the confirmation while aligning: shorter than for the
  /// arrival, as mean |Δu| changes fast and cleanly under a pure rotation.
  int align_median_window = 3;
  int align_confirm_frames = 2;
  double align_max_deg = 90.0;  ///< give up aligning (lost) beyond this much rotation

  // Feature-poor stretches (issue 17, docs/methods.md "Where the view runs out"): the route's
  // taught odometry between waypoints, placed in the replay's odometry at the last waypoint
  // reached by sight (its position, and its reference heading from the yaw track). They need the
  // robot's odometry and the taught poses; a replay without them behaves as the paper.
  /// A reference image with fewer features than this can be neither found by the search
  /// (search_min_matches) nor homed on: its waypoint is reached by driving the taught odometry
  /// from the waypoint before, when it is at most odometry_max_m away. 0: off, as the paper.
  int odometry_poor_features = 30;
  /// 1: when the view of the target runs out (no geometry for lost_after_s, or it is not seen
  /// around its taught heading) and the target is within odometry_max_m, finish the leg on the
  /// taught odometry instead of searching; at the final waypoint, turn to its taught heading on
  /// odometry when the view is too poor to align on. 0: off, as the paper.
  int odometry_finish = 1;
  /// The most driven on odometry alone since the last waypoint reached by sight, metres (the
  /// odometry drifts about 1 % of the distance).
  double odometry_max_m = 2.5;
  double odometry_speed_mps = 0.15;  ///< the cap while driving on odometry
  /// Where the taught odometry is reliable (the target at most odometry_max_m from where it was
  /// placed): an arrival needs the target predicted at most this far ahead (a dip of Δv, or φ
  /// flipped behind, further off is not the waypoint), and a φ more than
  /// odometry_bearing_check_deg from the bearing it predicts (or no usable φ) is replaced by that
  /// bearing. 0: off.
  double arrival_odometry_gate_m = 0.2;
  double odometry_bearing_check_deg = 8.0;
  /// 1: at a waypoint, turn first to the next waypoint's taught heading (the taught turn), and
  /// look there and at search_step_deg steps around it up to ±taught_window_deg before the full
  /// turn. 0: the full turn in the taught turn's direction, as the paper's search.
  int search_taught_heading = 1;
  double taught_window_deg = 40.0;
  /// 1: when a search fails, go back along the odometry to the pose where the target's view last
  /// matched (at most recover_max_m away), face as it did there and look again; only then lost.
  /// 0: lost when the search fails.
  int recover_last_match = 1;
  double recover_max_m = 3.0;

  // Lost: never drive blind.
  double lost_after_s = 2.0;  ///< too few matches this long in approach → stop and search again
  /// Searches after a lost view allowed per waypoint; one more and the replay ends as lost, so
  /// a view that keeps coming and going cannot keep the robot searching for ever.
  int max_searches_after_loss = 3;
  double search_full_turn_deg = 360.0;  ///< a search that turned this far without a match: lost
};

}  // namespace retrace::homing
