#include "core/route/Route.h"

#include <QCryptographicHash>
#include <cmath>
#include <cstring>

namespace retrace::route {

QString waypointKindName(WaypointKind kind) {
  switch (kind) {
    case WaypointKind::Intermediate:
      return QStringLiteral("intermediate");
    case WaypointKind::Stop:
      return QStringLiteral("stop");
    case WaypointKind::Final:
      return QStringLiteral("final");
  }
  return QStringLiteral("intermediate");
}

std::optional<WaypointKind> parseWaypointKind(const QString& name) {
  if (name == QLatin1String("intermediate")) return WaypointKind::Intermediate;
  if (name == QLatin1String("stop")) return WaypointKind::Stop;
  if (name == QLatin1String("final")) return WaypointKind::Final;
  return std::nullopt;
}

bool sameImage(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  if (a.rows != b.rows || a.cols != b.cols || a.type() != b.type()) return false;
  const size_t rowBytes = size_t(a.cols) * a.elemSize();
  for (int r = 0; r < a.rows; ++r) {
    if (std::memcmp(a.ptr(r), b.ptr(r), rowBytes) != 0) return false;
  }
  return true;
}

QByteArray imageContentHash(const cv::Mat& image) {
  QCryptographicHash hash(QCryptographicHash::Sha1);
  const qint32 header[3] = {image.cols, image.rows, image.empty() ? -1 : image.type()};
  hash.addData(QByteArrayView(reinterpret_cast<const char*>(header), sizeof header));
  const qsizetype rowBytes = qsizetype(image.cols) * qsizetype(image.elemSize());
  for (int r = 0; r < image.rows; ++r) {
    hash.addData(QByteArrayView(reinterpret_cast<const char*>(image.ptr(r)), rowBytes));
  }
  return hash.result();
}

bool operator==(const Waypoint& a, const Waypoint& b) {
  return a.kind == b.kind && a.odometry == b.odometry && a.groundTruth == b.groundTruth &&
         a.t_s == b.t_s && a.notes == b.notes && sameImage(a.image, b.image);
}

int Route::count(WaypointKind kind) const {
  int n = 0;
  for (const Waypoint& w : waypoints) n += w.kind == kind ? 1 : 0;
  return n;
}

std::optional<Pose2D> teachingStart(const Route& route) {
  const QJsonObject& t = route.teaching;
  if (!t.contains("start_x_m") || !t.contains("start_z_m") || !t.contains("start_heading_deg")) {
    return std::nullopt;
  }
  return Pose2D{t["start_x_m"].toDouble(), t["start_z_m"].toDouble(),
                t["start_heading_deg"].toDouble()};
}

double Route::taughtLength_m() const {
  double length = 0.0;
  for (size_t i = 1; i < waypoints.size(); ++i) {
    const Pose2D& p = waypoints[i - 1].odometry;
    const Pose2D& q = waypoints[i].odometry;
    length += std::hypot(q.x_m - p.x_m, q.z_m - p.z_m);
  }
  return length;
}

bool operator==(const Route& a, const Route& b) {
  return a.name == b.name && a.created == b.created && a.notes == b.notes && a.camera == b.camera &&
         a.features == b.features && a.teaching == b.teaching && a.world == b.world &&
         a.waypoints == b.waypoints;
}

}  // namespace retrace::route
