#pragma once

#include "core/baselines/EvhParameters.h"
#include "core/homing/LocalMinimumDetector.h"
#include "core/homing/MvhStateMachine.h"

namespace retrace::baselines {

/// What one frame says to EVH about the target waypoint.
struct EvhObservation {
  int matches = 0;
  bool geometryValid = false;
  bool shortBaseline = false;
  /// Horizontal epipoles relative to the principal point, pixels: e_t in the target image (the
  /// current camera's centre seen from the target camera), e_c in the current image (the target
  /// camera's centre seen from the current one; > 0: the target lies to the right).
  double e_target_px = 0.0;
  double e_current_px = 0.0;
  double mean_duv_px = 0.0;  ///< mean sqrt(Δu² + Δv²) over the correspondences
};

/// The commands of EVH's input-output linearization for one instant (pure, for tests).
/// Geometry: target camera at the origin looking along +z, robot behind it, heading θ (> 0
/// turned right), unicycle ẋ = v sin θ, ż = v cos θ, θ̇ = ω. Then ė_t = (e_c/d)·v and
/// ė_c = (e_c/d)·v − (α + e_c²/α)·ω, with d the distance to the target (z ≈ D ≈ d).
struct EvhLawInput {
  double e_t = 0.0, e_c = 0.0;           ///< epipoles, px
  double e_t_ref = 0.0, de_t_ref = 0.0;  ///< reference and its derivative, px, px/s
  double e_c_ref = 0.0, de_c_ref = 0.0;
  double alpha_px = 265.2;  ///< focal length
  double distance_m = 1.5;
  double k_t = 1.0, k_c = 1.0;
};
/// v in m/s and ω in rad/s (> 0 right), before any saturation; v = 0 at the singularity e_c = 0.
void evhLinearizingControl(const EvhLawInput& in, double* v_mps, double* w_radps);

/// The reference trajectory e(0)·(1 + cos(πt/T))/2 for t ≤ T, then 0; and its derivative.
double evhReference(double e0, double t_s, double horizon_s, double* derivative = nullptr);

/// EVH's steps for one waypoint after another: orient (rotate on the spot until the current
/// epipole lies opposite the target epipole), linearize (both epipoles to zero along the cosine
/// references), translate (straight on until mean √(Δu²+Δv²) has its local minimum).
class EvhController {
 public:
  enum class Phase { Orient, Linearize, Translate };

  EvhController(const EvhParameters& parameters, double alpha_px, int waypointCount);

  homing::HomingDecision step(double t_s, const EvhObservation& o);
  void stop();

  homing::HomingState state() const { return state_; }
  Phase phase() const { return phase_; }
  int target() const { return target_; }

 private:
  homing::HomingDecision decide(double v_mps, double w_dps, const char* reason = "") const;
  homing::HomingDecision orientStep(double t_s, const EvhObservation& o);
  homing::HomingDecision linearizeStep(double t_s, const EvhObservation& o);
  homing::HomingDecision translateStep(double t_s, const EvhObservation& o);
  void startWaypoint();

  EvhParameters p_;
  double alpha_;
  double scale_;
  int waypointCount_;
  homing::HomingState state_ = homing::HomingState::Search;
  Phase phase_ = Phase::Orient;
  int target_ = 0;
  bool orientTargetSet_ = false;
  double orientTarget_px_ = 0.0;
  double linearizeStart_s_ = 0.0;
  double e_t0_ = 0.0, e_c0_ = 0.0;
  double driven_m_ = 0.0;
  double lastStep_s_ = -1.0;
  double lastV_mps_ = 0.0;
  double lastGood_s_ = 0.0;
  homing::LocalMinimumDetector arrival_;
};

}  // namespace retrace::baselines
