#pragma once
// The camera's mount (pitch, roll) from the motion between views of a robot driving on a floor:
// every rotation turns about the floor normal and every translation stays parallel to the floor.

#include <QString>
#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>
#include <optional>
#include <vector>

#include "core/CameraModel.h"

namespace retrace::vision {

/// The camera's motion between two views, in camera coordinates (x right, y down, z forward).
struct ViewPairMotion {
  cv::Vec3d axis{0, 1, 0};  ///< unit rotation axis (either sign)
  double angle_deg = 0.0;   ///< the rotation about it
  /// Unit direction of the translation (either sign), when the views have the parallax to tell;
  /// nothing for a turn on the spot.
  std::optional<cv::Vec3d> travel;
  double parallax_px = 0.0;  ///< median image motion of the inliers left after the rotation
  int inliers = 0;
  /// The rotation alone explains the matches (a turn on the spot): its axis is the most certain,
  /// as no translation can be traded for rotation.
  bool pureRotation = false;
};

/// Settings of viewPairMotion() and estimateMount().
struct MountEstimationSettings {
  int min_inliers = 20;              ///< fewer inlier matches: the pair says nothing
  double ransac_threshold_px = 1.0;  ///< the essential matrix's RANSAC threshold
  /// The rotation alone explains this share of the essential matrix's inliers (within 1.5 px): a
  /// turn on the spot, whose translation is noise.
  double pure_rotation_share = 0.9;
  double min_rotation_deg = 3.0;  ///< smaller rotations do not fix their axis
  double min_parallax_px = 2.0;   ///< less parallax does not fix the direction of travel
  /// The second-smallest eigenvalue of the constraint matrix must reach this: below, the motion
  /// leaves a direction of the floor normal open (e.g. driving straight without turning). One
  /// pair that turned by 5° weighs 0.5, as does a travel with 5 px of parallax.
  double min_conditioning = 0.3;
  double max_uncertainty_deg = 2.0;  ///< a less certain estimate is not used
};

/// The motion between two views of a calibrated camera from matched pixels of its images (the
/// lens model is removed first; the mount plays no part): an essential matrix (RANSAC) and
/// cv::recoverPose, or the rotation alone when it explains the matches (a turn on the spot).
/// Nothing when too few matches agree.
std::optional<ViewPairMotion> viewPairMotion(const std::vector<cv::Point2f>& first,
                                             const std::vector<cv::Point2f>& second,
                                             const CameraModel& camera,
                                             const MountEstimationSettings& settings = {});

/// What estimateMount() found.
struct MountEstimate {
  /// The mount (source Estimated, uncertainty_deg its standard error), when the pairs fix it.
  std::optional<CameraMount> mount;
  cv::Vec3d down{0, 1, 0};    ///< the floor normal in camera coordinates (pointing down)
  int rotations = 0;          ///< pairs whose rotation axis was used
  int travels = 0;            ///< pairs whose direction of travel was used
  int rejected = 0;           ///< constraints dropped as outliers
  double conditioning = 0.0;  ///< the second-smallest eigenvalue (MountEstimationSettings)
  QString reason;             ///< without a mount: why, one translated sentence
};

/// The floor normal d that the pairs agree on: rotation axes parallel to d (weighted by the angle,
/// pairs under min_rotation_deg skipped), travel directions perpendicular to it (weighted by the
/// parallax). Minimises dᵀAd (the smallest eigenvector), drops outlying constraints (beyond 3
/// robust standard deviations) and fits again; mountFromDown(d) gives pitch and roll.
MountEstimate estimateMount(const std::vector<ViewPairMotion>& pairs,
                            const MountEstimationSettings& settings = {});

}  // namespace retrace::vision
