#include "hardware/serial/emulators/KobukiEmulator.h"

#include <cmath>

namespace retrace::hw::serial {

using namespace kobuki;

namespace {
std::uint16_t ticks(double travel_m) {
  return std::uint16_t(std::int64_t(std::floor(travel_m / ticksToMetres(1))) & 0xffff);
}
EmulatorSettings kobukiSettings(const Pose2D& start) {
  EmulatorSettings s;
  s.wheel_base_m = kWheelBase_m;
  s.start = start;
  return s;
}
}  // namespace

KobukiEmulator::KobukiEmulator(const Pose2D& start, QObject* parent)
    : FirmwareEmulator(kobukiSettings(start), parent) {}

void KobukiEmulator::onPlugIn() { parser_.reset(); }

QByteArray KobukiEmulator::headerBytes() const { return QByteArrayLiteral("\xAA\x55"); }

QByteArray KobukiEmulator::oversized(const QByteArray& frame) const {
  if (frame.size() < 4) return frame;
  QByteArray body = frame.mid(2, frame.size() - 3);
  body[0] = char(255);  // Basic Sensor Data frames carry 17 bytes
  QByteArray out = frame.left(2) + body;
  out.append(char(checksum(body)));
  return out;
}

void KobukiEmulator::onReceived(const QByteArray& bytes) {
  for (const QByteArray& payload : parser_.feedPayloads(bytes)) {
    int at = 0;
    while (at + 2 <= payload.size()) {
      const auto id = std::uint8_t(payload[at]);
      const int len = std::uint8_t(payload[at + 1]);
      if (at + 2 + len > payload.size()) break;
      if (id == 0x01 && len == 4) {
        const auto u16 = [&](int i) {
          return std::int16_t(std::uint8_t(payload[i]) | (std::uint8_t(payload[i + 1]) << 8));
        };
        BaseControl c{u16(at + 2), u16(at + 4)};
        double left = 0, right = 0;
        wheelSpeedsFromBaseControl(c, kWheelBase_m, &left, &right);
        setWheelSpeeds(left, right);
      }
      at += 2 + len;
    }
  }
}

void KobukiEmulator::onTick() {
  if (time_s() - lastFrame_s_ < kFeedbackPeriod_ms / 1000.0) return;
  lastFrame_s_ = time_s();
  BasicSensors s;
  s.timestamp_ms = std::uint16_t(std::int64_t(time_s() * 1000.0) & 0xffff);
  s.bumper = fault(EmulatorFault::Bump) ? kBumperCentre : 0;
  s.wheelDrop = fault(EmulatorFault::WheelDrop) ? kDropLeft : 0;
  // About 1 m of travel in one 20 ms frame: a reading no Kobuki can make.
  const std::uint16_t jump = encoderJumpDue() ? 12000 : 0;
  s.leftEncoder = std::uint16_t(ticks(leftTravel_m()) + jump);
  s.rightEncoder = std::uint16_t(ticks(rightTravel_m()) + jump);
  s.battery_dV = 160;
  QByteArray f = frame(encodeBasicSensorPayload(s));
  if (fault(EmulatorFault::BadChecksum)) f[f.size() - 1] = char(f.back() ^ 0x5A);
  send(f);
}

}  // namespace retrace::hw::serial
