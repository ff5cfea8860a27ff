#pragma once

#include <QString>
#include <memory>
#include <optional>

#include "core/CameraModel.h"
#include "core/Pose.h"
#include "core/Twist.h"
#include "core/run/CameraPort.h"
#include "core/run/StepTiming.h"
#include "core/teach/ReferenceSelector.h"

namespace retrace::teach {
class TeachMountEstimator;
class TeachSession;
}  // namespace retrace::teach
namespace retrace::baselines {
class QvnTeacher;
}

namespace retrace::run {

class Rig;

/// What records a route while it is taught: MVH's teach::TeachSession (waypoints chosen by the
/// reference selector, stops, the final waypoint) or QVN's baselines::QvnTeacher (milestones).
class TeachRecorder {
 public:
  virtual ~TeachRecorder() = default;
  virtual void onFrame(const cv::Mat& image, double t_s, teach::TeachMotion motion,
                       const Pose2D& odometry, const std::optional<Pose2D>& truth) = 0;
  /// A stop waypoint where the robot stands (a recorder without stops ignores it).
  virtual void markStop(const cv::Mat& image, double t_s, const Pose2D& odometry,
                        const std::optional<Pose2D>& truth);
  virtual void finish(const cv::Mat& image, double t_s, const Pose2D& odometry,
                      const std::optional<Pose2D>& truth) = 0;
  /// The camera mount the route stores (TeachRun: after finish()).
  virtual void setCameraMount(const CameraMount& mount) = 0;

 protected:
  TeachRecorder() = default;
};

/// A TeachSession as a TeachRecorder.
class SessionRecorder final : public TeachRecorder {
 public:
  explicit SessionRecorder(teach::TeachSession& session) : session_(session) {}
  void onFrame(const cv::Mat& image, double t_s, teach::TeachMotion motion, const Pose2D& odometry,
               const std::optional<Pose2D>& truth) override;
  void markStop(const cv::Mat& image, double t_s, const Pose2D& odometry,
                const std::optional<Pose2D>& truth) override;
  void finish(const cv::Mat& image, double t_s, const Pose2D& odometry,
              const std::optional<Pose2D>& truth) override;
  void setCameraMount(const CameraMount& mount) override;

 private:
  teach::TeachSession& session_;
};

/// A QvnTeacher as a TeachRecorder (QVN has no stop waypoints).
class QvnRecorder final : public TeachRecorder {
 public:
  explicit QvnRecorder(baselines::QvnTeacher& teacher) : teacher_(teacher) {}
  void onFrame(const cv::Mat& image, double t_s, teach::TeachMotion motion, const Pose2D& odometry,
               const std::optional<Pose2D>& truth) override;
  void finish(const cv::Mat& image, double t_s, const Pose2D& odometry,
              const std::optional<Pose2D>& truth) override;
  void setCameraMount(const CameraMount& mount) override;

 private:
  baselines::QvnTeacher& teacher_;
};

/// What the operator (a person at the joystick, or a scripted one) asks for in one period.
struct TeachInput {
  Twist twist;
  teach::TeachMotion motion = teach::TeachMotion::Halted;
  bool markStop = false;  ///< stop here: once at rest, the view becomes a stop waypoint
  bool finish = false;    ///< stop here: once at rest, the view becomes the final waypoint
};

/// What one teaching step did.
struct TeachStep {
  std::optional<Frame> frame;  ///< nothing when the camera had no frame
  bool stopCaptured = false;   ///< a stop waypoint was captured
  bool finished = false;       ///< the final waypoint was captured: the route is complete
  QString fault;               ///< the robot reports a fault (it was commanded to stop)
};

/// One teaching run on a Rig, stepped by whoever owns the thread: `retrace teach` (MVH's scripted
/// operator, QVN's arc operator) and the window's Teach mode alike. A step grabs a frame and
/// feeds it to the recorder with the odometry (and ground truth in the simulator); a stop or the
/// finish is captured once the robot is at rest, and the robot is commanded zero until then; the
/// operator's command goes out at once (it waits for no image processing) and the rig's time
/// runs to the end of the period. Every frame also feeds a teach::TeachMountEstimator: the
/// finished route stores the camera mount it found (or the calibration's, see routeMount()).
class TeachRun {
 public:
  TeachRun(Rig& rig, TeachRecorder& recorder, StepTiming timing);
  ~TeachRun();
  TeachStep step(const TeachInput& input);
  /// A stop or the finish waits for the robot to come to rest.
  bool pending() const { return pending_ != Pending::None; }
  bool finished() const { return finished_; }
  const teach::TeachMountEstimator& mountEstimator() const { return *mount_; }

 private:
  enum class Pending { None, Stop, Final };
  Rig& rig_;
  TeachRecorder& recorder_;
  StepTiming timing_;
  std::unique_ptr<teach::TeachMountEstimator> mount_;
  Pending pending_ = Pending::None;
  bool finished_ = false;
};

}  // namespace retrace::run
