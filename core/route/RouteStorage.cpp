#include "core/route/RouteStorage.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <atomic>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>
#include <vector>

#include "core/InputFile.h"
#include "core/Logging.h"
#include "core/route/FileSystem.h"
#include "core/route/RouteFolder.h"
#include "core/route/RouteJson.h"
#include "core/vision/ImageDecoder.h"

// RouteStorage::load(). The rules of a route folder and its leftovers are in RouteFolder.cpp, the
// atomic save in RouteStorageSave.cpp.
namespace retrace::route {

using detail::absolute;
using detail::isDirectory;
using detail::readRouteJson;
using detail::restoreBackup;
using detail::routeJsonName;
using detail::sha1;

namespace {

/// A waypoint's image as load() reads it, or why it cannot be used.
struct LoadedImage {
  std::optional<RouteError> error;
  cv::Mat image;
  std::optional<ImageFileOrigin> origin;
};

/// Reads, decodes and checks the image of waypoint `index` at `relative` inside `folder`.
LoadedImage loadWaypointImage(const QString& folder, const QString& display,
                              const QString& jsonDisplay, const QString& relative,
                              const CameraModel& camera, std::size_t index) {
  LoadedImage result;
  const QString field = QStringLiteral("waypoints[%1].image").arg(index);
  const QString path = QDir::cleanPath(folder + QLatin1Char('/') + relative);
  const QString imageDisplay = display + QLatin1Char('/') + relative;
  if (!QFileInfo::exists(path) && !QFileInfo(path).isSymLink()) {
    result.error = RouteError{
        jsonDisplay, field,
        QCoreApplication::translate("RouteStorage", "the image file \"%1\" does not exist")
            .arg(relative)};
    return result;
  }
  if (const auto outside = pathOutsideFolder(path, folder)) {
    result.error = RouteError{
        jsonDisplay, field,
        QCoreApplication::translate("RouteStorage",
                                    "the image file \"%1\" leads outside the route folder (to "
                                    "%2); a route's images must be inside its folder")
            .arg(relative, QDir::toNativeSeparators(*outside))};
    return result;
  }
  QString reason;
  QByteArray imageBytes;
  result.image = vision::readImageFile(path, cv::IMREAD_UNCHANGED, &reason, &imageBytes);
  if (result.image.empty()) {
    result.error = RouteError{imageDisplay, field, reason};
    return result;
  }
  if (auto error = checkWaypointImage(result.image, camera, imageDisplay, field)) {
    result.error = std::move(error);
    return result;
  }
  result.origin = ImageFileOrigin{path, sha1(imageBytes), imageContentHash(result.image)};
  return result;
}

/// Calls `work(i)` for every i in [0, count), on up to as many threads as the machine has cores.
/// `work` must be safe to run concurrently for different indices.
void forEachIndex(std::size_t count, const std::function<void(std::size_t)>& work) {
  const std::size_t threads =
      std::min<std::size_t>({std::max(1u, std::thread::hardware_concurrency()), 8, count});
  std::atomic<std::size_t> next{0};
  auto drain = [&] {
    for (std::size_t i = next++; i < count; i = next++) work(i);
  };
  std::vector<std::thread> helpers;
  for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(drain);
  drain();
  for (std::thread& helper : helpers) helper.join();
}

}  // namespace

LoadResult RouteStorage::load(const QString& folderArgument, const LoadOptions& options) {
  FileSystem& fs = options.fileSystem ? *options.fileSystem : FileSystem::local();
  LoadResult result;
  // NAME.retrace/route.json names the route too.
  const QFileInfo given(QDir::cleanPath(folderArgument));
  const QString folderPath = given.isFile() && given.fileName() == routeJsonName()
                                 ? given.path()
                                 : QDir::cleanPath(folderArgument);
  const QString display = folderPath;
  const QString folder = absolute(folderPath);
  auto failWith = [&](RouteError error) {
    result.error = std::move(error);
    return result;
  };

  if (options.recoverBackup) {
    if (auto error = restoreBackup(fs, folder, display, &result.notices)) return failWith(*error);
  }
  if (!QFileInfo::exists(folder)) {
    QString problem =
        QCoreApplication::translate("RouteStorage", "the route folder does not exist");
    if (isDirectory(backupPath(folder))) {
      problem += QCoreApplication::translate("RouteStorage", " (a backup exists: %1)")
                     .arg(QDir::toNativeSeparators(backupPath(folder)));
    } else if (const QStringList tmp = temporaryPaths(folder); !tmp.isEmpty()) {
      problem += QCoreApplication::translate("RouteStorage",
                                             " (an unfinished save left %1, which is not a "
                                             "complete route)")
                     .arg(QDir::toNativeSeparators(tmp.first()));
    }
    return failWith(RouteError{display, QString(), problem});
  }
  if (!isDirectory(folder)) {
    return failWith(
        RouteError{display, QString(),
                   QCoreApplication::translate("RouteStorage",
                                               "not a folder; a route is a NAME.retrace "
                                               "folder with route.json and images/")});
  }
  const QStringList leftovers =
      temporaryPaths(folder) +
      (isDirectory(backupPath(folder)) ? QStringList{backupPath(folder)} : QStringList{});
  for (const QString& leftover : leftovers) {
    result.notices << QCoreApplication::translate(
                          "RouteStorage",
                          "%1: ignored %2, left by an interrupted save; the next save removes it")
                          .arg(display, QDir::toNativeSeparators(leftover));
  }

  const QString jsonDisplay = display + QLatin1Char('/') + routeJsonName();
  const QString jsonPath = folder + QLatin1Char('/') + routeJsonName();
  if (!QFileInfo::exists(jsonPath)) {
    return failWith(
        RouteError{jsonDisplay, QString(),
                   QCoreApplication::translate("RouteStorage", "the file does not exist")});
  }
  QString reason;
  const auto bytes = readRouteJson(jsonPath, &reason);
  if (!bytes) return failWith(RouteError{jsonDisplay, QString(), reason});
  Route route;
  QStringList imagePaths;
  if (auto error = parseRouteJson(*bytes, jsonDisplay, &route, &imagePaths)) {
    return failWith(*error);
  }

  // Reading and decoding the images is most of a long route's load: spread it over the cores.
  // Each image is checked on its own; the first waypoint (in order) with a problem is reported.
  std::vector<LoadedImage> images(route.waypoints.size());
  forEachIndex(images.size(), [&](std::size_t i) {
    images[i] =
        loadWaypointImage(folder, display, jsonDisplay, imagePaths[qsizetype(i)], route.camera, i);
  });
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    if (images[i].error) return failWith(*images[i].error);
    Waypoint& w = route.waypoints[i];
    w.image = std::move(images[i].image);
    w.imageOrigin = std::move(images[i].origin);
  }
  qCDebug(lcRoute) << "loaded" << display << route.waypoints.size() << "waypoints";
  result.route = std::move(route);
  return result;
}

}  // namespace retrace::route
