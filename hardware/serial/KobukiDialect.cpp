#include "hardware/serial/KobukiDialect.h"

#include <QCoreApplication>
#include <algorithm>
#include <numbers>

namespace retrace::hw::serial {

using namespace kobuki;

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(KobukiRobot)
};
constexpr double kBatteryEmpty_V = 13.2;
constexpr double kBatteryFull_V = 16.7;
}  // namespace

void KobukiDialect::reset() {
  parser_.reset();
  travel_.reset();
}

QByteArray KobukiDialect::driveCommand(double v_mps, double w_dps, QString* clamped) {
  double left = 0.0, right = 0.0;
  wheelSpeedsFromTwist(v_mps, w_dps, kWheelBase_m, &left, &right);
  if (!clampWheelSpeeds(kMaxWheelSpeed_mmps / 1000.0, &left, &right))
    return encodeBaseControl(baseControlFromTwist(v_mps, w_dps, kWheelBase_m));
  if (clamped) {
    *clamped = Tr::tr(
                   "kobuki: v=%1 m/s, w=%2 deg/s needs a wheel faster than %3 mm/s; both "
                   "wheels scaled down")
                   .arg(v_mps)
                   .arg(w_dps)
                   .arg(kMaxWheelSpeed_mmps);
  }
  const double v = (left + right) / 2.0;
  const double w = (left - right) / kWheelBase_m * 180.0 / std::numbers::pi;
  return encodeBaseControl(baseControlFromTwist(v, w, kWheelBase_m));
}

QByteArray KobukiDialect::stopCommand() { return encodeBaseControl({0, 0}); }

void KobukiDialect::consume(const QByteArray& bytes, double now_s,
                            std::vector<SerialEvent>* events) {
  const std::vector<BasicSensors> frames = parser_.feed(bytes);
  reportBadData(parser_.badChecksums(), parser_.skippedBytes(), &reportedBad_, events);
  for (const BasicSensors& s : frames) {
    events->push_back({SerialEvent::Kind::ValidData});
    travel_.add(s.leftEncoder, s.rightEncoder, now_s, events);
    SerialEvent battery;
    battery.kind = SerialEvent::Kind::Battery;
    battery.battery_pct = std::clamp(
        (s.battery_dV / 10.0 - kBatteryEmpty_V) / (kBatteryFull_V - kBatteryEmpty_V) * 100.0, 0.0,
        100.0);
    events->push_back(battery);
    if (s.wheelDrop & (kDropLeft | kDropRight)) {
      SerialEvent f;
      f.kind = SerialEvent::Kind::Fault;
      f.fault = RobotFault::WheelDrop;
      f.message = (s.wheelDrop & kDropLeft) ? Tr::tr("kobuki: left wheel dropped")
                                            : Tr::tr("kobuki: right wheel dropped");
      events->push_back(f);
    }
    if (s.bumper & (kBumperLeft | kBumperCentre | kBumperRight)) {
      SerialEvent f;
      f.kind = SerialEvent::Kind::Fault;
      f.fault = RobotFault::Collision;
      f.message = (s.bumper & kBumperCentre) ? Tr::tr("kobuki: centre bumper pressed")
                  : (s.bumper & kBumperLeft) ? Tr::tr("kobuki: left bumper pressed")
                                             : Tr::tr("kobuki: right bumper pressed");
      events->push_back(f);
    }
  }
}

}  // namespace retrace::hw::serial
