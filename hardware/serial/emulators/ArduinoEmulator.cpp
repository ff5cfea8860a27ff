#include "hardware/serial/emulators/ArduinoEmulator.h"

#include <cmath>

namespace retrace::hw::serial {

using namespace arduino;

namespace {
EmulatorSettings arduinoSettings(const Pose2D& start, const ArduinoEmulatorSettings& b) {
  EmulatorSettings s;
  s.wheel_base_m = b.base_m;
  s.start = start;
  return s;
}
}  // namespace

ArduinoEmulator::ArduinoEmulator(const Pose2D& start, ArduinoEmulatorSettings base, QObject* parent)
    : FirmwareEmulator(arduinoSettings(start, base), parent), base_(base) {}

void ArduinoEmulator::onPlugIn() { parser_ = CommandParser(); }

// The protocol has no header: a bare CR, a line ending without its LF.
QByteArray ArduinoEmulator::headerBytes() const { return QByteArrayLiteral("\r"); }

QByteArray ArduinoEmulator::oversized(const QByteArray& frame) const {
  return QByteArray(100, '9') + frame;  // replies are a few bytes; the driver reads 64 at most
}

void ArduinoEmulator::reply(const QByteArray& line) {
  QByteArray out = line + "\r\n";
  if (fault(EmulatorFault::BadChecksum) && !out.isEmpty()) out[0] = char(out[0] ^ 0x20);
  send(out);
}

void ArduinoEmulator::onReceived(const QByteArray& bytes) {
  for (const CommandLine& c : parser_.feed(bytes)) {
    if (!c.wellFormed) {
      reply("Invalid Command");
      continue;
    }
    switch (c.letter) {
      case 'm':
        if (c.args.size() != 2) {
          reply("Invalid Command");
          break;
        }
        lastMotor_s_ = time_s();
        if (fault(EmulatorFault::Bump))
          setWheelSpeeds(0, 0);
        else
          setWheelSpeeds(wheelSpeed_mps(int(c.args[0]), base_.ticks_per_m, base_.pid_rate_hz),
                         wheelSpeed_mps(int(c.args[1]), base_.ticks_per_m, base_.pid_rate_hz));
        reply("OK");
        break;
      case 'e': {
        advance();
        // 100 m of travel between two polls: a reading no base makes.
        const qint64 jump = encoderJumpDue() ? qint64(100.0 * base_.ticks_per_m) : 0;
        const auto ticks = [&](double travel_m) {
          return QByteArray::number(qint64(std::floor(travel_m * base_.ticks_per_m)) + jump);
        };
        reply(ticks(leftTravel_m() - leftOffset_m_) + ' ' +
              ticks(rightTravel_m() - rightOffset_m_));
        break;
      }
      case 'r':
        advance();
        leftOffset_m_ = leftTravel_m();
        rightOffset_m_ = rightTravel_m();
        reply("OK");
        break;
      case 'b':
        reply("57600");
        break;
      case 'u':
        reply("OK");
        break;
      default:
        reply("Invalid Command");
    }
  }
}

void ArduinoEmulator::onTick() {
  if (fault(EmulatorFault::Bump)) setWheelSpeeds(0, 0);
  if (lastMotor_s_ >= 0 && time_s() - lastMotor_s_ > kFirmwareAutoStop_ms / 1000.0) {
    setWheelSpeeds(0, 0);
    lastMotor_s_ = -1.0;
  }
}

}  // namespace retrace::hw::serial
