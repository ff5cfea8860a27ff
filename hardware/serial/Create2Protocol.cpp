#include "hardware/serial/Create2Protocol.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace retrace::hw::serial::create2 {

namespace {
void appendInt16Be(QByteArray& out, int value) {
  const auto v = std::uint16_t(std::int16_t(value));
  out.append(char(v >> 8));
  out.append(char(v & 0xff));
}
std::uint16_t readUint16Be(QByteArrayView b, qsizetype at) {
  return std::uint16_t((std::uint8_t(b[at]) << 8) | std::uint8_t(b[at + 1]));
}
constexpr int kHeader = 19;
constexpr int kMaxFrameData = 120;

const char kHeaderBytes[] = {char(kHeader)};

/// The low 8 bits of the sum of every byte of the frame, checksum included, are zero.
bool sumIsZero(QByteArrayView frame) { return checksum(frame) == 0; }

const SerialFrameFormat kStreamFormat{QByteArrayView(kHeaderBytes, 1), 1, kMaxFrameData,
                                      &sumIsZero};
}  // namespace

double countsToMetres(int counts) {
  return double(counts) * std::numbers::pi * kWheelDiameter_m / kCountsPerRev;
}

int countDelta(std::uint16_t previous, std::uint16_t current) {
  return std::int16_t(std::uint16_t(current - previous));
}

QByteArray encodeDrive(int velocity_mmps, int radius_mm) {
  const int v = std::clamp(velocity_mmps, -kMaxWheelSpeed_mmps, kMaxWheelSpeed_mmps);
  const bool special = radius_mm == 0x8000 || radius_mm == 0x7FFF || radius_mm == -1 ||
                       radius_mm == 0xFFFF || radius_mm == 1 || radius_mm == -32768;
  const int r = special ? radius_mm : std::clamp(radius_mm, -kMaxRadius_mm, kMaxRadius_mm);
  QByteArray out;
  out.append(char(kDrive));
  appendInt16Be(out, v);
  appendInt16Be(out, r);
  return out;
}

QByteArray encodeDriveDirect(int right_mmps, int left_mmps) {
  QByteArray out;
  out.append(char(kDriveDirect));
  appendInt16Be(out, std::clamp(right_mmps, -kMaxWheelSpeed_mmps, kMaxWheelSpeed_mmps));
  appendInt16Be(out, std::clamp(left_mmps, -kMaxWheelSpeed_mmps, kMaxWheelSpeed_mmps));
  return out;
}

QByteArray encodeStream(const std::vector<std::uint8_t>& ids) {
  QByteArray out;
  out.append(char(kStream));
  out.append(char(ids.size()));
  for (std::uint8_t id : ids) out.append(char(id));
  return out;
}

QByteArray encodePauseResumeStream(bool resume) {
  QByteArray out;
  out.append(char(kPauseResumeStream));
  out.append(char(resume ? 1 : 0));
  return out;
}

std::uint8_t checksum(QByteArrayView bytes) {
  std::uint8_t sum = 0;
  for (char c : bytes) sum = std::uint8_t(sum + std::uint8_t(c));
  return std::uint8_t(0x100 - sum);
}

QByteArray encodeSensorFrame(std::uint8_t bumpsAndDrops, OiMode mode, std::uint16_t leftCounts,
                             std::uint16_t rightCounts) {
  QByteArray out;
  out.append(char(kHeader));
  out.append(char(10));
  out.append(char(kBumpsAndWheelDrops));
  out.append(char(bumpsAndDrops));
  out.append(char(kOiMode));
  out.append(char(mode));
  out.append(char(kLeftEncoderCounts));
  appendInt16Be(out, std::int16_t(leftCounts));
  out.append(char(kRightEncoderCounts));
  appendInt16Be(out, std::int16_t(rightCounts));
  out.append(char(checksum(out)));
  return out;
}

int packetSize(std::uint8_t id) {
  switch (id) {
    case 7:
    case 8:
    case 9:
    case 10:
    case 11:
    case 12:
    case 13:
    case 14:
    case 15:
    case 16:
    case 17:
    case 18:
    case 21:
    case 24:
    case 32:
    case 34:
    case 35:
    case 36:
    case 37:
    case 38:
    case 45:
    case 52:
    case 53:
    case 58:
      return 1;
    case 19:
    case 20:
    case 22:
    case 23:
    case 25:
    case 26:
    case 27:
    case 28:
    case 29:
    case 30:
    case 31:
    case 33:
    case 39:
    case 40:
    case 41:
    case 42:
    case 43:
    case 44:
    case 46:
    case 47:
    case 48:
    case 49:
    case 50:
    case 51:
    case 54:
    case 55:
    case 56:
    case 57:
      return 2;
    default:
      return -1;
  }
}

StreamParser::StreamParser() : SerialFrameParser(kStreamFormat) {}

std::vector<Sensors> StreamParser::feed(const QByteArray& bytes) {
  std::vector<Sensors> frames;
  // The packet list must add up and name only packets this parser knows.
  feedFrames(bytes, [&](QByteArrayView packets) {
    Sensors s;
    qsizetype at = 0;
    while (at < packets.size()) {
      const auto id = std::uint8_t(packets[at]);
      const int size = packetSize(id);
      if (size < 0 || at + 1 + size > packets.size()) return false;
      if (id == kBumpsAndWheelDrops) s.bumpsAndDrops = std::uint8_t(packets[at + 1]);
      if (id == kOiMode) {
        const auto m = std::uint8_t(packets[at + 1]);
        if (m > 3) return false;
        s.mode = OiMode(m);
      }
      if (id == kLeftEncoderCounts) s.leftCounts = readUint16Be(packets, at + 1);
      if (id == kRightEncoderCounts) s.rightCounts = readUint16Be(packets, at + 1);
      at += 1 + size;
    }
    frames.push_back(s);
    return true;
  });
  return frames;
}

}  // namespace retrace::hw::serial::create2
