#include "core/baselines/EvhParameters.h"
#include "core/baselines/ParameterTable.h"
#include "core/baselines/QvnParameters.h"

namespace retrace::baselines {

namespace {
#define RETRACE_EVH(name) \
  ParameterEntry<EvhParameters> { #name, &EvhParameters::name }
const ParameterEntry<EvhParameters> kEvh[] = {
    RETRACE_EVH(reference_fx_px),
    RETRACE_EVH(min_matches),
    RETRACE_EVH(orient_turn_dps),
    RETRACE_EVH(orient_ratio),
    RETRACE_EVH(orient_min_px),
    RETRACE_EVH(orient_max_deg),
    RETRACE_EVH(horizon_s),
    RETRACE_EVH(gain_target),
    RETRACE_EVH(gain_current),
    RETRACE_EVH(distance_estimate_m),
    RETRACE_EVH(min_distance_m),
    RETRACE_EVH(max_speed_mps),
    RETRACE_EVH(max_turn_dps),
    RETRACE_EVH(epipole_done_px),
    RETRACE_EVH(translate_speed_mps),
    RETRACE_EVH(arrival_duv_px),
    RETRACE_EVH(minimum_median_window),
    RETRACE_EVH(minimum_confirm_frames),
    RETRACE_EVH(minimum_rise_px),
    RETRACE_EVH(minimum_rise_fraction),
    RETRACE_EVH(lost_after_s),
};
#undef RETRACE_EVH

#define RETRACE_QVN(name) \
  ParameterEntry<QvnParameters> { #name, &QvnParameters::name }
const ParameterEntry<QvnParameters> kQvn[] = {
    RETRACE_QVN(reference_fx_px),
    RETRACE_QVN(max_features),
    RETRACE_QVN(milestone_period_s),
    RETRACE_QVN(teach_speed_mps),
    RETRACE_QVN(teach_turn_dps),
    RETRACE_QVN(corner_radius_m),
    RETRACE_QVN(corner_quality),
    RETRACE_QVN(corner_min_distance_px),
    RETRACE_QVN(klt_window_px),
    RETRACE_QVN(klt_levels),
    RETRACE_QVN(speed_mps),
    RETRACE_QVN(steer_gain_dps_per_px),
    RETRACE_QVN(max_turn_dps),
    RETRACE_QVN(use_odometry),
    RETRACE_QVN(reach_fraction),
    RETRACE_QVN(min_features),
    RETRACE_QVN(minimum_rise_px),
    RETRACE_QVN(minimum_confirm_frames),
    RETRACE_QVN(segment_timeout_factor),
};
#undef RETRACE_QVN
}  // namespace

QStringList evhParameterNames() { return parameterNames<EvhParameters>(kEvh); }
bool setEvhParameter(EvhParameters& p, const QString& assignment, QString* error) {
  return setParameter<EvhParameters>(kEvh, p, assignment, error);
}
QJsonObject evhParametersToJson(const EvhParameters& p) {
  return parametersToJson<EvhParameters>(kEvh, p);
}

QStringList qvnParameterNames() { return parameterNames<QvnParameters>(kQvn); }
bool setQvnParameter(QvnParameters& p, const QString& assignment, QString* error) {
  return setParameter<QvnParameters>(kQvn, p, assignment, error);
}
QJsonObject qvnParametersToJson(const QvnParameters& p) {
  return parametersToJson<QvnParameters>(kQvn, p);
}

}  // namespace retrace::baselines
