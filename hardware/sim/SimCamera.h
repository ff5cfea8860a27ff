#pragma once

#include <functional>
#include <memory>
#include <optional>

#include "core/Clock.h"
#include "core/Pose.h"
#include "hardware/Camera.h"
#include "hardware/sim/World.h"

namespace retrace::sim {

class Renderer;
struct RenderOptions;

/// The simulated camera: renders the world at the clock's time from the robot's ground-truth
/// pose. A new frame is available whenever the clock has moved since the last one. The motion
/// between two frames drives the motion blur (CameraSpec::motion_blur). Failure injection
/// (dropped or frozen frames) is FaultyCamera's job.
class SimCamera final : public hw::Camera {
  Q_OBJECT

 public:
  SimCamera(World world, const Clock& clock, std::function<Pose2D()> groundTruthPose,
            QObject* parent = nullptr);
  SimCamera(World world, const Clock& clock, std::function<Pose2D()> groundTruthPose,
            const RenderOptions& options, QObject* parent = nullptr);
  ~SimCamera() override;

  QString uri() const override;
  bool open(QString* error) override;
  void close() override;
  std::optional<hw::Frame> grab() override;
  CameraModel model() const override;

  const Renderer& renderer() const { return *renderer_; }

 private:
  std::unique_ptr<Renderer> renderer_;
  const Clock& clock_;
  std::function<Pose2D()> pose_;
  bool open_ = false;
  std::uint64_t seq_ = 0;
  std::optional<double> lastT_s_;
  Pose2D lastPose_;
};

}  // namespace retrace::sim
