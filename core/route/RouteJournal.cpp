#include "core/route/RouteJournal.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/Logging.h"
#include "core/route/FileSystem.h"
#include "core/route/RouteJson.h"

namespace retrace::route {

RouteJournal::RouteJournal(QString folder, FileSystem* fileSystem)
    : folder_(QDir::cleanPath(QFileInfo(folder).absoluteFilePath())),
      fs_(fileSystem ? fileSystem : &FileSystem::local()) {}

std::optional<RouteError> RouteJournal::begin(const Route& header) {
  if (started_) {
    return RouteError{folder_, QString(),
                      QCoreApplication::translate("RouteJournal", "the journal is already open")};
  }
  if (QFileInfo::exists(folder_)) {
    return RouteError{
        folder_, QString(),
        QCoreApplication::translate("RouteJournal", "already exists; recover or discard it first")};
  }
  QString reason;
  // The folder it lives in may not exist yet (the application's data folder on a first run).
  const QString parent = QFileInfo(folder_).absolutePath();
  if (!QDir().mkpath(parent)) {
    return RouteError{parent, QString(),
                      QCoreApplication::translate("RouteJournal", "cannot create the folder")};
  }
  for (const QString& dir : {folder_, folder_ + QStringLiteral("/images")}) {
    if (!fs_->makeDirectory(dir, &reason)) {
      return RouteError{
          dir, QString(),
          QCoreApplication::translate("RouteJournal", "cannot create: %1").arg(reason)};
    }
  }
  fs_->syncDirectory(QFileInfo(folder_).path());
  route_ = header;
  route_.waypoints.clear();
  started_ = true;
  for (const Waypoint& w : header.waypoints) {
    if (auto error = append(w)) return error;
  }
  return std::nullopt;
}

std::optional<RouteError> RouteJournal::append(const Waypoint& waypoint) {
  if (!started_) {
    return RouteError{folder_, QString(),
                      QCoreApplication::translate("RouteJournal", "the journal is not open")};
  }
  Route candidate = route_;
  candidate.waypoints.push_back(waypoint);
  if (auto error = validateRoute(candidate, folder_)) return error;

  const int index = int(candidate.waypoints.size()) - 1;
  std::vector<uchar> png;
  bool encoded = false;
  try {
    encoded = cv::imencode(".png", waypoint.image, png);
  } catch (const cv::Exception& e) {
    qCWarning(lcRoute) << "PNG encoding failed:" << e.what();
  }
  const QString field = QStringLiteral("waypoints[%1].image").arg(index);
  if (!encoded) {
    return RouteError{
        folder_, field,
        QCoreApplication::translate("RouteJournal", "the image cannot be encoded as PNG")};
  }
  const QByteArray data(reinterpret_cast<const char*>(png.data()), qsizetype(png.size()));
  const QString path = folder_ + QLatin1Char('/') + waypointImageFileName(index);
  QString reason;
  if (!fs_->writeFile(path, data, &reason)) {
    return RouteError{path, field,
                      QCoreApplication::translate("RouteJournal", "cannot write: %1").arg(reason)};
  }
  fs_->syncDirectory(QFileInfo(path).path());
  candidate.waypoints.back().imageOrigin =
      ImageFileOrigin{path, QCryptographicHash::hash(data, QCryptographicHash::Sha1),
                      imageContentHash(waypoint.image)};
  if (auto error = writeRouteJson(candidate)) return error;
  route_ = std::move(candidate);
  return std::nullopt;
}

std::optional<RouteError> RouteJournal::setKind(int index, WaypointKind kind) {
  if (index < 0 || index >= int(route_.waypoints.size())) {
    return RouteError{folder_, QStringLiteral("waypoints[%1]").arg(index),
                      QCoreApplication::translate("RouteJournal", "no such waypoint")};
  }
  Route candidate = route_;
  candidate.waypoints[size_t(index)].kind = kind;
  if (auto error = validateRoute(candidate, folder_)) return error;
  if (auto error = writeRouteJson(candidate)) return error;
  route_ = std::move(candidate);
  return std::nullopt;
}

std::optional<RouteError> RouteJournal::writeRouteJson(const Route& route) {
  const QString path = folder_ + QStringLiteral("/route.json");
  QString reason;
  if (!fs_->writeFile(path, QJsonDocument(routeToJson(route)).toJson(QJsonDocument::Indented),
                      &reason)) {
    return RouteError{path, QString(),
                      QCoreApplication::translate("RouteJournal", "cannot write: %1").arg(reason)};
  }
  fs_->syncDirectory(folder_);
  return std::nullopt;
}

SaveResult RouteJournal::finish(const QString& destination) {
  Route finished = route_;
  if (!finished.waypoints.empty()) finished.waypoints.back().kind = WaypointKind::Final;
  SaveOptions options;
  options.fileSystem = fs_;
  SaveResult result = RouteStorage::save(finished, destination, options);
  if (!result.ok()) return result;
  QString reason;
  if (!fs_->removeTree(folder_, &reason)) {
    result.notices << QCoreApplication::translate("RouteJournal", "cannot remove %1: %2")
                          .arg(QDir::toNativeSeparators(folder_), reason);
  }
  route_ = std::move(finished);
  started_ = false;
  return result;
}

std::optional<RouteError> RouteJournal::discard() {
  QString reason;
  if (!fs_->removeTree(folder_, &reason)) {
    return RouteError{folder_, QString(),
                      QCoreApplication::translate("RouteJournal", "cannot remove: %1").arg(reason)};
  }
  route_.waypoints.clear();
  started_ = false;
  return std::nullopt;
}

bool RouteJournal::hasRecoverableRoute(const QString& folder) {
  return QFileInfo(QDir::cleanPath(folder) + QStringLiteral("/route.json")).isFile();
}

LoadResult RouteJournal::recover(const QString& folder, FileSystem* fileSystem) {
  LoadOptions options;
  options.fileSystem = fileSystem;
  options.recoverBackup = false;
  LoadResult result = RouteStorage::load(folder, options);
  if (result.ok()) {
    const QString notice =
        QCoreApplication::translate("RouteJournal", "recovered %n waypoint(s) from the autosave %1",
                                    nullptr, int(result.route->waypoints.size()))
            .arg(QDir::toNativeSeparators(QDir::cleanPath(folder)));
    qCInfo(lcRoute).noquote() << notice;
    result.notices << notice;
  }
  return result;
}

}  // namespace retrace::route
