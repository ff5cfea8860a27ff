#pragma once

#include <QString>
#include <QStringList>
#include <functional>
#include <memory>

#include "core/Clock.h"
#include "core/Pose.h"

namespace retrace::sim {
struct World;
}

namespace retrace::hw {

class Camera;

/// What some cameras need besides their URI.
struct CameraContext {
  /// Stamps a device's frames (its monotonic clock) and is the simulator's time; required for
  /// `device:` and `sim:`.
  const Clock* clock = nullptr;
  /// For `sim:`: the world rendered and the robot's true pose.
  const sim::World* world = nullptr;
  std::function<Pose2D()> groundTruthPose;
};

/// Builds the camera a URI names (not opened yet):
///   device:0, device:/dev/video0   V4L2; options ?width=W&height=H&fps=F
///   file:clip.avi                  a video file
///   images:DIR                     an image folder (times.txt optional); option ?fps=F
///   sim:                           the simulator's camera
/// Every scheme but sim: takes ?calibration=camera.yml (an OpenCV calibration file). Nothing
/// with *error (naming the URI and the problem) on a bad URI.
std::unique_ptr<Camera> makeCamera(const QString& uri, const CameraContext& context,
                                   QString* error);

/// "device", "file", "images", "sim".
QStringList knownCameraSchemes();

/// The camera URI with its calibration file set to `calibrationPath` (replacing any previous
/// one, keeping the other options): how a calibration is attached to a camera, e.g.
/// `device:0?width=640` → `device:0?width=640&calibration=/home/me/camera.yml`.
QString cameraUriWithCalibration(const QString& uri, const QString& calibrationPath);

}  // namespace retrace::hw
