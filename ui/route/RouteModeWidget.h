#pragma once

#include <QWidget>
#include <vector>

#include "core/route/Route.h"
#include "ui/route/RouteChecks.h"

class QAction;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;

namespace retrace::ui {

class ImageView;
class RetakeSource;
class RouteCheckRunner;
class RouteDocument;
class WaypointList;

/// The Route mode: the waypoints of the route document as a list (thumbnail, index, kind, taught
/// pose, notes); the selected one's image large with its features; the edits (insert a retake,
/// delete, move up and down or by dragging, change the kind, the notes, rename the route) as
/// buttons, a context menu and the Delete key, each one command on the document's undo stack;
/// and the route checks (checkRoute()) in a warnings panel, run again after every change.
class RouteModeWidget : public QWidget {
  Q_OBJECT

 public:
  explicit RouteModeWidget(QWidget* parent = nullptr);
  /// Disconnects the children's signals first: a line edit losing focus while QWidget destroys
  /// it emits editingFinished, whose slot would run on a half-destroyed RouteModeWidget.
  ~RouteModeWidget() override;

  /// The document shown and edited (not owned).
  void setDocument(RouteDocument* document);
  RouteDocument* document() const { return document_; }
  /// Where "Insert (retake here)" takes its image and pose (not owned); without one, the action
  /// stays disabled.
  void setRetakeSource(RetakeSource* source);

  int selectedWaypoint() const;
  void selectWaypoint(int index);
  /// The warnings of the last check.
  const std::vector<RouteWarning>& warnings() const;
  /// Runs the route checks now, on this thread. They also run in the background after each
  /// change while the mode is shown; waitForChecks() waits for those.
  void runChecks();
  void waitForChecks();

  void insertRetake();
  void deleteSelected();
  void moveSelected(int by);
  void setSelectedKind(route::WaypointKind kind);

 signals:
  /// Something the operator should read (an edit refused, a retake not possible).
  void message(const QString& text);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  QAction* addEditAction(const QString& text, const QString& objectName);
  void rebuild(int focus);
  void showWaypoint(int index);
  void updateActions();
  void scheduleChecks();
  void showWarnings();
  void commitNotes();
  void commitName();
  void report(bool ok, const QString& error);

  RouteDocument* document_ = nullptr;
  RetakeSource* retake_ = nullptr;
  RouteCheckRunner* checks_;
  bool checksStale_ = true;
  int shownWaypoint_ = -1;
  bool featuresPending_ = false;  ///< the shown image waits for the running check's features

  QLineEdit* name_;
  QLabel* header_;
  QLabel* problem_;
  WaypointList* list_;
  ImageView* image_;
  QLabel* details_;
  QComboBox* kind_;
  QLineEdit* notes_;
  QListWidget* warningList_;
  QAction *insert_, *delete_, *up_, *down_;
  QAction* kindActions_[3];
};

}  // namespace retrace::ui
