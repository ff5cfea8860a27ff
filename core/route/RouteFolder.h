#pragma once

// Internal to RouteStorage: the paths of a route folder and of the leftovers of interrupted saves
// beside it (.NAME.retrace.backup, .NAME.retrace.tmp-XXXXXX), and moving the backup of an
// interrupted save back into place. Not part of the public API (RouteStorage.h is).

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <optional>

#include "core/route/RouteError.h"

namespace retrace::route {

class FileSystem;

namespace detail {

QString routeJsonName();

/// The absolute, clean path of `folder`.
QString absolute(const QString& folder);

/// The prefix of the leftovers of `folder`: PARENT/.NAME.retrace.
QString leftoverPrefix(const QString& folder);

bool isDirectory(const QString& path);

QByteArray sha1(const QByteArray& bytes);

/// Reads route.json: a regular file of at most input_limits::kRouteJsonBytes.
std::optional<QByteArray> readRouteJson(const QString& path, QString* reason);

/// Moves a leftover backup back into place when the folder itself is missing, i.e. a save was
/// interrupted between its two renames. Returns a notice, or an error when the move fails. A
/// backup that is not a route is not ours, and stays where it is.
std::optional<RouteError> restoreBackup(FileSystem& fs, const QString& folder,
                                        const QString& display, QStringList* notices);

}  // namespace detail

}  // namespace retrace::route
