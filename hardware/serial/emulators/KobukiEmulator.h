#pragma once

#include "hardware/serial/KobukiProtocol.h"
#include "hardware/serial/emulators/FirmwareEmulator.h"

namespace retrace::hw::serial {

/// Kobuki firmware: Base Control commands set the wheels; Basic Sensor Data every 20 ms.
class KobukiEmulator final : public FirmwareEmulator {
  Q_OBJECT

 public:
  explicit KobukiEmulator(const Pose2D& start = {}, QObject* parent = nullptr);

 protected:
  void onReceived(const QByteArray& bytes) override;
  void onTick() override;
  void onPlugIn() override;
  QByteArray headerBytes() const override;
  QByteArray oversized(const QByteArray& frame) const override;

 private:
  kobuki::FrameParser parser_;
  double lastFrame_s_ = 0.0;
};

}  // namespace retrace::hw::serial
