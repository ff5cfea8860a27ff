#pragma once

#include "hardware/serial/ArduinoProtocol.h"
#include "hardware/serial/emulators/FirmwareEmulator.h"

namespace retrace::hw::serial {

struct ArduinoEmulatorSettings {
  double ticks_per_m = 1000.0;
  double base_m = 0.3;
  double pid_rate_hz = arduino::kDefaultPidRate_hz;
};

/// ros_arduino_bridge firmware: `m`, `e`, `r`, `b`, `u`; `Invalid Command` for anything else;
/// stops the motors 2000 ms after the last `m`. A bump has no sensor in this protocol, so it
/// stops the wheels (a stall) and the driver sees the odometry stop.
class ArduinoEmulator final : public FirmwareEmulator {
  Q_OBJECT

 public:
  explicit ArduinoEmulator(const Pose2D& start = {}, ArduinoEmulatorSettings base = {},
                           QObject* parent = nullptr);

 protected:
  void onReceived(const QByteArray& bytes) override;
  void onTick() override;
  void onPlugIn() override;
  QByteArray headerBytes() const override;
  QByteArray oversized(const QByteArray& frame) const override;

 private:
  void reply(const QByteArray& line);

  ArduinoEmulatorSettings base_;
  arduino::CommandParser parser_;
  double lastMotor_s_ = -1.0;
  double leftOffset_m_ = 0.0;
  double rightOffset_m_ = 0.0;
};

}  // namespace retrace::hw::serial
