#pragma once

#include "hardware/serial/Create2Protocol.h"
#include "hardware/serial/SerialDialect.h"
#include "hardware/serial/WheelTravelFilter.h"

namespace retrace::hw::serial {

/// The Create 2 as the driver speaks it: Start, Safe, stream of packets 7, 35, 43 and 44;
/// Drive Direct (right wheel first) clamped to 500 mm/s per wheel; bumpers and wheel drops are
/// faults; a drop out of Safe mode is ModeLost; a lost link gets Safe and a stop; Stop OI on
/// close. Encoder readings faster than twice the wheels' 500 mm/s are rejected.
class Create2Dialect final : public SerialDialect {
 public:
  QString protocol() const override { return QStringLiteral("create2"); }
  double wheelBase_m() const override { return create2::kWheelBase_m; }
  void reset() override;
  QByteArray startSequence() override;
  QByteArray resumeSequence() override;
  QByteArray shutdownSequence() override;
  QByteArray driveCommand(double v_mps, double w_dps, QString* clamped) override;
  QByteArray stopCommand() override;
  QByteArray linkLostSequence() override;
  void consume(const QByteArray& bytes, double now_s, std::vector<SerialEvent>* events) override;

 private:
  create2::StreamParser parser_;
  WheelTravelFilter travel_{{create2::countsToMetres(1), 16, create2::kMaxWheelSpeed_mmps / 1000.0,
                             create2::kStreamPeriod_ms / 1000.0}};
  bool seenSafe_ = false;
  int framesWithoutSafe_ = 0;
  int reportedBad_ = 0;
};

}  // namespace retrace::hw::serial
