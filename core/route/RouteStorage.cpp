#include "core/route/RouteStorage.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QJsonDocument>
#include <QRandomGenerator>
#include <QSet>
#include <algorithm>
#include <atomic>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>
#include <vector>

#include "core/InputFile.h"
#include "core/Logging.h"
#include "core/route/FeatureCache.h"
#include "core/route/FileSystem.h"
#include "core/route/RouteJson.h"
#include "core/vision/ImageDecoder.h"

namespace retrace::route {

namespace {

QString routeJsonName() { return QStringLiteral("route.json"); }

QString absolute(const QString& folder) {
  return QDir::cleanPath(QFileInfo(QDir::cleanPath(folder)).absoluteFilePath());
}

QString leftoverPrefix(const QString& folder) {
  const QFileInfo info(absolute(folder));
  return info.path() + QStringLiteral("/.") + info.fileName();
}

bool isDirectory(const QString& path) { return QFileInfo(path).isDir(); }

QByteArray sha1(const QByteArray& bytes) {
  return QCryptographicHash::hash(bytes, QCryptographicHash::Sha1);
}

/// Reads route.json: a regular file of at most input_limits::kRouteJsonBytes.
std::optional<QByteArray> readRouteJson(const QString& path, QString* reason) {
  return readInputFile(path, input_limits::kRouteJsonBytes, reason);
}

/// Nothing when the folder `path` holds a route (its route.json parses as one), else why not.
std::optional<QString> whyNotARoute(const QString& path) {
  const QString json = path + QLatin1Char('/') + routeJsonName();
  if (!QFileInfo(json).isFile()) {
    return QCoreApplication::translate("RouteStorage", "it holds other things and no route.json");
  }
  QString reason;
  const auto bytes = readRouteJson(json, &reason);
  if (!bytes) {
    return QCoreApplication::translate("RouteStorage", "its route.json cannot be read: %1")
        .arg(reason);
  }
  Route route;
  QStringList imagePaths;
  if (auto error = parseRouteJson(*bytes, json, &route, &imagePaths)) {
    QString problem = error->field.isEmpty() ? error->problem
                                             : error->field + QStringLiteral(": ") + error->problem;
    return QCoreApplication::translate("RouteStorage", "its route.json is not a route (%1)")
        .arg(problem);
  }
  return std::nullopt;
}

/// Nothing when a save may replace the existing folder `path` (it is empty or a route), else why
/// not.
std::optional<QString> whyNotReplaceable(const QString& path) {
  const QDir dir(path);
  if (!dir.isReadable()) {
    return QCoreApplication::translate("RouteStorage", "its contents cannot be listed");
  }
  const QStringList entries =
      dir.entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot);
  if (entries.isEmpty()) return std::nullopt;
  return whyNotARoute(path);
}

/// The refusal of a save to `path`, which is not replaceable for `why`.
RouteError notARouteFolder(const QString& path, const QString& why) {
  return RouteError{QDir::toNativeSeparators(path), QString(),
                    QCoreApplication::translate(
                        "RouteStorage",
                        "not a route folder: %1. A save replaces the whole folder, so only an "
                        "empty folder or a route is replaced; choose another name")
                        .arg(why)};
}

/// Moves a leftover backup back into place when the folder itself is missing, i.e. a save was
/// interrupted between its two renames. Returns a notice, or an error when the move fails. A
/// backup that is not a route is not ours, and stays where it is.
std::optional<RouteError> restoreBackup(FileSystem& fs, const QString& folder,
                                        const QString& display, QStringList* notices) {
  const QString backup = RouteStorage::backupPath(folder);
  if (isDirectory(folder) || !isDirectory(backup)) return std::nullopt;
  if (whyNotARoute(backup)) return std::nullopt;
  QString reason;
  if (!fs.rename(backup, folder, &reason)) {
    return RouteError{display, QString(),
                      QCoreApplication::translate("RouteStorage",
                                                  "the route is missing and its backup %1 from "
                                                  "an interrupted save cannot be moved back: %2")
                          .arg(QDir::toNativeSeparators(backup), reason)};
  }
  fs.syncDirectory(QFileInfo(folder).path());
  const QString notice =
      QCoreApplication::translate("RouteStorage",
                                  "%1: recovered the last good copy from the backup of an "
                                  "interrupted save")
          .arg(display);
  qCWarning(lcRoute).noquote() << notice;
  *notices << notice;
  return std::nullopt;
}

QString randomSuffix() {
  static const char alphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  QString suffix;
  for (int i = 0; i < 6; ++i) {
    suffix += QLatin1Char(alphabet[QRandomGenerator::global()->bounded(int(sizeof alphabet) - 1)]);
  }
  return suffix;
}

/// Links the previous copy's cache files of images that remain into the new copy. The cache can
/// always be rebuilt, so a failure here is logged and does not fail the save.
void carryFeatureCache(FileSystem& fs, const QString& from, const QString& to,
                       const QSet<QByteArray>& imageHashes) {
  const QDir cache(from + QLatin1Char('/') + FeatureCache::folderName());
  if (!cache.exists()) return;
  const QString target = to + QLatin1Char('/') + FeatureCache::folderName();
  QString reason;
  for (const QString& type : cache.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
    const QDir typeDir(cache.filePath(type));
    const QStringList files =
        typeDir.entryList({QStringLiteral("*.yml.gz")}, QDir::Files, QDir::Name);
    for (const QString& name : files) {
      const QByteArray hash = QByteArray::fromHex(name.chopped(7).toLatin1());
      if (!imageHashes.contains(hash)) continue;  // the image is gone: drop its features
      for (const QString& dir : {target, target + QLatin1Char('/') + type}) {
        if (!isDirectory(dir) && !fs.makeDirectory(dir, &reason)) {
          qCWarning(lcRoute) << "feature cache not kept:" << dir << reason;
          return;
        }
      }
      if (!fs.linkOrCopy(typeDir.filePath(name),
                         target + QLatin1Char('/') + type + QLatin1Char('/') + name, &reason)) {
        qCWarning(lcRoute) << "feature cache file not kept:" << typeDir.filePath(name) << reason;
      }
    }
  }
}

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

QString RouteStorage::backupPath(const QString& folder) {
  return leftoverPrefix(folder) + QStringLiteral(".backup");
}

std::optional<RouteError> RouteStorage::checkDestination(const QString& folderArgument) {
  const QString folder = absolute(folderArgument);
  if (QFileInfo::exists(folder) && !isDirectory(folder)) {
    return RouteError{QDir::cleanPath(folderArgument), QString(),
                      QCoreApplication::translate(
                          "RouteStorage", "cannot save: a file of that name is in the way")};
  }
  if (isDirectory(folder)) {
    if (auto why = whyNotReplaceable(folder)) return notARouteFolder(folder, *why);
  }
  // A save moves the backup of an interrupted save back, or removes it.
  if (const QString backup = backupPath(folder); isDirectory(backup)) {
    if (auto why = whyNotReplaceable(backup)) return notARouteFolder(backup, *why);
  }
  return std::nullopt;
}

QStringList RouteStorage::temporaryPaths(const QString& folder) {
  const QFileInfo prefix(leftoverPrefix(folder));
  QStringList paths;
  const QDir parent(prefix.path());
  const QStringList names =
      parent.entryList({prefix.fileName() + QStringLiteral(".tmp-*")},
                       QDir::Dirs | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
  for (const QString& name : names) paths << parent.filePath(name);
  return paths;
}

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

SaveResult RouteStorage::save(const Route& route, const QString& folderArgument,
                              const SaveOptions& options) {
  FileSystem& fs = options.fileSystem ? *options.fileSystem : FileSystem::local();
  SaveResult result;
  const QString display = QDir::cleanPath(folderArgument);
  const QString folder = absolute(folderArgument);
  const QString parent = QFileInfo(folder).path();
  const QString backup = backupPath(folder);
  auto failWith = [&](const QString& file, const QString& field, const QString& problem) {
    result.error = RouteError{file, field, problem};
    return result;
  };

  if (auto error = validateRoute(route, display)) {
    result.error = error;
    return result;
  }
  if (!isDirectory(parent)) {
    return failWith(
        display, QString(),
        QCoreApplication::translate("RouteStorage", "cannot save: the folder %1 does not exist")
            .arg(QDir::toNativeSeparators(parent)));
  }
  // Only an empty folder or a route is replaced, and a backup is removed only when it is one:
  // nothing else of the user's is ever moved or deleted.
  if (auto error = checkDestination(folderArgument)) {
    result.error = error;
    result.refused = true;
    return result;
  }

  // Leftovers of an interrupted save: the backup is the last good copy when the folder is gone.
  if (auto error = restoreBackup(fs, folder, display, &result.notices)) {
    result.error = error;
    return result;
  }
  QString reason;
  if (isDirectory(backup) && !fs.removeTree(backup, &reason)) {
    return failWith(display, QString(),
                    QCoreApplication::translate("RouteStorage",
                                                "cannot remove %1, left by an interrupted save: "
                                                "%2")
                        .arg(QDir::toNativeSeparators(backup), reason));
  }
  for (const QString& leftover : temporaryPaths(folder)) {
    if (!fs.removeTree(leftover, &reason)) {
      result.notices << QCoreApplication::translate("RouteStorage", "cannot remove %1: %2")
                            .arg(QDir::toNativeSeparators(leftover), reason);
    }
  }

  // 1. A new copy in a temporary folder beside the destination (same file system: renames are
  // atomic and links work).
  const QString unchanged =
      QCoreApplication::translate("RouteStorage", "; the previous copy is unchanged");
  QString tmp;
  for (int attempt = 0; attempt < 16 && tmp.isEmpty(); ++attempt) {
    const QString candidate = leftoverPrefix(folder) + QStringLiteral(".tmp-") + randomSuffix();
    if (QFileInfo::exists(candidate)) continue;
    if (!fs.makeDirectory(candidate, &reason)) {
      return failWith(
          QDir::toNativeSeparators(candidate), QString(),
          QCoreApplication::translate("RouteStorage", "cannot create the temporary folder: %1")
                  .arg(reason) +
              unchanged);
    }
    tmp = candidate;
  }
  if (tmp.isEmpty()) {
    return failWith(
        display, QString(),
        QCoreApplication::translate("RouteStorage", "cannot find a free temporary folder name"));
  }
  auto abandon = [&](const QString& file, const QString& field, const QString& problem) {
    QString why;
    if (!fs.removeTree(tmp, &why)) {
      result.notices << QCoreApplication::translate("RouteStorage", "cannot remove %1: %2")
                            .arg(QDir::toNativeSeparators(tmp), why);
    }
    result.origins.clear();
    result.imagesEncoded = result.imagesLinked = 0;
    return failWith(file, field, problem);
  };
  if (!fs.makeDirectory(tmp + QStringLiteral("/images"), &reason)) {
    return abandon(
        QDir::toNativeSeparators(tmp + QStringLiteral("/images")), QString(),
        QCoreApplication::translate("RouteStorage", "cannot create: %1").arg(reason) + unchanged);
  }

  // 2. The images: linked when a file already holds the same pixels (one that an image of the
  // route was read from or written to, checked byte for byte), else encoded.
  QHash<QByteArray, ImageFileOrigin> knownFiles;
  for (const Waypoint& w : route.waypoints) {
    if (w.imageOrigin) knownFiles.insert(w.imageOrigin->pixelSha1, *w.imageOrigin);
  }
  QSet<QByteArray> hashes;
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    const Waypoint& w = route.waypoints[i];
    const QString field = QStringLiteral("waypoints[%1].image").arg(i);
    const QString relative = waypointImageFileName(int(i));
    const QString target = tmp + QLatin1Char('/') + relative;
    ImageFileOrigin origin{folder + QLatin1Char('/') + relative, QByteArray(),
                           imageContentHash(w.image)};
    hashes.insert(origin.pixelSha1);
    if (const auto known = knownFiles.constFind(origin.pixelSha1); known != knownFiles.cend()) {
      QString readReason;
      const auto bytes = readInputFile(known->path, input_limits::kImageBytes, &readReason);
      if (bytes && sha1(*bytes) == known->fileSha1) {
        // Link only files of the previous copy, which goes away; copy anything else (another
        // route, a journal) so that no two routes share a file.
        const bool ownFile = known->path.startsWith(folder + QLatin1Char('/'));
        if (!(ownFile ? fs.linkOrCopy(known->path, target, &reason)
                      : fs.copyFile(known->path, target, &reason))) {
          return abandon(
              QDir::toNativeSeparators(target), field,
              QCoreApplication::translate("RouteStorage", "cannot link or copy %1 here: %2")
                      .arg(QDir::toNativeSeparators(known->path), reason) +
                  unchanged);
        }
        origin.fileSha1 = known->fileSha1;
        result.origins.push_back(origin);
        ++result.imagesLinked;
        continue;
      }
    }
    std::vector<uchar> png;
    bool encoded = false;
    try {
      encoded = cv::imencode(".png", w.image, png);
    } catch (const cv::Exception& e) {
      qCWarning(lcRoute) << "PNG encoding failed:" << e.what();
    }
    if (!encoded) {
      return abandon(
          display, field,
          QCoreApplication::translate("RouteStorage", "the image cannot be encoded as PNG") +
              unchanged);
    }
    const QByteArray data(reinterpret_cast<const char*>(png.data()), qsizetype(png.size()));
    if (!fs.writeFile(target, data, &reason)) {
      return abandon(
          QDir::toNativeSeparators(target), field,
          QCoreApplication::translate("RouteStorage", "cannot write: %1").arg(reason) + unchanged);
    }
    origin.fileSha1 = sha1(data);
    result.origins.push_back(origin);
    ++result.imagesEncoded;
  }

  // 3. The feature cache of the images that remain.
  carryFeatureCache(fs, folder, tmp, hashes);

  // 4. route.json, last: a folder with it is complete.
  const QByteArray json = QJsonDocument(routeToJson(route)).toJson(QJsonDocument::Indented);
  const QString jsonPath = tmp + QLatin1Char('/') + routeJsonName();
  if (!fs.writeFile(jsonPath, json, &reason)) {
    return abandon(
        QDir::toNativeSeparators(jsonPath), QString(),
        QCoreApplication::translate("RouteStorage", "cannot write: %1").arg(reason) + unchanged);
  }
  fs.syncDirectory(tmp + QStringLiteral("/images"));
  fs.syncDirectory(tmp);

  // 5. The swap: previous copy aside, new copy in, previous copy removed. What is there now is
  // checked again: it may have changed while the images were written.
  if (auto error = checkDestination(folderArgument)) {
    abandon(error->file, error->field, error->problem);
    result.refused = true;
    return result;
  }
  const bool hadPrevious = isDirectory(folder);
  if (hadPrevious && !fs.rename(folder, backup, &reason)) {
    return abandon(
        display, QString(),
        QCoreApplication::translate("RouteStorage", "cannot move the previous copy aside to %1: %2")
                .arg(QDir::toNativeSeparators(backup), reason) +
            unchanged);
  }
  if (!fs.rename(tmp, folder, &reason)) {
    QString problem =
        QCoreApplication::translate("RouteStorage", "cannot move the new copy %1 into place: %2")
            .arg(QDir::toNativeSeparators(tmp), reason);
    if (hadPrevious) {
      QString restoreReason;
      if (fs.rename(backup, folder, &restoreReason)) {
        problem += unchanged;
      } else {
        problem += QCoreApplication::translate("RouteStorage",
                                               "; the previous copy is in %1 (%2) and the next "
                                               "load moves it back")
                       .arg(QDir::toNativeSeparators(backup), restoreReason);
      }
    }
    return abandon(display, QString(), problem);
  }
  fs.syncDirectory(parent);
  if (hadPrevious && !fs.removeTree(backup, &reason)) {
    result.notices << QCoreApplication::translate("RouteStorage",
                                                  "cannot remove the previous copy %1: %2; the "
                                                  "next save removes it")
                          .arg(QDir::toNativeSeparators(backup), reason);
  }
  qCDebug(lcRoute) << "saved" << display << route.waypoints.size() << "waypoints,"
                   << result.imagesEncoded << "images encoded," << result.imagesLinked << "linked";
  return result;
}

void RouteStorage::adoptSavedImages(Route& route, const SaveResult& saved) {
  if (!saved.ok() || saved.origins.size() != route.waypoints.size()) return;
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    route.waypoints[i].imageOrigin = saved.origins[i];
  }
}

}  // namespace retrace::route
