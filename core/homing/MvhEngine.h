#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/Pose.h"
#include "core/homing/MvhStateMachine.h"
#include "core/homing/Telemetry.h"
#include "core/homing/YawTracker.h"
#include "core/vision/MotionEstimator.h"

namespace retrace::route {
struct Route;
}

namespace retrace::homing {

struct MvhEngineSettings {
  MvhParameters mvh;
  vision::MotionEstimatorSettings vision;
  /// The replay starts where the teaching did (route::teachingStart): the taught poses are placed
  /// in the odometry from the start, not only from the first waypoint reached by sight, and the
  /// first leg's taught length gates the first arrival. The replay sets it when it puts the
  /// robot there.
  bool startsAtTeachingStart = false;
};

/// The result of one homing step.
struct HomingStep {
  HomingDecision decision;
  TelemetryRecord record;
  vision::MotionResult motion;  ///< the estimate against the target that was current
};

/// The replay's per-frame work, the same for the GUI's worker and the headless replay: extract
/// the current frame's features, match them against the target waypoint's cached reference,
/// estimate the geometry, and let the MVH state machine decide. Owns no robot and no clock.
class MvhEngine {
 public:
  /// References are extracted from the route's images once, here.
  MvhEngine(const route::Route& route, MvhEngineSettings settings = {});
  /// With references computed elsewhere (e.g. a route's feature cache), one per waypoint.
  MvhEngine(const route::Route& route, std::vector<vision::ReferenceFeatures> references,
            MvhEngineSettings settings = {});

  /// `odometry`: the robot's odometry pose when the frame was taken (none: φ and yaw from the
  /// frame alone, whatever MvhParameters::track_yaw says).
  HomingStep step(const cv::Mat& frame, double t_s,
                  const std::optional<Pose2D>& odometry = std::nullopt);
  /// The operator stopped the replay.
  void stop() { machine_.stop(); }

  HomingState state() const { return machine_.state(); }
  int target() const { return machine_.target(); }
  int waypointCount() const { return int(references_.size()); }
  const vision::ReferenceFeatures& reference(int index) const { return references_[index]; }
  const MvhEngineSettings& settings() const { return settings_; }

  /// What the state machine learns from the taught poses: the search direction of waypoint i
  /// (the sign of the turn taught before it), the taught distance from waypoint i-1 to i (and to
  /// waypoint 0 from the teaching start, when the replay starts there), the poses themselves, and
  /// which references have fewer than `poorFeatures` features (`references`, one per waypoint;
  /// none: unknown).
  static MvhRouteHints routeHints(const route::Route& route,
                                  const std::vector<vision::ReferenceFeatures>& references = {},
                                  int poorFeatures = 0, bool fromTeachingStart = false);

 private:
  MvhEngineSettings settings_;
  vision::MotionEstimator estimator_;
  std::vector<vision::ReferenceFeatures> references_;
  MvhStateMachine machine_;
  YawTracker yaw_;
  int yawTarget_ = -1;  ///< the waypoint yaw_ tracks
};

}  // namespace retrace::homing
