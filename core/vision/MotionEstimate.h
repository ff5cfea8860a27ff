#pragma once

namespace retrace::vision {

/// What the current view says about the way to a reference view (the target waypoint).
/// Camera 1 is the current view, camera 2 the reference view; OpenCV camera axes (x right, y down,
/// z forward).
struct MotionEstimate {
  int matches = 0;             ///< correspondences after the ratio test and the mutual check
  int inliers = 0;             ///< correspondences consistent with the epipolar geometry
  bool geometryValid = false;  ///< E (or F) was estimated and decomposed from enough inliers
  bool calibrated = false;     ///< the essential matrix was used (else the fundamental matrix)
  /// The geometry says nothing about φ (it is then 0): the baseline is too short, or a planar
  /// scene's two readings disagree. Hold the heading; never drive along φ.
  bool phiUnknown = false;
  /// Direction from the current camera to the reference camera's centre, degrees;
  /// > 0 means the reference was taken to the right. atan2(c.x, c.z) with c = -Rᵀt.
  double phi_deg = 0.0;
  /// Heading of the reference camera relative to the current one, degrees; > 0 means the
  /// reference looks further to the right.
  double yaw_deg = 0.0;
  /// Means over the inliers (over all matches when the geometry is not valid), pixels.
  double mean_du_px = 0.0;   ///< mean |u - u'|
  double mean_dv_px = 0.0;   ///< mean |v - v'|
  double mean_duv_px = 0.0;  ///< mean sqrt(Δu² + Δv²)
  /// Median of the signed u - u' (current minus reference), pixels: > 0 means the scene sits
  /// further right in the current view, so turning right (w > 0) reduces it.
  double median_du_px = 0.0;
  /// Mean |Δv| over the inliers after the estimated rotation is undone (current points carried
  /// into the reference camera's orientation), pixels: zero at the waypoint whatever the heading.
  /// < 0 when unknown (no valid geometry).
  double mean_dv_derotated_px = -1.0;
};

}  // namespace retrace::vision
