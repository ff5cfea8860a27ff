#pragma once

#include <QWidget>

#include "core/route/Route.h"

class QLabel;
class QListWidget;

namespace retrace::ui {

class ImageView;

/// The Route mode: the waypoints as a list (thumbnail, index, kind, taught pose, notes); the
/// selected one's image large with its features. Read-only for now: route editing (a document
/// with a QUndoStack) plugs in here, behind setRoute() and the main window's Edit menu.
class RouteModeWidget : public QWidget {
  Q_OBJECT

 public:
  explicit RouteModeWidget(QWidget* parent = nullptr);

  void setRoute(const QString& path, const route::Route& route);
  const route::Route& route() const { return route_; }
  int selectedWaypoint() const;
  void selectWaypoint(int index);

 private:
  void showWaypoint(int index);

  route::Route route_;
  QLabel* header_;
  QListWidget* list_;
  ImageView* image_;
  QLabel* details_;
};

}  // namespace retrace::ui
