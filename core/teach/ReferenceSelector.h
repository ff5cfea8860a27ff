#pragma once

namespace retrace::teach {

/// Parameters of reference selection while teaching (the paper's section 3.1).
struct ReferenceSelectionParameters {
  /// A new intermediate reference is taken when the matches with the last reference fall below
  /// max(min_matches, fraction · the inliers it had when first compared).
  int min_matches = 40;
  double fraction = 0.3;
  /// Do not take two references closer together than this, in metres of odometry.
  double min_spacing_m = 0.3;
};

/// How the operator is moving the robot.
enum class TeachMotion {
  Driving,   ///< moving forward (or with a small turn rate)
  Rotating,  ///< turning on the spot: no references are taken
  Halted,    ///< not moving
};

/// What to do with the current frame.
enum class ReferenceAction {
  None,
  CaptureIntermediate,  ///< matches with the last reference fell low: new intermediate waypoint
  CaptureStop,          ///< the operator stopped here to turn: stop waypoint
  CaptureDeparting,     ///< first frame after a turn: temporary reference, not a waypoint
  CaptureFinal,         ///< the operator finished: final waypoint
};

/// Decides, frame by frame, when the teaching run captures a reference image. The caller matches
/// each frame against the last reference (waypoint or departing image) and reports the count.
class ReferenceSelector {
 public:
  explicit ReferenceSelector(ReferenceSelectionParameters parameters = {});

  /// The first frame of the run: it becomes the temporary reference to compare against.
  ReferenceAction start(double odometry_m);
  /// A frame while teaching; `matchesWithLastReference` < 0 when it was not compared.
  ReferenceAction onFrame(TeachMotion motion, int matchesWithLastReference, double odometry_m);
  /// The operator marks a stop waypoint (stop and turn here).
  ReferenceAction markStop(double odometry_m);
  /// The operator finishes the route here.
  ReferenceAction finish();

  /// True when the next driving frame should be compared with the last reference.
  bool wantsComparison(TeachMotion motion) const { return motion == TeachMotion::Driving; }

 private:
  void newReference(double odometry_m);

  ReferenceSelectionParameters p_;
  int firstMatches_ = -1;  ///< matches of the first comparison with the current reference
  double referenceAt_m_ = 0.0;
  bool awaitingDeparture_ = false;
  bool finished_ = false;
};

}  // namespace retrace::teach
