#include "core/route/RouteFolder.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>

#include "core/InputFile.h"
#include "core/Logging.h"
#include "core/route/FileSystem.h"
#include "core/route/RouteJson.h"
#include "core/route/RouteStorage.h"

// The paths of a route folder and its leftovers, and what a save may replace; RouteStorage's
// backupPath(), temporaryPaths() and checkDestination().
namespace retrace::route {

namespace detail {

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

std::optional<QByteArray> readRouteJson(const QString& path, QString* reason) {
  return readInputFile(path, input_limits::kRouteJsonBytes, reason);
}

}  // namespace detail

using detail::absolute;
using detail::isDirectory;
using detail::leftoverPrefix;
using detail::readRouteJson;
using detail::routeJsonName;

namespace {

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

}  // namespace

namespace detail {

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

}  // namespace detail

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

}  // namespace retrace::route
