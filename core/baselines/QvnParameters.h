#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace retrace::baselines {

/// Every parameter of QVN, qualitative visual navigation (Chen & Birchfield, ICRA 2006;
/// T-RO 25(3) 2009), as the MVH paper re-implemented it and we reconstructed it
/// (docs/methods.md). Pixel values are stated at fx = 265.2 px and scale with the focal length.
struct QvnParameters {
  double reference_fx_px = 265.2;

  // Teaching.
  int max_features = 50;            ///< KLT corners tracked per segment
  double milestone_period_s = 0.8;  ///< a milestone image every 0.8 s
  double teach_speed_mps = 0.1;     ///< 10 cm/s
  double teach_turn_dps = 4.0;      ///< 4°/s
  double corner_radius_m = 0.6;     ///< the operator rounds route corners on this radius
  double corner_quality = 0.01;     ///< goodFeaturesToTrack quality level
  double corner_min_distance_px = 7.0;
  int klt_window_px = 21;
  int klt_levels = 3;

  // Replay.
  double speed_mps = 0.1;               ///< fixed forward speed
  double steer_gain_dps_per_px = 0.25;  ///< γ: turn rate per px of mean lane violation
  double max_turn_dps = 30.0;
  int use_odometry = 1;          ///< 1: add the taught curvature times the speed (T-RO)
  double reach_fraction = 0.5;   ///< switch when this share of features reached their milestone
  int min_features = 6;          ///< fewer tracked features: switch (or lost at the start)
  double minimum_rise_px = 0.5;  ///< the error to the milestone rose this much: passed it
  int minimum_confirm_frames = 3;
  double segment_timeout_factor = 4.0;  ///< lost after this many taught segment durations
};

QStringList qvnParameterNames();
bool setQvnParameter(QvnParameters& parameters, const QString& assignment, QString* error);
QJsonObject qvnParametersToJson(const QvnParameters& parameters);

}  // namespace retrace::baselines
