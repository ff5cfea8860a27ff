#include "core/baselines/EvhReplayMethod.h"

#include <chrono>
#include <cmath>
#include <numbers>

#include "core/route/Route.h"
#include "core/vision/PaperCamera.h"

namespace retrace::baselines {

namespace {
double focalLength(const route::Route& route) {
  return route.camera.fx_px > 0 ? route.camera.fx_px : vision::paperCamera().fx_px;
}
vision::MotionEstimatorSettings matchingRoute(vision::MotionEstimatorSettings s,
                                              const route::Route& route) {
  s.features.type = route.features;
  return s;
}
}  // namespace

EvhReplayMethod::EvhReplayMethod(const route::Route& route, const EvhParameters& parameters,
                                 vision::MotionEstimatorSettings vision)
    : parameters_(parameters),
      estimator_(route.camera, matchingRoute(std::move(vision), route)),
      alpha_px_(focalLength(route)),
      controller_(parameters, focalLength(route), int(route.waypoints.size())) {
  references_.reserve(route.waypoints.size());
  for (const route::Waypoint& w : route.waypoints) {
    references_.push_back(estimator_.makeReference(w.image));
  }
}

bool EvhReplayMethod::epipoles(const vision::MotionResult& motion, double alpha_px,
                               double* e_target_px, double* e_current_px) {
  if (!motion.estimate.geometryValid) return false;
  // X_reference = R · X_current + t: the current camera's centre in the target camera is t; the
  // target camera's centre in the current camera is −Rᵀt. Both ratios ignore the sign of t.
  const cv::Vec3d& t = motion.t;
  const cv::Vec3d c = -(motion.R.t() * t);
  if (std::abs(t[2]) < 1e-9 || std::abs(c[2]) < 1e-9) return false;
  *e_target_px = alpha_px * t[0] / t[2];
  *e_current_px = alpha_px * c[0] / c[2];
  return std::isfinite(*e_target_px) && std::isfinite(*e_current_px);
}

homing::ReplayMethodStep EvhReplayMethod::step(const cv::Mat& frame, double t_s,
                                               const Pose2D& /*odometry: EVH is purely visual*/) {
  const auto started = std::chrono::steady_clock::now();
  EvhObservation o;
  vision::MotionResult motion;
  const int target = controller_.target();
  const bool active = controller_.state() == homing::HomingState::Search ||
                      controller_.state() == homing::HomingState::Approach;
  if (active && target < int(references_.size())) {
    motion = estimator_.estimate(frame, references_[target]);
    o.matches = motion.estimate.matches;
    o.mean_duv_px = motion.estimate.mean_duv_px;
    o.shortBaseline = motion.phiUnknown();
    o.geometryValid = epipoles(motion, alpha_px_, &o.e_target_px, &o.e_current_px);
  }
  homing::ReplayMethodStep out;
  out.decision = controller_.step(t_s, o);
  homing::TelemetryRecord& r = out.record;
  r.t_s = t_s;
  r.state = out.decision.state;
  r.waypoint = out.decision.arrived ? out.decision.arrivedWaypoint : out.decision.waypoint;
  r.matches = motion.estimate.matches;
  r.inliers = motion.estimate.inliers;
  r.mean_du_px = motion.estimate.mean_du_px;
  r.mean_dv_px = motion.estimate.mean_dv_px;
  r.phi_deg =
      o.geometryValid ? std::atan(o.e_current_px / alpha_px_) * 180.0 / std::numbers::pi : 0.0;
  r.v_mps = out.decision.command.v_mps;
  r.w_dps = out.decision.command.w_dps;
  r.arrived = out.decision.arrived;
  r.processing_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace retrace::baselines
