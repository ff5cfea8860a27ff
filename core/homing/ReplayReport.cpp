#include "core/homing/ReplayReport.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonValue>
#include <algorithm>
#include <cmath>

namespace retrace::homing {

namespace {
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(ReplayReport)
};

QJsonValue optionalNumber(const std::optional<double>& v) {
  return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null);
}
std::optional<double> readOptional(const QJsonValue& v) {
  if (v.isDouble()) return v.toDouble();
  return std::nullopt;
}
}  // namespace

std::optional<double> ReplayReport::maxPositionError_m() const {
  std::optional<double> worst;
  for (const WaypointResult& w : waypoints) {
    if (!w.reached || !w.lateral_error_m || !w.forward_error_m) continue;
    const double e = std::max(std::abs(*w.lateral_error_m), std::abs(*w.forward_error_m));
    worst = std::max(worst.value_or(0.0), e);
  }
  return worst;
}

QJsonObject ReplayReport::toJson() const {
  QJsonArray list;
  for (const WaypointResult& w : waypoints) {
    list.append(QJsonObject{
        {"index", w.index},
        {"kind", w.kind},
        {"reached", w.reached},
        {"arrival_time_s", w.reached ? QJsonValue(w.arrival_time_s) : QJsonValue(QJsonValue::Null)},
        {"lateral_error_m", optionalNumber(w.lateral_error_m)},
        {"forward_error_m", optionalNumber(w.forward_error_m)},
        {"heading_error_deg", optionalNumber(w.heading_error_deg)}});
  }
  return QJsonObject{{"method", method},
                     {"world", world},
                     {"route", route},
                     {"success", success},
                     {"failure", failure.isEmpty() ? QJsonValue(QJsonValue::Null) : failure},
                     {"duration_s", duration_s},
                     {"distance_m", distance_m},
                     {"collisions", collisions},
                     {"waypoints", list}};
}

std::optional<ReplayReport> ReplayReport::fromJson(const QJsonObject& json, QString* error) {
  for (const char* key : {"method", "success", "duration_s", "distance_m", "waypoints"}) {
    if (!json.contains(QLatin1String(key))) {
      if (error) *error = Tr::tr("%1: missing").arg(QLatin1String(key));
      return std::nullopt;
    }
  }
  ReplayReport r;
  r.method = json.value("method").toString();
  r.world = json.value("world").toString();
  r.route = json.value("route").toString();
  r.success = json.value("success").toBool();
  r.failure = json.value("failure").toString();
  r.duration_s = json.value("duration_s").toDouble();
  r.distance_m = json.value("distance_m").toDouble();
  r.collisions = json.value("collisions").toInt();
  const QJsonArray list = json.value("waypoints").toArray();
  for (qsizetype i = 0; i < list.size(); ++i) {
    const QJsonObject o = list[i].toObject();
    WaypointResult w;
    w.index = o.value("index").toInt(int(i));
    w.kind = o.value("kind").toString();
    w.reached = o.value("reached").toBool();
    w.arrival_time_s = o.value("arrival_time_s").toDouble();
    w.lateral_error_m = readOptional(o.value("lateral_error_m"));
    w.forward_error_m = readOptional(o.value("forward_error_m"));
    w.heading_error_deg = readOptional(o.value("heading_error_deg"));
    r.waypoints.push_back(w);
  }
  return r;
}

void measureWaypointError(WaypointResult& result, const Pose2D& actual, const Pose2D& taught) {
  const Pose2D e = poseInFrameOf(actual, taught);
  result.lateral_error_m = e.x_m;
  result.forward_error_m = e.z_m;
  result.heading_error_deg = e.heading_deg;
}

}  // namespace retrace::homing
