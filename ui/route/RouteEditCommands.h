#pragma once

#include <QString>
#include <QUndoCommand>

#include "core/route/Route.h"

namespace retrace::ui {

class RouteDocument;

/// One edit of a route document, undoable. An edit is a pair of pure functions on the route,
/// apply() and revert(), so that the document can try an edit on a copy (and refuse it when the
/// result would break a route rule) before pushing it. revert(apply(r)) == r, byte for byte: each
/// command keeps what it removes or overwrites, images included (cv::Mat shares the pixels, so a
/// deleted waypoint's image lives in the undo stack until the command is dropped).
///
/// The command classes are a few lines each and share this base, so they live in one file pair.
class RouteEditCommand : public QUndoCommand {
 public:
  RouteEditCommand(RouteDocument* document, const QString& text);

  virtual void apply(route::Route& route) const = 0;
  virtual void revert(route::Route& route) const = 0;
  /// The waypoint to select after redo (`undone` false) or undo (true); -1 for none.
  virtual int focus(bool undone) const = 0;

  void redo() override;
  void undo() override;

 private:
  RouteDocument* document_;
};

/// Removes waypoint `index` (kept for undo).
class DeleteWaypointCommand : public RouteEditCommand {
 public:
  DeleteWaypointCommand(RouteDocument* document, const route::Route& route, int index);
  void apply(route::Route& route) const override;
  void revert(route::Route& route) const override;
  int focus(bool undone) const override;

 private:
  int index_;
  route::Waypoint removed_;
  int count_;  ///< waypoints before the delete
};

/// Inserts a waypoint before `index` (== the count: at the end).
class InsertWaypointCommand : public RouteEditCommand {
 public:
  InsertWaypointCommand(RouteDocument* document, int index, route::Waypoint waypoint);
  void apply(route::Route& route) const override;
  void revert(route::Route& route) const override;
  int focus(bool undone) const override;

 private:
  int index_;
  route::Waypoint waypoint_;
};

/// Moves waypoint `from` to index `to` (its index after the move). A route's timestamps never
/// decrease, so the moved waypoint's t_s is clamped between its new neighbours'; undo restores
/// the original.
class MoveWaypointCommand : public RouteEditCommand {
 public:
  MoveWaypointCommand(RouteDocument* document, const route::Route& route, int from, int to);
  void apply(route::Route& route) const override;
  void revert(route::Route& route) const override;
  int focus(bool undone) const override;

 private:
  int from_, to_;
  double original_t_s_, moved_t_s_;
};

/// Replaces one waypoint's kind or notes (the two per-waypoint fields an operator edits).
class EditWaypointCommand : public RouteEditCommand {
 public:
  enum class Field { Kind, Notes };
  EditWaypointCommand(RouteDocument* document, const route::Route& route, int index,
                      route::WaypointKind kind);
  EditWaypointCommand(RouteDocument* document, const route::Route& route, int index,
                      const QString& notes);
  void apply(route::Route& route) const override;
  void revert(route::Route& route) const override;
  int focus(bool) const override { return index_; }

 private:
  int index_;
  Field field_;
  route::WaypointKind oldKind_, newKind_;
  QString oldNotes_, newNotes_;
};

/// Renames the route.
class RenameRouteCommand : public RouteEditCommand {
 public:
  RenameRouteCommand(RouteDocument* document, const route::Route& route, const QString& name);
  void apply(route::Route& route) const override { route.name = newName_; }
  void revert(route::Route& route) const override { route.name = oldName_; }
  int focus(bool) const override { return -1; }

 private:
  QString oldName_, newName_;
};

}  // namespace retrace::ui
