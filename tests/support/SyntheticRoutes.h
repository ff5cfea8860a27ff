// Synthetic routes and images, and small file helpers, for the tests that save, load, edit or
// check routes (core/route, the route commands, the Route mode).
#pragma once

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <opencv2/core.hpp>

#include "core/route/Route.h"

namespace retrace::test {

/// A deterministic image that differs with `seed`: gradients, a checkerboard and noise.
inline cv::Mat patternImage(int width, int height, int seed, int channels = 1) {
  cv::Mat image(height, width, CV_8UC(channels));
  cv::RNG rng(std::uint64_t(seed) * 7919u + 17u);
  for (int y = 0; y < height; ++y) {
    auto* row = image.ptr<uchar>(y);
    for (int x = 0; x < width * channels; ++x) {
      const int c = x % channels;
      const int px = x / channels;
      const int checker = ((px / 8 + y / 8 + seed) % 2) * 90;
      row[x] = uchar((px * 3 + y * 2 + c * 50 + checker + seed * 13 + rng.uniform(0, 20)) % 256);
    }
  }
  return image;
}

/// A route of `n` waypoints (intermediate ..., stop in the middle, final last) with awkward
/// doubles everywhere, so that a round trip that loses a bit shows.
inline route::Route syntheticRoute(int n, int width = 64, int height = 48, int channels = 1) {
  route::Route r;
  r.name = QStringLiteral("synthetic");
  r.created = QDateTime(QDate(2024, 5, 1), QTime(12, 34, 56, 789), Qt::UTC);
  r.notes = QStringLiteral("taught for the tests; Ünïcödé and \"quotes\"");
  r.camera = CameraModel::fromFov(width, height, 60.0, 47.0);
  r.camera.k1 = -0.1234567890123;
  r.camera.k2 = 1e-17;
  r.features = vision::FeatureType::Sift;
  r.teaching = QJsonObject{{QStringLiteral("speed_mps"), 0.1},
                           {QStringLiteral("turn_dps"), 4},
                           {QStringLiteral("method"), QStringLiteral("scripted")},
                           {QStringLiteral("people"), true}};
  r.world = QStringLiteral("builtin:hall-rectangle");
  for (int i = 0; i < n; ++i) {
    route::Waypoint w;
    w.kind = i == n - 1   ? route::WaypointKind::Final
             : i == n / 2 ? route::WaypointKind::Stop
                          : route::WaypointKind::Intermediate;
    w.image = patternImage(width, height, i, channels);
    w.odometry = Pose2D{0.1 * i + 0.2, -1.0 / 3.0 * i, 90.0 / 7.0 * i - 179.999999999};
    if (i % 2 == 0) w.groundTruth = Pose2D{0.1 * i + 0.2 + 1e-9, -1.0 / 3.0 * i, 1.0 / 3.0};
    w.t_s = 2.5 * i + 0.1;
    if (i == 1) w.notes = QStringLiteral("door on the left");
    r.waypoints.push_back(w);
  }
  return r;
}

/// The error line of a load or save result, or nothing, for failure messages.
template <class Result>
QByteArray why(const Result& result) {
  return result.error ? result.error->toString().toUtf8() : QByteArray("no error");
}

inline QByteArray readAll(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

inline bool writeAll(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
  return file.write(bytes) == bytes.size();
}

inline QJsonObject readJsonObject(const QString& path) {
  return QJsonDocument::fromJson(readAll(path)).object();
}

inline bool writeJsonObject(const QString& path, const QJsonObject& object) {
  return writeAll(path, QJsonDocument(object).toJson());
}

}  // namespace retrace::test
