#pragma once

#include <deque>

#include "hardware/serial/ArduinoProtocol.h"
#include "hardware/serial/SerialDialect.h"
#include "hardware/serial/WheelTravelFilter.h"

namespace retrace::hw::serial {

/// A ros_arduino_bridge base's geometry and limits (robot-specific, from the URI).
struct ArduinoBaseSettings {
  double ticks_per_m = 0.0;  ///< encoder ticks per metre of wheel travel (required)
  double base_m = 0.0;       ///< wheel base (required)
  double pid_rate_hz = arduino::kDefaultPidRate_hz;
  double max_wheel_mps = 0.5;
  int reply_timeout_ms = 500;
};

/// ros_arduino_bridge as the driver speaks it: `m` targets from v and w, `e` polled for odometry,
/// `Invalid Command` and missing replies reported, encoder readings faster than twice
/// max_wheel_mps rejected.
class ArduinoDialect final : public SerialDialect {
 public:
  explicit ArduinoDialect(ArduinoBaseSettings base)
      : base_(base), travel_({1.0 / base.ticks_per_m, 0, base.max_wheel_mps}) {}
  QString protocol() const override { return QStringLiteral("arduino"); }
  double wheelBase_m() const override { return base_.base_m; }
  void reset() override;
  QByteArray startSequence() override;
  QByteArray shutdownSequence() override { return {}; }
  QByteArray driveCommand(double v_mps, double w_dps, QString* clamped) override;
  QByteArray stopCommand() override;
  QByteArray pollCommand(double now_s) override;
  void consume(const QByteArray& bytes, double now_s, std::vector<SerialEvent>* events) override;
  void checkTimeouts(double now_s, std::vector<SerialEvent>* events) override;

 private:
  QByteArray sent(QByteArray command);

  ArduinoBaseSettings base_;
  arduino::ReplyParser parser_;
  std::deque<double> pending_s_;  ///< when each unanswered command was sent
  double now_s_ = 0.0;
  WheelTravelFilter travel_;
};

}  // namespace retrace::hw::serial
