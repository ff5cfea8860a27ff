#include "core/baselines/EvhController.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace retrace::baselines {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

homing::LocalMinimumDetector::Settings arrivalSettings(const EvhParameters& p, double scale) {
  homing::LocalMinimumDetector::Settings s;
  s.threshold = p.arrival_duv_px * scale;
  s.medianWindow = p.minimum_median_window;
  s.confirmFrames = p.minimum_confirm_frames;
  s.rise = p.minimum_rise_px * scale;
  s.riseFraction = p.minimum_rise_fraction;
  return s;
}
}  // namespace

double evhReference(double e0, double t_s, double horizon_s, double* derivative) {
  if (t_s >= horizon_s || horizon_s <= 0) {
    if (derivative) *derivative = 0.0;
    return 0.0;
  }
  const double a = std::numbers::pi * std::max(t_s, 0.0) / horizon_s;
  if (derivative) *derivative = -e0 * std::numbers::pi / horizon_s * std::sin(a) / 2.0;
  return e0 * (1.0 + std::cos(a)) / 2.0;
}

void evhLinearizingControl(const EvhLawInput& in, double* v_mps, double* w_radps) {
  const double d = std::max(in.distance_m, 1e-3);
  const double j_tv = in.e_c / d;  // ė_t = j_tv · v
  const double j_cv = in.e_c / d;  // ė_c = j_cv · v − (α + e_c²/α) · ω
  double v = 0.0;
  if (std::abs(j_tv) > 1e-9) v = (in.de_t_ref - in.k_t * (in.e_t - in.e_t_ref)) / j_tv;
  const double j_cw = in.alpha_px + in.e_c * in.e_c / in.alpha_px;
  const double w = -(in.de_c_ref - in.k_c * (in.e_c - in.e_c_ref) - j_cv * v) / j_cw;
  *v_mps = v;
  *w_radps = w;
}

EvhController::EvhController(const EvhParameters& parameters, double alpha_px, int waypointCount)
    : p_(parameters),
      alpha_(alpha_px),
      scale_(alpha_px / parameters.reference_fx_px),
      waypointCount_(waypointCount),
      arrival_(arrivalSettings(parameters, alpha_px / parameters.reference_fx_px)) {
  if (waypointCount_ <= 0) state_ = homing::HomingState::Finished;
}

void EvhController::startWaypoint() {
  phase_ = Phase::Orient;
  state_ = homing::HomingState::Search;
  orientTargetSet_ = false;
  driven_m_ = 0.0;
  arrival_.reset();
}

void EvhController::stop() { state_ = homing::HomingState::Stopped; }

homing::HomingDecision EvhController::decide(double v_mps, double w_dps, const char* reason) const {
  homing::HomingDecision d;
  d.command = {v_mps, w_dps};
  d.state = state_;
  d.waypoint = target_;
  d.reason = reason;
  return d;
}

homing::HomingDecision EvhController::step(double t_s, const EvhObservation& o) {
  const double dt = lastStep_s_ < 0 ? 0.0 : t_s - lastStep_s_;
  lastStep_s_ = t_s;
  driven_m_ += std::abs(lastV_mps_) * dt;
  if (state_ == homing::HomingState::Finished || state_ == homing::HomingState::Lost ||
      state_ == homing::HomingState::Stopped) {
    lastV_mps_ = 0;
    return decide(0, 0);
  }
  if (o.matches < p_.min_matches) {
    lastV_mps_ = 0;
    if (t_s - lastGood_s_ > p_.lost_after_s) {
      state_ = homing::HomingState::Lost;
      return decide(0, 0, "too few matches with the target image");
    }
    return decide(0, 0);  // never drive blind
  }
  lastGood_s_ = t_s;
  homing::HomingDecision d;
  switch (phase_) {
    case Phase::Orient:
      d = orientStep(t_s, o);
      break;
    case Phase::Linearize:
      d = linearizeStep(t_s, o);
      break;
    case Phase::Translate:
      d = translateStep(t_s, o);
      break;
  }
  lastV_mps_ = d.command.v_mps;
  return d;
}

homing::HomingDecision EvhController::orientStep(double t_s, const EvhObservation& o) {
  if (!o.geometryValid || o.shortBaseline) {
    phase_ = Phase::Translate;  // already too close for epipoles: translate on the features
    state_ = homing::HomingState::Approach;
    return translateStep(t_s, o);
  }
  const double done = p_.epipole_done_px * scale_;
  if (!orientTargetSet_) {
    orientTarget_px_ =
        std::abs(o.e_target_px) < done
            ? 0.0
            : -std::copysign(std::min(std::max(p_.orient_ratio * std::abs(o.e_target_px),
                                               p_.orient_min_px * scale_),
                                      alpha_ * std::tan(p_.orient_max_deg / kDegPerRad)),
                             o.e_target_px);
    orientTargetSet_ = true;
  }
  const double error = o.e_current_px - orientTarget_px_;
  if (std::abs(error) < done) {
    phase_ = Phase::Linearize;
    state_ = homing::HomingState::Approach;
    linearizeStart_s_ = t_s;
    e_t0_ = o.e_target_px;
    e_c0_ = o.e_current_px;
    return linearizeStep(t_s, o);
  }
  // Turning right (ω > 0) moves the scene, and the epipole, to the left: ė_c < 0.
  const double w = std::min(p_.orient_turn_dps, std::abs(error) / alpha_ * kDegPerRad / 0.2);
  return decide(0.0, error > 0 ? w : -w);
}

homing::HomingDecision EvhController::linearizeStep(double t_s, const EvhObservation& o) {
  const double done = p_.epipole_done_px * scale_;
  const double tau = t_s - linearizeStart_s_;
  if (!o.geometryValid || o.shortBaseline ||
      (std::abs(o.e_target_px) < done && std::abs(o.e_current_px) < done) ||
      tau > 1.5 * p_.horizon_s) {
    phase_ = Phase::Translate;
    return translateStep(t_s, o);
  }
  EvhLawInput in;
  in.e_t = o.e_target_px;
  in.e_c = o.e_current_px;
  in.e_t_ref = evhReference(e_t0_, tau, p_.horizon_s, &in.de_t_ref);
  in.e_c_ref = evhReference(e_c0_, tau, p_.horizon_s, &in.de_c_ref);
  in.alpha_px = alpha_;
  in.distance_m = std::max(p_.min_distance_m, p_.distance_estimate_m - driven_m_);
  in.k_t = p_.gain_target;
  in.k_c = p_.gain_current;
  double v = 0, w = 0;
  evhLinearizingControl(in, &v, &w);
  v = std::clamp(v, -p_.max_speed_mps, p_.max_speed_mps);
  const double w_dps = std::clamp(w * kDegPerRad, -p_.max_turn_dps, p_.max_turn_dps);
  return decide(v, w_dps);
}

homing::HomingDecision EvhController::translateStep(double, const EvhObservation& o) {
  if (arrival_.add(o.mean_duv_px)) {
    const int arrived = target_;
    ++target_;
    if (target_ >= waypointCount_) {
      state_ = homing::HomingState::Finished;
    } else {
      startWaypoint();
    }
    homing::HomingDecision d = decide(0, 0);
    d.arrived = true;
    d.arrivedWaypoint = arrived;
    return d;
  }
  return decide(p_.translate_speed_mps, 0.0);
}

}  // namespace retrace::baselines
