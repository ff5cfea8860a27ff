#include "hardware/serial/KobukiProtocol.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace retrace::hw::serial::kobuki {

namespace {
void appendInt16Le(QByteArray& out, int value) {
  const auto v = std::uint16_t(std::int16_t(value));
  out.append(char(v & 0xff));
  out.append(char(v >> 8));
}
std::uint16_t readUint16Le(QByteArrayView b, qsizetype at) {
  return std::uint16_t(std::uint8_t(b[at]) | (std::uint8_t(b[at + 1]) << 8));
}
int roundToInt16(double v) { return int(std::clamp(std::lround(v), -32768L, 32767L)); }

/// `AA 55 len payload cs`: cs is the XOR of len and the payload, and an empty frame is refused.
bool xorMatches(QByteArrayView bytes) {
  const qsizetype length = std::uint8_t(bytes[2]);
  return length != 0 && checksum(bytes.sliced(2, length + 1)) == std::uint8_t(bytes.back());
}

const SerialFrameFormat kFrameFormat{QByteArrayView("\xAA\x55", 2), 0, 255, &xorMatches};
}  // namespace

double ticksToMetres(int ticks) { return double(ticks) * kRadPerTick * kWheelRadius_m; }

int tickDelta(std::uint16_t previous, std::uint16_t current) {
  return std::int16_t(std::uint16_t((current - previous) & 0xffff));
}

BaseControl baseControlFromTwist(double v_mps, double w_dps, double wheelBase_m) {
  const double wz = -w_dps * std::numbers::pi / 180.0;  // counter-clockwise positive, rad/s
  const double v_mmps = v_mps * 1000.0;
  const double b_mm = wheelBase_m * 1000.0;
  constexpr double kEpsilon = 1e-4;
  if (std::abs(wz) < kEpsilon) return {roundToInt16(v_mmps), 0};
  if (std::abs(v_mps) < kEpsilon) return {roundToInt16(wz * b_mm / 2.0), 1};
  const double radius_mm = v_mmps / wz;
  const double speed =
      radius_mm > 0 ? (radius_mm + b_mm / 2.0) * wz : (radius_mm - b_mm / 2.0) * wz;
  if (std::abs(radius_mm) > 32767.0) return {roundToInt16(v_mmps), 0};
  int r = roundToInt16(radius_mm);
  if (r == 0 || r == 1) r = radius_mm > 0 ? 2 : -1;  // not the special cases
  return {roundToInt16(speed), r};
}

void wheelSpeedsFromBaseControl(const BaseControl& c, double wheelBase_m, double* left_mps,
                                double* right_mps) {
  const double s = c.speed_mmps / 1000.0;
  const double b = wheelBase_m;
  if (c.radius_mm == 0) {
    *left_mps = *right_mps = s;
    return;
  }
  if (c.radius_mm == 1) {  // spin, counter-clockwise for s > 0
    *left_mps = -s;
    *right_mps = s;
    return;
  }
  const double r = c.radius_mm / 1000.0;
  const double wz = r > 0 ? s / (r + b / 2.0) : s / (r - b / 2.0);
  *left_mps = wz * (r - b / 2.0);
  *right_mps = wz * (r + b / 2.0);
}

std::uint8_t checksum(QByteArrayView bytes) {
  std::uint8_t cs = 0;
  for (char c : bytes) cs ^= std::uint8_t(c);
  return cs;
}

QByteArray frame(const QByteArray& payload) {
  QByteArray out;
  out.append(char(0xAA));
  out.append(char(0x55));
  QByteArray body;
  body.append(char(payload.size()));
  body.append(payload);
  out.append(body);
  out.append(char(checksum(body)));
  return out;
}

QByteArray encodeBaseControl(const BaseControl& c) {
  QByteArray payload;
  payload.append(char(0x01));
  payload.append(char(0x04));
  appendInt16Le(payload, c.speed_mmps);
  appendInt16Le(payload, c.radius_mm);
  return frame(payload);
}

QByteArray encodeBasicSensorPayload(const BasicSensors& s) {
  QByteArray p;
  p.append(char(0x01));
  p.append(char(0x0F));
  appendInt16Le(p, std::int16_t(s.timestamp_ms));
  p.append(char(s.bumper));
  p.append(char(s.wheelDrop));
  p.append(char(s.cliff));
  appendInt16Le(p, std::int16_t(s.leftEncoder));
  appendInt16Le(p, std::int16_t(s.rightEncoder));
  p.append(char(s.leftPwm));
  p.append(char(s.rightPwm));
  p.append(char(s.button));
  p.append(char(s.charger));
  p.append(char(s.battery_dV));
  p.append(char(s.overcurrent));
  return p;
}

FrameParser::FrameParser() : SerialFrameParser(kFrameFormat) {}

std::vector<QByteArray> FrameParser::feedPayloads(const QByteArray& bytes) {
  std::vector<QByteArray> payloads;
  feedFrames(bytes, [&](QByteArrayView payload) {
    payloads.push_back(payload.toByteArray());
    return true;
  });
  return payloads;
}

std::vector<BasicSensors> FrameParser::feed(const QByteArray& bytes) {
  std::vector<BasicSensors> out;
  for (const QByteArray& p : feedPayloads(bytes)) {
    qsizetype at = 0;
    while (at + 2 <= p.size()) {
      const auto id = std::uint8_t(p[at]);
      const int len = std::uint8_t(p[at + 1]);
      if (at + 2 + len > p.size()) break;
      if (id == 0x01 && len == 0x0F) {
        const qsizetype d = at + 2;
        BasicSensors s;
        s.timestamp_ms = readUint16Le(p, d);
        s.bumper = std::uint8_t(p[d + 2]);
        s.wheelDrop = std::uint8_t(p[d + 3]);
        s.cliff = std::uint8_t(p[d + 4]);
        s.leftEncoder = readUint16Le(p, d + 5);
        s.rightEncoder = readUint16Le(p, d + 7);
        s.leftPwm = std::int8_t(p[d + 9]);
        s.rightPwm = std::int8_t(p[d + 10]);
        s.button = std::uint8_t(p[d + 11]);
        s.charger = std::uint8_t(p[d + 12]);
        s.battery_dV = std::uint8_t(p[d + 13]);
        s.overcurrent = std::uint8_t(p[d + 14]);
        out.push_back(s);
      }
      at += 2 + len;
    }
  }
  return out;
}

}  // namespace retrace::hw::serial::kobuki
