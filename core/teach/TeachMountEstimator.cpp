#include "core/teach/TeachMountEstimator.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/Logging.h"
#include "core/vision/CameraGeometry.h"

namespace retrace::teach {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(TeachMount)
};

cv::Vec3d downOf(const CameraMount& mount) {
  return vision::robotFromCamera(mount).t() * cv::Vec3d(0, 1, 0);
}

QString degrees(double value) { return QString::number(value, 'f', 1); }
}  // namespace

double mountDifference_deg(const CameraMount& a, const CameraMount& b) {
  const double cosine = std::clamp(downOf(a).dot(downOf(b)), -1.0, 1.0);
  return std::acos(cosine) * 180.0 / std::numbers::pi;
}

TeachMountEstimator::TeachMountEstimator(const CameraModel& camera, TeachMountSettings settings)
    : camera_(camera),
      settings_(std::move(settings)),
      extractor_(settings_.features),
      matcher_(settings_.matching) {}

void TeachMountEstimator::onFrame(const cv::Mat& image, const Pose2D& odometry) {
  if (image.empty()) return;
  if (lastKeyframe_) {
    const double travel_m =
        std::hypot(odometry.x_m - lastKeyframe_->x_m, odometry.z_m - lastKeyframe_->z_m);
    const double turn_deg = std::abs(wrapDeg(odometry.heading_deg - lastKeyframe_->heading_deg));
    if (travel_m < settings_.keyframe_travel_m && turn_deg < settings_.keyframe_turn_deg) return;
  }
  lastKeyframe_ = odometry;
  ++keyframes_;
  vision::FeatureSet features = extractor_.extract(image);
  std::vector<cv::Point2f> earlierPoints, points;
  for (const Keyframe& earlier : recent_) {
    const std::vector<cv::DMatch> matches = matcher_.match(features, earlier.features);
    vision::matchedPoints(features, earlier.features, matches, points, earlierPoints);
    const auto motion =
        vision::viewPairMotion(earlierPoints, points, camera_, settings_.estimation);
    if (!motion) continue;
    const double turn_deg = std::abs(wrapDeg(odometry.heading_deg - earlier.odometry.heading_deg));
    if (std::abs(motion->angle_deg - turn_deg) >
        std::max(settings_.max_turn_disagreement_deg, 0.1 * turn_deg)) {
      qCDebug(lcRoute, "keyframe %d: pair dropped, it turned %.2f° where the odometry turned %.2f°",
              keyframes_, motion->angle_deg, turn_deg);
      continue;
    }
    {
      const cv::Vec3d t = motion->travel.value_or(cv::Vec3d(0, 0, 0));
      qCDebug(lcRoute,
              "keyframe %d: %d matches, %d inliers, turn %.2f° about (%.3f, %.3f, %.3f), "
              "travel (%.3f, %.3f, %.3f), parallax %.1f px",
              keyframes_, int(matches.size()), motion->inliers, motion->angle_deg, motion->axis[0],
              motion->axis[1], motion->axis[2], t[0], t[1], t[2], motion->parallax_px);
      pairs_.push_back(*motion);
    }
  }
  recent_.push_back({std::move(features), odometry});
  while (int(recent_.size()) > settings_.pairs_per_keyframe) recent_.pop_front();
}

vision::MountEstimate TeachMountEstimator::estimate() const {
  return vision::estimateMount(pairs_, settings_.estimation);
}

CameraMount TeachMountEstimator::routeMount() const {
  const vision::MountEstimate found = estimate();
  const CameraMount& rig = camera_.mount;
  if (!found.mount) {
    qCWarning(lcRoute).noquote()
        << Tr::tr(
               "camera mount not estimated from %1 keyframes (%2 pairs): %3; the route keeps "
               "the camera's mount (pitch %4°, roll %5°, %6)")
               .arg(keyframes_)
               .arg(pairs_.size())
               .arg(found.reason, degrees(rig.pitch_deg), degrees(rig.roll_deg),
                    QLatin1String(mountSourceName(rig.source)));
    return rig;
  }
  const CameraMount& estimated = *found.mount;
  qCInfo(lcRoute).noquote()
      << Tr::tr(
             "camera mount estimated from %1 keyframes: pitch %2°, roll %3° (±%4°; %5 turns, "
             "%6 travels, %7 constraints dropped)")
             .arg(keyframes_)
             .arg(estimated.pitch_deg, 0, 'f', 2)
             .arg(estimated.roll_deg, 0, 'f', 2)
             .arg(estimated.uncertainty_deg, 0, 'f', 2)
             .arg(found.rotations)
             .arg(found.travels)
             .arg(found.rejected);
  if (rig.source != CameraMount::Source::Calibration) return estimated;
  const double difference = mountDifference_deg(rig, estimated);
  if (difference > settings_.warn_difference_deg) {
    qCWarning(lcRoute).noquote()
        << Tr::tr(
               "the calibration's camera mount (pitch %1°, roll %2°) differs from the one "
               "the teaching run shows (pitch %3°, roll %4°) by %5°: the route keeps the "
               "calibration's; check camera_pitch_deg and camera_roll_deg")
               .arg(degrees(rig.pitch_deg), degrees(rig.roll_deg), degrees(estimated.pitch_deg),
                    degrees(estimated.roll_deg), degrees(difference));
  }
  return rig;
}

}  // namespace retrace::teach
