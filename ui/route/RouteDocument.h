#pragma once

#include <QObject>
#include <QString>
#include <memory>

#include "core/route/Route.h"

class QUndoStack;

namespace retrace::ui {

class RouteEditCommand;

/// The route being edited in the Route mode: the route, its folder, and a QUndoStack with one
/// command per edit (RouteEditCommands.h). Clean means "as on disk": the stack's clean state,
/// set by load() and by a successful save. Every edit is checked first: one whose result would
/// break a rule a saved route must keep (validateRoute(): a name, at least one waypoint, "final"
/// only last, timestamps that never decrease, images of the camera's size) is refused with
/// that rule in words, and nothing changes.
///
/// Images live in memory (cv::Mat) in the route and in the commands; saving goes through
/// RouteStorage (atomic, linking unchanged image files, keeping the feature cache of the images
/// that remain: the cache is named by pixel content, so edits never make it wrong).
class RouteDocument : public QObject {
  Q_OBJECT

 public:
  explicit RouteDocument(QObject* parent = nullptr);
  ~RouteDocument() override;

  /// Opens the route folder at `path`; false with *error (and the document unchanged) when it
  /// does not load.
  bool load(const QString& path, QString* error = nullptr);
  /// Takes `route` as the document saved at `path` (clean, empty history).
  void reset(const QString& path, route::Route route);

  bool isOpen() const { return !path_.isEmpty(); }
  const route::Route& route() const { return route_; }
  const QString& path() const { return path_; }
  /// The route's name, else its folder's name.
  QString displayName() const;
  QUndoStack* undoStack() const { return undo_; }
  bool isModified() const;
  /// A route.json field ("waypoints[2].kind") as the operator reads it ("waypoint 3, kind"):
  /// waypoints are numbered from 1, as in the list.
  static QString operatorField(const QString& field);
  /// Grows by one with every change of the route (edit, undo, redo, load).
  int revision() const { return revision_; }

  // Edits. Each pushes one command; false with *error when the edit is refused.
  bool deleteWaypoint(int index, QString* error = nullptr);
  /// Inserts `waypoint` before `index` (the count: at the end). Its t_s is clamped between its
  /// neighbours' so that the timestamps keep never decreasing.
  bool insertWaypoint(int index, route::Waypoint waypoint, QString* error = nullptr);
  bool moveWaypoint(int from, int to, QString* error = nullptr);
  bool setWaypointKind(int index, route::WaypointKind kind, QString* error = nullptr);
  bool setWaypointNotes(int index, const QString& notes, QString* error = nullptr);
  bool rename(const QString& name, QString* error = nullptr);

  /// Saves atomically to path(); the stack becomes clean.
  bool save(QString* error = nullptr);
  /// Saves atomically to `path` (a NAME.retrace folder), which becomes the document's path.
  bool saveAs(const QString& path, QString* error = nullptr);

 signals:
  /// The route changed; `focus` is the waypoint the change concerns (-1: none, or a new route).
  void changed(int focus);
  /// A different route (load, reset, save as): views rebuild from scratch.
  void opened(const QString& path);
  void modifiedChanged(bool modified);
  void saved(const QString& path);

 private:
  friend class RouteEditCommand;
  /// Called by the commands' redo() and undo().
  void applyEdit(const RouteEditCommand& command, bool undo);
  /// Tries `command` on a copy of the route; pushes it when the result is a valid route.
  bool push(std::unique_ptr<RouteEditCommand> command, QString* error);
  bool validIndex(int index, QString* error) const;

  QString path_;
  route::Route route_;
  QUndoStack* undo_;
  int revision_ = 0;
};

}  // namespace retrace::ui
