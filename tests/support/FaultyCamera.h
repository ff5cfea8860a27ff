#pragma once

#include <cstdint>
#include <memory>

#include "hardware/Camera.h"
#include "hardware/sim/Kinematics.h"

namespace retrace::sim {

/// Failure injection for any camera: wraps it and, switchable at run time, drops frames (every
/// Nth one and/or with a seeded probability), freezes (keeps returning the last frame it
/// delivered, with its timestamp and sequence number) or blacks out (delivers black images with
/// fresh timestamps). Frozen wins over dropping, dropping over black-out. The wrapped camera is
/// grabbed on every call, so it keeps running underneath.
class FaultyCamera final : public hw::Camera {
  Q_OBJECT

 public:
  explicit FaultyCamera(std::unique_ptr<hw::Camera> inner, std::uint64_t seed = 1,
                        QObject* parent = nullptr);
  ~FaultyCamera() override;

  QString uri() const override;
  bool open(QString* error) override;
  void close() override;
  std::optional<hw::Frame> grab() override;
  CameraModel model() const override;

  /// Drops the Nth, 2Nth, ... frame of the wrapped camera from now on; 0 turns it off.
  void setDropEveryNth(int n);
  /// Drops each frame with probability p (0 = off), from the seeded generator.
  void setDropProbability(double p);
  /// Freezes on the last delivered frame (or the next one when none was delivered yet).
  void setFrozen(bool frozen);
  void setBlackout(bool blackout);
  bool frozen() const { return frozen_; }
  bool blackout() const { return blackout_; }

  /// Frames of the wrapped camera that were dropped.
  int droppedCount() const { return dropped_; }
  hw::Camera& inner() { return *inner_; }

 private:
  std::unique_ptr<hw::Camera> inner_;
  SeededGaussian random_;
  int dropEveryNth_ = 0;
  long long countSinceNth_ = 0;
  double dropProbability_ = 0.0;
  bool frozen_ = false;
  bool blackout_ = false;
  int dropped_ = 0;
  std::optional<hw::Frame> last_;  ///< the last delivered frame (the frozen one when frozen)
};

}  // namespace retrace::sim
