#pragma once

#include <QByteArray>
#include <cstdint>
#include <vector>

#include "hardware/serial/SerialFrameParser.h"

/// The Kobuki (TurtleBot 2) serial protocol, byte by byte (no I/O): `AA 55 len payload cs`, all
/// values little-endian, cs = XOR of len and the payload.
namespace retrace::hw::serial::kobuki {

constexpr double kWheelBase_m = 0.230;
constexpr double kWheelRadius_m = 0.035;
constexpr double kRadPerTick = 0.0024369;
constexpr int kMaxWheelSpeed_mmps = 700;
constexpr int kDefaultBaud = 115200;
constexpr int kFeedbackPeriod_ms = 20;

enum BumperBits : std::uint8_t { kBumperRight = 1, kBumperCentre = 2, kBumperLeft = 4 };
enum WheelDropBits : std::uint8_t { kDropRight = 1, kDropLeft = 2 };

/// Wheel travel in metres for `ticks` encoder ticks.
double ticksToMetres(int ticks);
/// (int16)((current - previous) & 0xffff).
int tickDelta(std::uint16_t previous, std::uint16_t current);

/// The Base Control pair. Positive radius puts the turn centre on the robot's left.
struct BaseControl {
  int speed_mmps = 0;
  int radius_mm = 0;
  friend bool operator==(const BaseControl&, const BaseControl&) = default;
};

/// v and w (> 0 turns right) to speed and radius, as kobuki_driver's DiffDrive does: straight
/// (radius 0, speed v), spin in place (radius 1, speed w*b/2 counter-clockwise positive), else an
/// arc whose speed is the outer wheel's, v*(R +- b/2)/R.
BaseControl baseControlFromTwist(double v_mps, double w_dps, double wheelBase_m = kWheelBase_m);
/// What the firmware makes of speed and radius: the left and right wheel speeds in m/s.
void wheelSpeedsFromBaseControl(const BaseControl& c, double wheelBase_m, double* left_mps,
                                double* right_mps);

/// XOR of every byte in `bytes`.
std::uint8_t checksum(QByteArrayView bytes);
/// A whole frame `AA 55 len payload cs` around `payload`.
QByteArray frame(const QByteArray& payload);
/// A Base Control command frame (sub-payload 0x01, length 4).
QByteArray encodeBaseControl(const BaseControl& c);

/// Basic Sensor Data (feedback sub-payload 0x01, length 15).
struct BasicSensors {
  std::uint16_t timestamp_ms = 0;
  std::uint8_t bumper = 0;
  std::uint8_t wheelDrop = 0;
  std::uint8_t cliff = 0;
  std::uint16_t leftEncoder = 0;
  std::uint16_t rightEncoder = 0;
  std::int8_t leftPwm = 0;
  std::int8_t rightPwm = 0;
  std::uint8_t button = 0;
  std::uint8_t charger = 0;
  std::uint8_t battery_dV = 0;  ///< 0.1 V
  std::uint8_t overcurrent = 0;
};

QByteArray encodeBasicSensorPayload(const BasicSensors& s);

/// Splits a byte stream into frames with a good checksum and reads the Basic Sensor Data in them
/// (other sub-payloads are skipped). Resynchronises on the next `AA 55` after garbage or a bad
/// checksum; a frame of length 0 counts as a bad checksum.
class FrameParser : public SerialFrameParser {
 public:
  FrameParser();
  std::vector<BasicSensors> feed(const QByteArray& bytes);
  /// Whole command payloads (for the emulator, which reads what the driver sends).
  std::vector<QByteArray> feedPayloads(const QByteArray& bytes);
};

}  // namespace retrace::hw::serial::kobuki
