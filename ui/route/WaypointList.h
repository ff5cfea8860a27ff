#pragma once

#include <QListWidget>

#include "core/route/Route.h"

namespace retrace::ui {

/// A waypoint kind in the operator's words (translated): Intermediate, Stop, Final.
QString waypointKindLabel(route::WaypointKind kind);

/// The Route mode's list of waypoints: a thumbnail and, in words, the index, kind, taught pose
/// and notes of each. Dragging an item asks for a move (moveRequested) instead of moving it: the
/// route document decides, and the list is rebuilt from the document either way.
class WaypointList : public QListWidget {
  Q_OBJECT

 public:
  explicit WaypointList(QWidget* parent = nullptr);

  /// Rebuilds every item from `route` and selects `current` (clamped; none for an empty route).
  void showRoute(const route::Route& route, int current);

 signals:
  /// The operator dragged waypoint `from` so that it becomes waypoint `to`.
  void moveRequested(int from, int to);

 private:
  bool rebuilding_ = false;
};

}  // namespace retrace::ui
