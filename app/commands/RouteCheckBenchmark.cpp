#include "app/commands/RouteCheckBenchmark.h"

#include <sys/resource.h>
#include <QCoreApplication>
#include <QDateTime>
#include <QProcess>
#include <QTemporaryDir>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/route/FeatureCache.h"
#include "core/route/RouteStorage.h"
#include "hardware/sim/Renderer.h"

namespace retrace::app {

namespace {

using Clock = std::chrono::steady_clock;

/// CPU time of the whole process: the loader reads the images on several threads.
double processCpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

/// CPU time of the finished child processes (user + system).
double childrenCpu_ms() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
         double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// A route of `count` waypoints with grey 320x240 images rendered along the world's route.
route::Route renderedRoute(const sim::World& world, int count) {
  sim::RenderOptions options;
  options.width = 320;
  options.height = 240;
  sim::Renderer renderer(world, options);
  route::Route r;
  r.name = QStringLiteral("bench");
  r.created = QDateTime::currentDateTimeUtc();
  r.camera = renderer.model();
  r.features = vision::FeatureType::Sift;
  const std::vector<Pose2D> poses = posesAlongRoute(world, count);
  for (int i = 0; i < count; ++i) {
    route::Waypoint w;
    w.kind = i == count - 1 ? route::WaypointKind::Final : route::WaypointKind::Intermediate;
    cv::Mat image = renderer.render(poses[std::size_t(i) % poses.size()], 0.5 * i);
    if (image.channels() == 3) cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
    w.image = image;
    w.odometry = poses[std::size_t(i) % poses.size()];
    w.t_s = 0.5 * i;
    r.waypoints.push_back(std::move(w));
  }
  return r;
}

/// Features of SIFT's size and layout, without SIFT's cost (the benchmark times reading them).
vision::FeatureSet siftSizedFeatures(const cv::Mat& image) {
  vision::FeatureSet set;
  cv::RNG rng(std::uint64_t(image.at<uchar>(image.rows / 2, image.cols / 2)) + 1);
  for (int i = 0; i < 500; ++i) {
    set.keypoints.emplace_back(rng.uniform(0.f, float(image.cols)),
                               rng.uniform(0.f, float(image.rows)), rng.uniform(1.f, 20.f),
                               rng.uniform(0.f, 360.f), rng.uniform(0.f, 0.1f), rng.uniform(0, 4));
  }
  set.descriptors.create(500, 128, CV_32F);
  rng.fill(set.descriptors, cv::RNG::UNIFORM, 0.f, 255.f);
  return set;
}

/// Times `samples` checks of the route folder.
BenchRow timeChecks(const QString& folder, const QString& configuration, int samples) {
  BenchRow row;
  row.configuration = configuration;
  BenchDetail load{QStringLiteral("load_ms"), {}};
  BenchDetail cache{QStringLiteral("cache_ms"), {}};
  BenchDetail cached{QStringLiteral("cached_images"), {}};
  for (int i = 0; i < samples; ++i) {
    const double cpu0 = processCpu_ms();
    const auto t0 = Clock::now();
    const route::LoadResult loaded = route::RouteStorage::load(folder);
    const double load_ms = msSince(t0);
    if (!loaded.ok()) {
      std::fprintf(stderr, "%s\n", qPrintable(loaded.error->toString()));
      return row;
    }
    const auto t1 = Clock::now();
    const route::FeatureCache::Summary summary =
        route::FeatureCache::inspect(folder, *loaded.route);
    cache.values.push_back(msSince(t1));
    row.samples_ms.push_back(msSince(t0));
    row.cpu_ms.push_back(processCpu_ms() - cpu0);
    load.values.push_back(load_ms);
    cached.values.push_back(summary.cached);
  }
  row.details = {load, cache, cached};
  return row;
}

/// Times `samples` runs of the whole command, `retrace route check FOLDER`, as a user runs it:
/// process start-up (loading Qt's and OpenCV's libraries) included.
BenchRow timeCommand(const QString& folder, const QString& configuration, int samples) {
  BenchRow row;
  row.configuration = configuration;
  for (int i = 0; i < samples; ++i) {
    QProcess process;
    process.setProgram(QCoreApplication::applicationFilePath());
    process.setArguments({QStringLiteral("route"), QStringLiteral("check"), folder});
    process.setStandardOutputFile(QProcess::nullDevice());
    process.setStandardErrorFile(QProcess::nullDevice());
    const double cpu0 = childrenCpu_ms();
    const auto t0 = Clock::now();
    process.start();
    if (!process.waitForFinished(-1) || process.exitStatus() != QProcess::NormalExit ||
        process.exitCode() != 0) {
      std::fprintf(stderr, "%s\n",
                   qPrintable(QCoreApplication::translate("RouteCheckBenchmark",
                                                          "retrace route check %1 failed (exit %2)")
                                  .arg(folder)
                                  .arg(process.exitCode())));
      return row;
    }
    row.samples_ms.push_back(msSince(t0));
    row.cpu_ms.push_back(childrenCpu_ms() - cpu0);
  }
  return row;
}

}  // namespace

std::vector<BenchRow> benchRouteCheck(const BenchInput& in) {
  const auto t0 = Clock::now();
  QTemporaryDir dir;
  if (!dir.isValid()) return {};
  const QString folder = dir.path() + QStringLiteral("/bench.retrace");
  const route::Route r = renderedRoute(in.world, in.waypoints);
  if (!route::RouteStorage::save(r, folder).ok()) return {};
  const double setup_ms = msSince(t0);

  std::vector<BenchRow> rows;
  const QString size = QStringLiteral("%1 wp").arg(in.waypoints);
  rows.push_back(timeChecks(folder, size + QStringLiteral(", no cache"), in.frames));
  rows.back().setup_ms = setup_ms;
  rows.push_back(timeCommand(folder, size + QStringLiteral(", no cache, command"), in.frames));

  const auto t1 = Clock::now();
  route::FeatureCache cache(folder, r.features, QStringLiteral("bench"), &siftSizedFeatures);
  cache.build(r);
  rows.push_back(timeChecks(folder, size + QStringLiteral(", cache"), in.frames));
  rows.back().setup_ms = msSince(t1);
  rows.push_back(timeCommand(folder, size + QStringLiteral(", cache, command"), in.frames));
  return rows;
}

}  // namespace retrace::app
