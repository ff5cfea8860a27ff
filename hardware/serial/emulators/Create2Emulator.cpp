#include "hardware/serial/emulators/Create2Emulator.h"

#include <cmath>

namespace retrace::hw::serial {

using namespace create2;

namespace {
std::int16_t int16Be(const QByteArray& b, int at) {
  return std::int16_t((std::uint8_t(b[at]) << 8) | std::uint8_t(b[at + 1]));
}
std::uint16_t counts(double travel_m) {
  return std::uint16_t(std::int64_t(std::floor(travel_m / countsToMetres(1))) & 0xffff);
}
EmulatorSettings create2Settings(const Pose2D& start) {
  EmulatorSettings s;
  s.wheel_base_m = kWheelBase_m;
  s.start = start;
  return s;
}
}  // namespace

Create2Emulator::Create2Emulator(const Pose2D& start, QObject* parent)
    : FirmwareEmulator(create2Settings(start), parent) {}

void Create2Emulator::onPlugIn() {
  input_.clear();
  mode_ = OiMode::Off;
  streaming_ = false;
  stream_.clear();
}

QByteArray Create2Emulator::headerBytes() const { return QByteArray(1, char(19)); }

QByteArray Create2Emulator::oversized(const QByteArray& frame) const {
  if (frame.size() < 3) return frame;
  QByteArray out = frame.chopped(1);
  out[1] = char(255);  // the OI's frames carry at most a few dozen bytes
  out.append(char(checksum(out)));
  return out;
}

void Create2Emulator::onReceived(const QByteArray& bytes) {
  input_.append(bytes);
  execute();
}

void Create2Emulator::execute() {
  while (!input_.isEmpty()) {
    const auto op = std::uint8_t(input_[0]);
    int length = 1;
    switch (op) {
      case kStart:
        mode_ = OiMode::Passive;
        break;
      case kSafe:
        if (mode_ != OiMode::Off && !fault(EmulatorFault::WheelDrop)) mode_ = OiMode::Safe;
        break;
      case kFull:
        if (mode_ != OiMode::Off) mode_ = OiMode::Full;
        break;
      case kStopOi:
        mode_ = OiMode::Off;
        streaming_ = false;
        setWheelSpeeds(0, 0);
        break;
      case kBaud:
        length = 2;
        break;
      case kDrive:
      case kDriveDirect: {
        length = 5;
        if (input_.size() < 5) return;
        if (mode_ != OiMode::Safe && mode_ != OiMode::Full) break;
        if (op == kDriveDirect) {
          const int right = std::clamp<int>(int16Be(input_, 1), -500, 500);
          const int left = std::clamp<int>(int16Be(input_, 3), -500, 500);
          setWheelSpeeds(left / 1000.0, right / 1000.0);
        } else {
          const double v = std::clamp<int>(int16Be(input_, 1), -500, 500) / 1000.0;
          const int r = int16Be(input_, 3);
          const double b = kWheelBase_m;
          if (r == -32768 || r == 32767)
            setWheelSpeeds(v, v);
          else if (r == -1)
            setWheelSpeeds(v, -v);  // clockwise
          else if (r == 1)
            setWheelSpeeds(-v, v);
          else {
            const double R = r / 1000.0;  // > 0 turns left
            setWheelSpeeds(v * (R - b / 2) / R, v * (R + b / 2) / R);
          }
        }
        break;
      }
      case kStream: {
        if (input_.size() < 2) return;
        const int n = std::uint8_t(input_[1]);
        length = 2 + n;
        if (input_.size() < length) return;
        stream_.clear();
        for (int i = 0; i < n; ++i) stream_.push_back(std::uint8_t(input_[2 + i]));
        streaming_ = mode_ != OiMode::Off;
        break;
      }
      case kPauseResumeStream:
        length = 2;
        if (input_.size() < 2) return;
        streaming_ = input_[1] != 0 && mode_ != OiMode::Off;
        break;
      default:
        break;  // unknown opcodes are ignored, as the robot does
    }
    input_.remove(0, length);
  }
}

void Create2Emulator::onTick() {
  if (fault(EmulatorFault::WheelDrop) && (mode_ == OiMode::Safe || mode_ == OiMode::Full)) {
    mode_ = OiMode::Passive;
    setWheelSpeeds(0, 0);
  }
  if (!streaming_ || time_s() - lastFrame_s_ < kStreamPeriod_ms / 1000.0) return;
  lastFrame_s_ = time_s();
  std::uint8_t bumps = 0;
  if (fault(EmulatorFault::Bump)) bumps |= kBumpLeft | kBumpRight;
  if (fault(EmulatorFault::WheelDrop)) bumps |= kDropLeft;
  // About 5.3 m of travel in one 15 ms frame: a reading no Create 2 can make.
  const std::uint16_t jump = encoderJumpDue() ? 12000 : 0;
  QByteArray frame = encodeSensorFrame(bumps, mode_, std::uint16_t(counts(leftTravel_m()) + jump),
                                       std::uint16_t(counts(rightTravel_m()) + jump));
  if (fault(EmulatorFault::BadChecksum)) frame[frame.size() - 1] = char(frame.back() + 1);
  send(frame);
}

}  // namespace retrace::hw::serial
