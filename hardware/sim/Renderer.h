#pragma once

#include <QStringList>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "core/CameraModel.h"
#include "core/Pose.h"
#include "hardware/sim/World.h"

namespace retrace::sim {

/// How a Renderer draws its frames (the world's camera gives the defaults).
struct RenderOptions {
  int width = 0;      ///< 0: the world camera's resolution; else render at width x height with the
  int height = 0;     ///< same fields of view
  bool noise = true;  ///< Gaussian sensor noise of CameraSpec::noise_sigma
  bool gain = true;   ///< the exposure gain of the lighting schedule
  bool distortion = true;     ///< CameraSpec::radial_k1
  bool motionBlur = true;     ///< CameraSpec::motion_blur, with the CameraMotion of the frame
  std::optional<bool> color;  ///< BGR output; default CameraSpec::color
};

/// The motion of the camera during the exposure of a frame, for motion blur.
struct CameraMotion {
  double turn_dps = 0.0;
  double forward_mps = 0.0;
  double period_s = 0.1;  ///< the frame (control) period; CameraSpec::motion_blur = 1 blurs over it
};

/// Renders what the robot's pinhole camera sees in a World: column ray casting for the vertical
/// surfaces (walls, doors, boxes, people), exact per-pixel inverse projection for the floor, the
/// ceiling and box tops, rip-mapped texture filtering, antialiased edges, then the sensor (gain,
/// motion blur, distortion, noise). Column casting is exact for a level camera; a tilted one
/// (CameraSpec::pitch_deg, roll_deg) is a level view that covers its frustum, warped by the
/// homography of the mount's rotation. Single-threaded and deterministic: the same
/// world, pose and time give bit-identical images. Textures are generated once, on construction.
class Renderer {
 public:
  explicit Renderer(World world, RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// The sensor image (CV_8UC1, or CV_8UC3 BGR) at `pose` and time `t_s`.
  cv::Mat render(const Pose2D& pose, double t_s, const CameraMotion& motion = {});
  /// The ideal image before the sensor model: CV_32FC1 (or CV_32FC3), grey levels 0..255, no
  /// noise, gain 1, no blur or distortion.
  cv::Mat renderIdeal(const Pose2D& pose, double t_s);

  /// The intrinsics of the rendered images (pinhole; k1 as configured), as the simulated camera
  /// reports them: the mount is not reported (level, assumed); CameraSpec::mount() is the truth.
  const CameraModel& model() const;
  const World& world() const;
  /// Problems met while preparing textures (e.g. an image file that could not be read).
  QStringList textureErrors() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d;
};

}  // namespace retrace::sim
