#pragma once

#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "core/route/Route.h"
#include "core/route/RouteError.h"

namespace retrace::route {

class FileSystem;

/// How to load a route.
struct LoadOptions {
  /// Where the folder lives; nullptr means FileSystem::local().
  FileSystem* fileSystem = nullptr;
  /// When NAME.retrace is missing but the backup of an interrupted save (.NAME.retrace.backup)
  /// exists, move the backup back into place and load it (and say so in the notices).
  bool recoverBackup = true;
};

/// A loaded route, or why there is none.
struct LoadResult {
  std::optional<Route> route;
  std::optional<RouteError> error;
  /// Things the user should know that did not stop loading (a backup recovered, leftovers seen).
  QStringList notices;
  bool ok() const { return route.has_value(); }
};

/// How to save a route.
struct SaveOptions {
  /// Where to write; nullptr means FileSystem::local().
  FileSystem* fileSystem = nullptr;
};

/// The outcome of a save.
struct SaveResult {
  std::optional<RouteError> error;
  QStringList notices;    ///< problems that did not fail the save (a leftover not removed)
  int imagesEncoded = 0;  ///< images written as new PNG files
  int imagesLinked = 0;   ///< image files reused (linked or copied) instead of encoded
  /// After a successful save, where each waypoint's image now lies (see adoptSavedImages()).
  std::vector<ImageFileOrigin> origins;
  /// The save was refused before anything was written: the destination is in the way (a file, or
  /// a folder that is neither empty nor a route; see RouteStorage::checkDestination()). Bad input,
  /// not a failure of the disk.
  bool refused = false;
  bool ok() const { return !error.has_value(); }
};

/// Reads and writes route folders (`NAME.retrace/` with route.json, images/ and features/; see
/// docs/route-format.md).
///
/// Saving is atomic: everything is written and flushed into a sibling temporary folder
/// (.NAME.retrace.tmp-XXXXXX), then the previous folder is renamed to .NAME.retrace.backup, the
/// new one renamed into place and the backup removed. A failure at any step leaves the previous
/// copy in place (or, after a crash between the two renames, in the backup, which the next load
/// or save moves back). Loading validates everything and names the file, the field and the
/// problem.
///
/// As a save replaces the whole folder, it only ever replaces an empty folder or a route (a
/// folder whose route.json is a route); anything else is refused and left untouched.
class RouteStorage {
 public:
  /// Loads and validates the route in `folder` (with or without a trailing slash), images
  /// included. The error names route.json or the image file, the field and the problem.
  static LoadResult load(const QString& folder, const LoadOptions& options = {});

  /// Validates `route` and saves it atomically to `folder`, whose parent must exist. An image
  /// whose pixels a known file still holds (ImageFileOrigin) reuses that file instead of being
  /// encoded again: hard-linked from the previous copy of `folder`, copied from anywhere else.
  /// The feature cache of the previous copy is kept for the images that remain.
  static SaveResult save(const Route& route, const QString& folder,
                         const SaveOptions& options = {});

  /// Why a save to `folder` would be refused before it writes anything, or nothing when it may go
  /// ahead: a file of that name is in the way, or the folder exists and is neither empty nor a
  /// route (no route.json, one that is not a route, or a folder that cannot be read). The same
  /// holds for a leftover backup of an interrupted save. The error names the folder.
  static std::optional<RouteError> checkDestination(const QString& folder);

  /// Points each waypoint's image origin at the file a successful save wrote, so that the next
  /// save of the same route links instead of encoding.
  static void adoptSavedImages(Route& route, const SaveResult& saved);

  /// The backup name of `folder` during a save: `.NAME.retrace.backup` beside it.
  static QString backupPath(const QString& folder);
  /// Temporary folders of unfinished saves of `folder` that exist now (`.NAME.retrace.tmp-*`).
  static QStringList temporaryPaths(const QString& folder);
};

}  // namespace retrace::route
