#include "core/homing/MvhParameterTable.h"

#include <QCoreApplication>
#include <cmath>
#include <variant>

namespace retrace::homing {

namespace {
using Field = std::variant<double MvhParameters::*, int MvhParameters::*>;
struct Entry {
  const char* name;
  Field field;
};

#define RETRACE_PARAM(name) \
  Entry { #name, &MvhParameters::name }
const Entry kEntries[] = {
    RETRACE_PARAM(reference_fx_px),
    RETRACE_PARAM(search_min_matches),
    RETRACE_PARAM(search_step_deg),
    RETRACE_PARAM(search_turn_dps),
    RETRACE_PARAM(search_settle_s),
    RETRACE_PARAM(geometry_min_matches),
    RETRACE_PARAM(speed_gain_mps_per_px),
    RETRACE_PARAM(max_speed_mps),
    RETRACE_PARAM(min_speed_mps),
    RETRACE_PARAM(steer_gain_per_s),
    RETRACE_PARAM(max_steer_dps),
    RETRACE_PARAM(max_steer_phi_deg),
    RETRACE_PARAM(turn_in_place_deg),
    RETRACE_PARAM(hold_heading_dv_px),
    RETRACE_PARAM(arrival_dv_px),
    RETRACE_PARAM(arrival_passed_frames),
    RETRACE_PARAM(arrival_passed_phi_deg),
    RETRACE_PARAM(arrival_derotate),
    RETRACE_PARAM(model_selection),
    RETRACE_PARAM(floor_alias_check),
    RETRACE_PARAM(track_yaw),
    RETRACE_PARAM(minimum_median_window),
    RETRACE_PARAM(minimum_confirm_frames),
    RETRACE_PARAM(minimum_rise_px),
    RETRACE_PARAM(minimum_rise_fraction),
    RETRACE_PARAM(align_turn_dps),
    RETRACE_PARAM(align_du_px),
    RETRACE_PARAM(align_median_window),
    RETRACE_PARAM(align_confirm_frames),
    RETRACE_PARAM(align_max_deg),
    RETRACE_PARAM(lost_after_s),
    RETRACE_PARAM(search_full_turn_deg),
    RETRACE_PARAM(steer_median_window),
    RETRACE_PARAM(arrival_min_travel_fraction),
    RETRACE_PARAM(final_backtrack),
    RETRACE_PARAM(stop_backtrack),
    RETRACE_PARAM(backtrack_speed_mps),
    RETRACE_PARAM(search_return_to_best),
    RETRACE_PARAM(max_searches_after_loss),
    RETRACE_PARAM(odometry_poor_features),
    RETRACE_PARAM(odometry_finish),
    RETRACE_PARAM(odometry_max_m),
    RETRACE_PARAM(odometry_speed_mps),
    RETRACE_PARAM(arrival_odometry_gate_m),
    RETRACE_PARAM(odometry_bearing_check_deg),
    RETRACE_PARAM(search_taught_heading),
    RETRACE_PARAM(taught_window_deg),
    RETRACE_PARAM(recover_last_match),
    RETRACE_PARAM(recover_max_m),
};
#undef RETRACE_PARAM
}  // namespace

QStringList mvhParameterNames() {
  QStringList names;
  for (const Entry& e : kEntries) names << QLatin1String(e.name);
  return names;
}

bool setMvhParameter(MvhParameters& p, const QString& assignment, QString* error) {
  const qsizetype eq = assignment.indexOf(QLatin1Char('='));
  const QString name = assignment.left(eq).trimmed();
  const QString text = eq < 0 ? QString() : assignment.mid(eq + 1).trimmed();
  for (const Entry& e : kEntries) {
    if (name != QLatin1String(e.name)) continue;
    bool ok = false;
    const double value = text.toDouble(&ok);
    if (eq < 0 || !ok || !std::isfinite(value)) {
      if (error) {
        *error = QCoreApplication::translate("MvhParameters", "%1: expected a number, got '%2'")
                     .arg(name, text);
      }
      return false;
    }
    if (auto* d = std::get_if<double MvhParameters::*>(&e.field)) {
      p.*(*d) = value;
    } else {
      p.*std::get<int MvhParameters::*>(e.field) = int(std::lround(value));
    }
    return true;
  }
  if (error) {
    *error = QCoreApplication::translate("MvhParameters", "unknown parameter '%1' (known: %2)")
                 .arg(name, mvhParameterNames().join(QStringLiteral(", ")));
  }
  return false;
}

QJsonObject mvhParametersToJson(const MvhParameters& p) {
  QJsonObject json;
  for (const Entry& e : kEntries) {
    if (auto* d = std::get_if<double MvhParameters::*>(&e.field)) {
      json.insert(QLatin1String(e.name), p.*(*d));
    } else {
      json.insert(QLatin1String(e.name), p.*std::get<int MvhParameters::*>(e.field));
    }
  }
  json.insert(QStringLiteral("arrival_signal"), p.arrival_signal == ArrivalSignal::MeanAbsDv
                                                    ? QStringLiteral("mean_dv")
                                                    : QStringLiteral("mean_duv"));
  return json;
}

}  // namespace retrace::homing
