#pragma once

#include "hardware/serial/KobukiProtocol.h"
#include "hardware/serial/SerialDialect.h"

namespace retrace::hw::serial {

/// The Kobuki as the driver speaks it: Base Control commands (wheels clamped to 700 mm/s),
/// Basic Sensor Data for odometry, bumpers and wheel drops as faults.
class KobukiDialect final : public SerialDialect {
 public:
  QString protocol() const override { return QStringLiteral("kobuki"); }
  double wheelBase_m() const override { return kobuki::kWheelBase_m; }
  void reset() override;
  QByteArray startSequence() override { return stopCommand(); }
  QByteArray shutdownSequence() override { return {}; }
  QByteArray driveCommand(double v_mps, double w_dps, QString* clamped) override;
  QByteArray stopCommand() override;
  void consume(const QByteArray& bytes, double now_s, std::vector<SerialEvent>* events) override;

 private:
  kobuki::FrameParser parser_;
  bool havePrevious_ = false;
  std::uint16_t previousLeft_ = 0;
  std::uint16_t previousRight_ = 0;
  int reportedBad_ = 0;
};

}  // namespace retrace::hw::serial
