// retrace_fuzz_route_json: route.json bytes through parseRouteJson() and validateRoute(), then,
// when they parse, through RouteStorage::load() of a scratch route folder whose images/0000.png
// to images/0003.png are 64×48 grey (the size of the corpus' routes), as `retrace route check`
// and `replay` load a route.
//
// Invariant: what parses passes validateRoute() without images, has one image path per waypoint,
// and a route load() accepts has finite poses and times.
#include <QDir>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/route/RouteJson.h"
#include "core/route/RouteStorage.h"
#include "tests/fuzz/FuzzScratch.h"

namespace {

using namespace retrace;

[[noreturn]] void violated(const char* what) {
  std::fprintf(stderr, "retrace_fuzz_route_json: %s\n", what);
  std::abort();
}

QString routeFolder() {
  const QString folder = fuzz::scratchDir() + QStringLiteral("/fuzz.retrace");
  QDir().mkpath(folder + QStringLiteral("/images"));
  for (int i = 0; i < 4; ++i) {
    cv::Mat image(48, 64, CV_8UC1, cv::Scalar(40 * i));
    cv::imwrite((folder + QLatin1Char('/') + route::waypointImageFileName(i)).toStdString(), image);
  }
  return folder;
}

bool finite(const Pose2D& p) {
  return std::isfinite(p.x_m) && std::isfinite(p.z_m) && std::isfinite(p.heading_deg);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const QString folder = routeFolder();
  const QByteArray bytes = fuzz::bytesOf(data, size);
  route::Route parsed;
  QStringList imagePaths;
  if (const auto error =
          route::parseRouteJson(bytes, QStringLiteral("route.json"), &parsed, &imagePaths)) {
    fuzz::note(QStringLiteral("refused: ") + error->toString());
    return 0;
  }
  if (imagePaths.size() != qsizetype(parsed.waypoints.size()))
    violated("a parsed route without one image path per waypoint");
  if (route::validateRoute(parsed, QStringLiteral("route.json"), route::ImageCheck::Skip))
    violated("parseRouteJson accepted a route validateRoute refuses");

  fuzz::writeFile(folder + QStringLiteral("/route.json"), bytes);
  const route::LoadResult loaded = route::RouteStorage::load(folder);
  if (!loaded.ok()) {
    fuzz::note(QStringLiteral("parsed, not loaded: ") + loaded.error->toString());
    return 0;
  }
  fuzz::note(QStringLiteral("loaded %1 waypoints").arg(loaded.route->waypoints.size()));
  for (const route::Waypoint& w : loaded.route->waypoints) {
    if (!finite(w.odometry) || !std::isfinite(w.t_s) || w.t_s < 0)
      violated("loaded a waypoint with a pose or time that is not finite");
    if (w.groundTruth && !finite(*w.groundTruth)) violated("loaded a ground truth not finite");
  }
  return 0;
}
