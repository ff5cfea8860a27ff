#pragma once

#include <QJsonObject>
#include <QString>
#include <opencv2/core/mat.hpp>

#include "core/Pose.h"
#include "core/homing/MvhStateMachine.h"
#include "core/homing/Telemetry.h"

namespace retrace::route {
struct Route;
}

namespace retrace::homing {

/// What a replay method decided for one frame, and the telemetry record of that step.
struct ReplayMethodStep {
  HomingDecision decision;
  TelemetryRecord record;
};

/// One replay method's per-frame work (MVH, its ablation, or a baseline): the same seam for the
/// headless simulator run, the experiments and the GUI's worker. A method owns no robot and no
/// clock: it turns a frame taken at t_s, and the robot's odometry then, into a drive command and
/// a telemetry record.
class ReplayMethod {
 public:
  virtual ~ReplayMethod() = default;

  /// The factory name, e.g. "mvh", "qvn".
  virtual QString name() const = 0;
  virtual ReplayMethodStep step(const cv::Mat& frame, double t_s, const Pose2D& odometry) = 0;
  virtual HomingState state() const = 0;
  /// The target waypoint (milestone for QVN).
  virtual int target() const = 0;
  /// The operator stopped the replay: the method stays stopped and commands zero.
  virtual void stop() = 0;
  virtual int waypointCount() const = 0;
  /// The parameters in use, for reports.
  virtual QJsonObject parameters() const = 0;

 protected:
  ReplayMethod() = default;
};

}  // namespace retrace::homing
