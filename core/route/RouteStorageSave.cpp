#include "core/route/RouteStorage.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QHash>
#include <QJsonDocument>
#include <QRandomGenerator>
#include <QSet>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "core/InputFile.h"
#include "core/Logging.h"
#include "core/route/FeatureCache.h"
#include "core/route/FileSystem.h"
#include "core/route/RouteFolder.h"
#include "core/route/RouteJson.h"

// RouteStorage::save() and adoptSavedImages(): the atomic save (see RouteStorage.h).
namespace retrace::route {

using detail::absolute;
using detail::isDirectory;
using detail::leftoverPrefix;
using detail::restoreBackup;
using detail::routeJsonName;
using detail::sha1;

namespace {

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

}  // namespace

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
