#include "hardware/sim/SimCamera.h"

#include <QCoreApplication>
#include <cmath>

#include "hardware/sim/Renderer.h"

namespace retrace::sim {

SimCamera::SimCamera(World world, const Clock& clock, std::function<Pose2D()> groundTruthPose,
                     QObject* parent)
    : SimCamera(std::move(world), clock, std::move(groundTruthPose), RenderOptions{}, parent) {}

SimCamera::SimCamera(World world, const Clock& clock, std::function<Pose2D()> groundTruthPose,
                     const RenderOptions& options, QObject* parent)
    : hw::Camera(parent),
      renderer_(std::make_unique<Renderer>(std::move(world), options)),
      clock_(clock),
      pose_(std::move(groundTruthPose)) {}

SimCamera::~SimCamera() = default;

QString SimCamera::uri() const { return QStringLiteral("sim:camera"); }

bool SimCamera::open(QString* error) {
  const QStringList problems = renderer_->textureErrors();
  if (!problems.isEmpty()) {
    if (error) *error = problems.join(QStringLiteral("; "));
    return false;
  }
  open_ = true;
  lastT_s_.reset();
  return true;
}

void SimCamera::close() { open_ = false; }

std::optional<hw::Frame> SimCamera::grab() {
  if (!open_) return std::nullopt;
  const double t = clock_.now_s();
  if (lastT_s_ && t <= *lastT_s_) return std::nullopt;  // no new frame yet
  const Pose2D pose = pose_ ? pose_() : Pose2D{};
  CameraMotion motion;
  if (lastT_s_) {
    const double dt = t - *lastT_s_;
    motion.period_s = dt;
    motion.turn_dps = wrapDeg(pose.heading_deg - lastPose_.heading_deg) / dt;
    motion.forward_mps = std::hypot(pose.x_m - lastPose_.x_m, pose.z_m - lastPose_.z_m) / dt;
  }
  lastT_s_ = t;
  lastPose_ = pose;
  hw::Frame frame;
  frame.image = renderer_->render(pose, t, motion);
  frame.t_s = t;
  frame.seq = ++seq_;
  return frame;
}

CameraModel SimCamera::model() const { return renderer_->model(); }

}  // namespace retrace::sim
