#pragma once

#include <QImage>
#include <QObject>
#include <QString>
#include <optional>

#include "core/route/Route.h"
#include "ui/controllers/RigTypes.h"

namespace retrace::ui {

class TeachController;

/// Where the Route mode's "Insert (retake here)" gets a new reference: the last frame and pose
/// of the Teach rig's robot (the robot stands still once the operator leaves the Teach mode, so
/// this is what it sees now). Without a frame yet, or after the rig failed, there is nothing to
/// retake and whyUnavailable() says so.
class RetakeSource : public QObject {
  Q_OBJECT

 public:
  explicit RetakeSource(QObject* parent = nullptr);

  /// Follows `teach`'s frames and robot snapshots.
  void follow(TeachController* teach);
  /// Takes a frame and the pose it was seen from (the controller's signals end here too).
  void setFrame(const QImage& frame);
  void setSnapshot(const RobotSnapshot& snapshot);
  void clear(const QString& reason);

  bool isAvailable() const { return !frame_.isNull() && hasPose_; }
  /// Why there is nothing to retake (translated); empty when there is.
  QString whyUnavailable() const;

  /// A new intermediate waypoint for `route` from the last frame: the image converted to the
  /// route's image type, the odometry (and ground truth) of the last snapshot. Nothing, with
  /// *error, when no frame is there or it does not fit the route's camera.
  std::optional<route::Waypoint> waypointFor(const route::Route& route, QString* error) const;

 signals:
  void availabilityChanged(bool available);

 private:
  void update(bool wasAvailable);

  QImage frame_;
  RobotSnapshot snapshot_;
  bool hasPose_ = false;
  QString reason_;
};

}  // namespace retrace::ui
