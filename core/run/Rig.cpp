#include "core/run/Rig.h"

#include <algorithm>
#include <cmath>

namespace retrace::run {

Twist Rig::measuredTwist() const {
  const OdometrySample odometry = robot().odometry();
  return {odometry.v_mps, odometry.w_dps};
}

bool Rig::placeRobot(const Pose2D&, QString*) {
  clearCommanded();
  return true;
}

void Rig::startCounting() {
  delivery_.lastGrab_s = delivery_.lastFrame_s = time_s();
  delivery_.frames = 0;
  lastSeq_.reset();
}

std::optional<Frame> Rig::grab() {
  delivery_.lastGrab_s = time_s();
  std::optional<Frame> frame = grabFrame();
  // A frozen camera hands out its last frame again: that is no new frame.
  if (frame && lastSeq_ && *lastSeq_ == frame->seq && lastFrameStamp_s_ == frame->t_s) {
    return frame;
  }
  if (frame) {
    lastSeq_ = frame->seq;
    lastFrameStamp_s_ = frame->t_s;
    delivery_.lastFrame_s = delivery_.lastGrab_s;
    ++delivery_.frames;
  }
  return frame;
}

void Rig::command(double v_mps, double w_dps) {
  commanded_ = {v_mps, w_dps};
  robot().command(v_mps, w_dps);
}

bool Rig::atRest() const {
  const Twist t = measuredTwist();
  return std::abs(t.v_mps) < 1e-4 && std::abs(t.w_dps) < 1e-3;
}

void finishStep(Rig& rig, const StepTiming& timing, double t0_s,
                const std::optional<Twist>& command) {
  const double period = timing.control_period_s;
  const double latency = std::min(timing.processing_latency_s, period);
  if (command) {
    rig.advanceTo(t0_s + latency);
    rig.command(*command);
  }
  rig.advanceTo(t0_s + period);
}

}  // namespace retrace::run
