#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace retrace::baselines {

/// Every parameter of EVH, epipole-based visual homing for a nonholonomic robot (Mariottini,
/// Prattichizzo, Oriolo, ICRA 2004 / T-RO 23(1) 2007), as we reconstructed it (docs/methods.md).
/// Pixel values are stated at the paper's camera (fx = 265.2 px) and scale with the focal length.
struct EvhParameters {
  double reference_fx_px = 265.2;
  int min_matches = 8;  ///< correspondences for the epipolar geometry (as MVH)

  // Step 0 (the three-step variant's first step): rotate on the spot until the current epipole
  // lies on the side opposite to the target epipole, so that the linearizing v is forward.
  double orient_turn_dps = 10.0;
  /// The current epipole is turned to -orient_ratio · target epipole (at least orient_min_px,
  /// at most the epipole of orient_max_deg, so that the target's features stay in the field of
  /// view: 31° either side on the paper's camera).
  double orient_ratio = 0.5;
  double orient_min_px = 10.0;
  double orient_max_deg = 15.0;

  // Step 1: both epipoles driven to zero along e_d(t) = e(0)·(1 + cos(πt/T))/2.
  double horizon_s = 15.0;    ///< T of the reference trajectories
  double gain_target = 1.0;   ///< k_t, 1/s
  double gain_current = 1.0;  ///< k_c, 1/s
  /// The rough distance to the target the linearization needs (the authors assume a rough
  /// estimate is known); reduced by the distance driven.
  double distance_estimate_m = 1.5;
  double min_distance_m = 0.3;
  double max_speed_mps = 0.3;
  double max_turn_dps = 30.0;
  double epipole_done_px = 3.0;  ///< step 1 ends when both |e| are below this (or at T)

  // Step 2: translate along the optical axis until mean sqrt(Δu²+Δv²) has its local minimum.
  double translate_speed_mps = 0.1;
  /// The minimum must lie below this; EVH stops at the minimum whatever its value, hence large.
  double arrival_duv_px = 1000.0;
  int minimum_median_window = 5;
  int minimum_confirm_frames = 6;
  double minimum_rise_px = 0.3;
  double minimum_rise_fraction = 0.5;

  double lost_after_s = 2.0;  ///< too few matches this long: lost
};

QStringList evhParameterNames();
bool setEvhParameter(EvhParameters& parameters, const QString& assignment, QString* error);
QJsonObject evhParametersToJson(const EvhParameters& parameters);

}  // namespace retrace::baselines
