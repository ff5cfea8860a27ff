#include "core/homing/MvhEngine.h"

#include <chrono>
#include <cmath>

#include "core/route/Route.h"
#include "core/vision/PaperCamera.h"

namespace retrace::homing {

namespace {
MvhParameters withMinimum(MvhParameters p, const vision::MotionEstimatorSettings& vision) {
  p.geometry_min_matches = std::max(p.geometry_min_matches, vision.motion.minCorrespondences);
  return p;
}

vision::MotionEstimatorSettings matchingRoute(vision::MotionEstimatorSettings s,
                                              const route::Route& route, const MvhParameters& p) {
  s.features.type = route.features;
  s.motion.selectModel = p.model_selection != 0;
  s.motion.floorAliasCheck = p.floor_alias_check != 0;
  return s;
}

std::vector<vision::ReferenceFeatures> extractAll(const route::Route& route,
                                                  vision::MotionEstimator& estimator) {
  std::vector<vision::ReferenceFeatures> refs;
  refs.reserve(route.waypoints.size());
  for (const route::Waypoint& w : route.waypoints) refs.push_back(estimator.makeReference(w.image));
  return refs;
}
}  // namespace

MvhRouteHints MvhEngine::routeHints(const route::Route& route,
                                    const std::vector<vision::ReferenceFeatures>& references,
                                    int poorFeatures, bool fromTeachingStart) {
  MvhRouteHints hints;
  hints.searchDirections.assign(route.waypoints.size(), 1);
  hints.legLengths_m.assign(route.waypoints.size(), 0.0);
  hints.stops.assign(route.waypoints.size(), false);
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    hints.stops[i] = route.waypoints[i].kind == route::WaypointKind::Stop;
  }
  for (size_t i = 1; i < route.waypoints.size(); ++i) {
    const Pose2D& a = route.waypoints[i - 1].odometry;
    const Pose2D& b = route.waypoints[i].odometry;
    hints.searchDirections[i] = wrapDeg(b.heading_deg - a.heading_deg) < 0.0 ? -1 : 1;
    hints.legLengths_m[i] = std::hypot(b.x_m - a.x_m, b.z_m - a.z_m);
  }
  for (const route::Waypoint& w : route.waypoints) hints.taughtPoses.push_back(w.odometry);
  if (fromTeachingStart) hints.taughtStart = route::teachingStart(route);
  if (hints.taughtStart) {
    if (!route.waypoints.empty()) {
      const Pose2D& w0 = route.waypoints.front().odometry;
      hints.legLengths_m[0] =
          std::hypot(w0.x_m - hints.taughtStart->x_m, w0.z_m - hints.taughtStart->z_m);
    }
  }
  if (poorFeatures > 0 && references.size() == route.waypoints.size()) {
    for (const vision::ReferenceFeatures& r : references) {
      hints.poorViews.push_back(int(r.points().size()) < poorFeatures);
    }
  }
  return hints;
}

MvhEngine::MvhEngine(const route::Route& route, MvhEngineSettings settings)
    : MvhEngine(route, {}, std::move(settings)) {}

MvhEngine::MvhEngine(const route::Route& route, std::vector<vision::ReferenceFeatures> references,
                     MvhEngineSettings settings)
    : settings_(std::move(settings)),
      estimator_(route.camera, matchingRoute(settings_.vision, route, settings_.mvh)),
      references_(references.empty() ? extractAll(route, estimator_) : std::move(references)),
      machine_(withMinimum(settings_.mvh, settings_.vision), vision::pixelScale(route.camera),
               int(references_.size()),
               routeHints(route, references_, settings_.mvh.odometry_poor_features,
                          settings_.startsAtTeachingStart)) {}

HomingStep MvhEngine::step(const cv::Mat& frame, double t_s,
                           const std::optional<Pose2D>& odometry) {
  const auto started = std::chrono::steady_clock::now();
  HomingStep out;
  const int target = machine_.target();
  const bool active = machine_.state() == HomingState::Search ||
                      machine_.state() == HomingState::Approach ||
                      machine_.state() == HomingState::Align;
  if (target != yawTarget_) {
    yaw_.reset();
    yawTarget_ = target;
  }
  const bool tracking = odometry && settings_.mvh.track_yaw != 0;
  if (active && target < int(references_.size())) {
    std::optional<double> knownYaw_deg;
    if (tracking && machine_.state() == HomingState::Approach) {
      knownYaw_deg = yaw_.predictYaw_deg(odometry->heading_deg);
    }
    out.motion = estimator_.estimate(frame, references_[target], knownYaw_deg);
    const vision::MotionResult& m = out.motion;
    const bool yawMeasured = m.model == vision::MotionModel::Planar && m.estimate.geometryValid &&
                             (m.problem == vision::MotionProblem::None || m.shortBaseline()) &&
                             m.estimate.inliers >= settings_.mvh.geometry_min_matches;
    if (tracking && yawMeasured) {
      yaw_.add(odometry->heading_deg, m.yawFixed ? m.freeYaw_deg : m.estimate.yaw_deg);
    }
  }
  vision::MotionEstimate estimate = out.motion.estimate;
  if (out.motion.phiUnknown()) {
    estimate.phi_deg = 0.0;
    estimate.phiUnknown = true;
  }
  std::optional<OdometryInput> odometryInput;
  if (odometry) {
    odometryInput = OdometryInput{*odometry, std::nullopt};
    if (const auto yaw = yaw_.predictYaw_deg(odometry->heading_deg)) {
      odometryInput->targetHeading_deg = wrapDeg(odometry->heading_deg + *yaw);
    }
  }
  out.decision = machine_.step(t_s, estimate, odometryInput);

  TelemetryRecord& r = out.record;
  r.t_s = t_s;
  r.state = out.decision.state;
  r.waypoint = out.decision.arrived ? out.decision.arrivedWaypoint : out.decision.waypoint;
  r.matches = estimate.matches;
  r.inliers = estimate.inliers;
  r.mean_du_px = estimate.mean_du_px;
  r.mean_dv_px = estimate.mean_dv_px;
  r.phi_deg = estimate.phi_deg;
  r.v_mps = out.decision.command.v_mps;
  r.w_dps = out.decision.command.w_dps;
  r.arrived = out.decision.arrived;
  r.yaw_deg = estimate.yaw_deg;
  r.arrival_signal_px = out.decision.signal_px;
  r.processing_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace retrace::homing
