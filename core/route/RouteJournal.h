#pragma once

#include <QString>
#include <optional>

#include "core/route/Route.h"
#include "core/route/RouteError.h"
#include "core/route/RouteStorage.h"

namespace retrace::route {

class FileSystem;

/// The autosave of a route being taught. Each waypoint is on disk when append() returns: its image
/// is written and flushed first, then route.json is replaced atomically. After a crash or a
/// pulled cable, the journal folder is a valid route of every waypoint appended before, which
/// recover() loads. finish() saves the route to its destination (reusing the journal's image
/// files, not encoding them again) and removes the journal.
///
/// The journal folder has the layout of a route folder. It should not be the destination itself,
/// so that teaching again over an existing route never damages it before the new one is saved.
class RouteJournal {
 public:
  explicit RouteJournal(QString folder, FileSystem* fileSystem = nullptr);

  /// Starts journaling a route with `header`'s name, camera, features, teaching parameters and
  /// so on (its waypoints are appended at once). The folder must not exist yet.
  std::optional<RouteError> begin(const Route& header);

  /// Appends a waypoint and makes it durable. A waypoint that breaks a route rule (image size,
  /// a decreasing timestamp, anything after a final waypoint) is refused and nothing changes.
  std::optional<RouteError> append(const Waypoint& waypoint);

  /// Changes the kind of an appended waypoint (e.g. the last one becomes a stop).
  std::optional<RouteError> setKind(int index, WaypointKind kind);

  /// Marks the last waypoint final (when it is not), saves the route atomically to
  /// `destination` and removes the journal. On failure the journal stays as it was.
  SaveResult finish(const QString& destination);

  /// Removes the journal folder.
  std::optional<RouteError> discard();

  /// The route as journaled so far.
  const Route& route() const { return route_; }
  const QString& folder() const { return folder_; }

  /// True when `folder` holds a journal with at least one waypoint (something to recover).
  static bool hasRecoverableRoute(const QString& folder);
  /// Loads what a journal holds: every waypoint appended before the journal was interrupted.
  static LoadResult recover(const QString& folder, FileSystem* fileSystem = nullptr);

 private:
  std::optional<RouteError> writeRouteJson(const Route& route);

  QString folder_;
  FileSystem* fs_;
  Route route_;
  bool started_ = false;
};

}  // namespace retrace::route
