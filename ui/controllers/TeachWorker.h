#pragma once

#include <QImage>
#include <QString>
#include <memory>
#include <opencv2/core/mat.hpp>

#include "ui/controllers/RigWorker.h"

namespace retrace::teach {
class TeachSession;
}
namespace retrace::route {
class RouteJournal;
}
namespace retrace::run {
class SessionRecorder;
class TeachRun;
}  // namespace retrace::run

namespace retrace::ui {

/// Teaching on the worker thread: drives the robot with the operator's last command, shows every
/// frame, and while teaching feeds the frames to a TeachSession and journals each new waypoint
/// (RouteJournal), so a crash loses at most the last waypoint's worth of driving.
class TeachWorker : public RigWorker {
  Q_OBJECT

 public:
  explicit TeachWorker(RigSettings settings, QObject* parent = nullptr);
  ~TeachWorker() override;

 public slots:
  /// The operator's command (joystick, keyboard); zero is "let go".
  void setDrive(double v_mps, double w_dps);
  /// Starts a route; `journalFolder` (which must not exist) receives the autosave.
  void startTeaching(const QString& routeName, const QString& journalFolder);
  /// The robot stops; once at rest its view becomes a stop waypoint.
  void markWaypoint();
  /// The robot stops; once at rest its view becomes the final waypoint and the route is saved to
  /// `destination` (atomically).
  void finish(const QString& destination);
  /// Drops the route being taught and its journal.
  void discard();

 signals:
  /// Every frame of the live view, with the inliers against the current reference (-1: none).
  void frame(const QImage& image, int matches);
  void referenceChanged(const QImage& image);
  /// A waypoint was captured (its index, image and kind name).
  void waypointCaptured(int index, const QImage& image, const QString& kind);
  /// A waypoint just captured has a view the replay will struggle with: what and what to do.
  void viewWarning(int index, const QString& text);
  void teachingChanged(bool teaching);
  /// The route was saved; `waypoints` is how many it has.
  void saved(const QString& destination, int waypoints);
  void saveFailed(const QString& message);

 protected:
  void controlStep() override;
  void tearDown() override;

 private:
  enum class Request { None, Stop, Final };
  void syncJournal();
  void completeFinish(double t_s);
  void endSession();

  double v_mps_ = 0.0;
  double w_dps_ = 0.0;
  std::unique_ptr<teach::TeachSession> session_;
  std::unique_ptr<run::SessionRecorder> recorder_;
  std::unique_ptr<run::TeachRun> run_;  ///< the teaching loop, the one `retrace teach` steps
  std::unique_ptr<route::RouteJournal> journal_;
  int journaled_ = 0;
  Request request_ = Request::None;  ///< the operator's, for the next step
  QString destination_;
  QString lastReferenceKey_;
};

}  // namespace retrace::ui
