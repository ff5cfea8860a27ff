#pragma once

#include "hardware/serial/KobukiProtocol.h"
#include "hardware/serial/SerialDialect.h"
#include "hardware/serial/WheelTravelFilter.h"

namespace retrace::hw::serial {

/// The Kobuki as the driver speaks it: Base Control commands (wheels clamped to 700 mm/s),
/// Basic Sensor Data for odometry (readings faster than twice 700 mm/s rejected), bumpers and
/// wheel drops as faults.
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
  WheelTravelFilter travel_{{kobuki::ticksToMetres(1), 16, kobuki::kMaxWheelSpeed_mmps / 1000.0,
                             kobuki::kFeedbackPeriod_ms / 1000.0}};
  int reportedBad_ = 0;
};

}  // namespace retrace::hw::serial
